"""The set-cover step of the bounded fit: which items each candidate sphere holds, a
greedy cover, and the fewest spheres by the LP relaxation (row generation, HiGHS via
scipy.optimize) and the integer problem over its support.
"""

from __future__ import annotations

import heapq
from typing import TYPE_CHECKING

import numpy as np
from scipy import sparse
from scipy.optimize import Bounds, LinearConstraint, linprog, milp
from scipy.spatial import cKDTree

from .params import DOMINANCE_ROWS, GREEDY_EXCESS, HOPELESS, ILP_GAP, ILP_NODES, LP_ROWS

if TYPE_CHECKING:  # Type names used only in annotations.
    from .items import Items


def coverage_lists(items: Items, centres: np.ndarray, radii: np.ndarray, margin: float) -> list[np.ndarray]:
    """Per candidate sphere: the sorted indices of the items it holds with the margin (all three
    corners within radius - margin). An item's centroid is within that radius when it is held,
    so a ball query on the centroids finds every held item."""
    tree = cKDTree(items.points[items.corners].mean(axis=1))
    out = []
    for start in range(0, len(centres), 256):
        cc, rr = centres[start:start + 256], radii[start:start + 256] - margin
        for c, r, found in zip(cc, rr, tree.query_ball_point(cc, np.maximum(rr, 0.0), workers=-1)):
            idx = np.fromiter(found, np.int64, len(found))
            if len(idx):
                far = ((items.points[items.corners[idx]] - c) ** 2).sum(axis=2).max(axis=1)
                idx = np.sort(idx[far <= r * r])
            out.append(idx)
    return out


def greedy_cover(lists: list[np.ndarray], weight: np.ndarray, n_items: int) -> list[int]:
    """Weighted greedy set cover (lazy gains), ties to the lower index; then drops spheres
    whose items are all held by later choices."""
    open_ = np.zeros(n_items, bool)
    for idx in lists:
        open_[idx] = True
    heap = [(-float(weight[idx].sum()), j) for j, idx in enumerate(lists) if len(idx)]
    heapq.heapify(heap)
    chosen = []
    while open_.any() and heap:
        _, j = heapq.heappop(heap)
        gain = float(weight[lists[j][open_[lists[j]]]].sum())
        if gain <= 0:
            continue
        if heap and gain < -heap[0][0]:
            heapq.heappush(heap, (-gain, j))
            continue
        chosen.append(j)
        open_[lists[j]] = False
    held = np.zeros(n_items, np.int32)
    for j in chosen:
        held[lists[j]] += 1
    keep = []
    for j in reversed(chosen):
        if (held[lists[j]] >= 2).all():
            held[lists[j]] -= 1
        else:
            keep.append(j)
    return sorted(keep)


def distinct_rows(a):
    """The distinct rows of a sparse 0/1 matrix (empty rows dropped)."""
    a = a.tocsr()
    a.sort_indices()
    rows, seen = [], set()
    for r in np.nonzero(np.diff(a.indptr))[0]:
        key = a.indices[a.indptr[r]:a.indptr[r + 1]].tobytes()
        if key not in seen:
            seen.add(key)
            rows.append(r)
    return a[np.array(rows, np.int64)]


def essential_rows(a):
    """Set-cover rows not implied by another: a row whose columns include all of another
    row's is dropped. Dense check, skipped for large matrices. Returns float CSR."""
    a = sparse.csr_matrix(a, dtype=np.float32)
    n = a.shape[0]
    if n > DOMINANCE_ROWS:
        return a.astype(float)
    dense = a.toarray()
    size = dense.sum(axis=1)
    keep = np.ones(n, bool)
    overlap = dense @ dense.T  # overlap[i, j]: columns rows i and j share
    for i in np.argsort(size, kind="stable"):
        if keep[i]:
            implied = (overlap[i] >= size[i] - 0.5) & keep
            implied[i] = False
            keep &= ~implied
    return sparse.csr_matrix(dense[keep].astype(float))


def minimum_cover(lists: list[np.ndarray], weight: np.ndarray, n_items: int, radii: np.ndarray,
                  cap: int) -> tuple[list[int], float]:
    """Fewest spheres holding every item: the LP relaxation of the set-cover problem (HiGHS),
    then the integer problem restricted to the LP's support and the greedy cover. Costs are
    1 + a small share of the radius, so among equal counts smaller spheres win. Returns the
    chosen candidates and the LP bound; when the bound already exceeds cap, the greedy cover."""
    greedy = greedy_cover(lists, weight, n_items)
    if len(greedy) <= 1 or (len(greedy) == 2 and max(len(x) for x in lists) < n_items):
        return greedy, float(len(greedy))  # optimal already
    if len(greedy) > HOPELESS * cap:  # the LP would not get under the cap either: an estimate
        return greedy, len(greedy) / GREEDY_EXCESS
    # Candidates holding the same items are one column: keep the smallest sphere.
    columns, seen = [], {}
    for j in np.argsort(radii, kind="stable"):
        key = lists[j].tobytes()
        if len(lists[j]) and key not in seen:
            seen[key] = j
            columns.append(j)
    columns = np.sort(np.array(columns))
    greedy = [int(np.searchsorted(columns, seen[lists[j].tobytes()])) for j in greedy]
    lists, radii = [lists[j] for j in columns], radii[columns]
    counts = np.fromiter((len(x) for x in lists), np.int64, len(lists))
    a = sparse.csr_matrix((np.ones(int(counts.sum()), np.int8),
                           (np.concatenate(lists), np.repeat(np.arange(len(lists)), counts))),
                          shape=(n_items, len(lists)))
    a = distinct_rows(a)
    cost = 1.0 + 1e-3 * radii / radii.max()
    # The LP by row generation: solve on a subset of the rows (the items with the fewest
    # holders first), add the rows the solution leaves short, repeat until none is.
    holders = np.diff(a.indptr)
    rows = np.sort(np.argsort(holders, kind="stable")[:LP_ROWS])
    while True:
        lp = linprog(cost, A_ub=-a[rows].astype(float), b_ub=-np.ones(len(rows)), bounds=(0, 1),
                     method="highs")
        if lp.status != 0:
            return sorted(int(columns[j]) for j in greedy), float("nan")
        short = np.nonzero(a @ lp.x < 1 - 1e-7)[0]
        if not len(short):
            break
        rows = np.union1d(rows, short[np.argsort(a[short] @ lp.x, kind="stable")[:LP_ROWS]])
    bound = float(lp.x.sum())
    if bound > cap + 1e-6:
        return sorted(int(columns[j]) for j in greedy), bound
    # The integer problem over the LP's support and the greedy cover, on the LP's rows; rows
    # the solution misses are added and it is solved again.
    support = np.union1d(np.nonzero(lp.x > 1e-7)[0], greedy)
    sub = a[:, support]
    chosen = greedy
    for _ in range(4):
        ilp = milp(cost[support], integrality=np.ones(len(support)), bounds=Bounds(0, 1),
                   constraints=LinearConstraint(essential_rows(distinct_rows(sub[rows])), lb=1,
                                                ub=np.inf),
                   options={"mip_rel_gap": ILP_GAP, "node_limit": ILP_NODES})
        if ilp.x is None:
            break
        pick = np.round(ilp.x) > 0.5
        short = np.nonzero(sub[:, pick].sum(axis=1).A1 == 0)[0]
        if not len(short):
            if pick.sum() <= len(greedy):
                chosen = support[pick]
            break
        rows = np.union1d(rows, short)
    return sorted(int(columns[j]) for j in chosen), bound
