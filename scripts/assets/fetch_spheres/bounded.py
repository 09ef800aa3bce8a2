"""The bounded-protrusion fit (the default): per link the fewest spheres whose union reaches
at most p beyond the mesh, with p raised from --max-protrusion while the link's sphere cap
binds. Builds the items and the candidates' largest allowed radii, then calls the set cover.
"""

from __future__ import annotations

import math
import sys
import time
from typing import TYPE_CHECKING

import numpy as np
from scipy.spatial import cKDTree

from .inside import inside_grid
from .items import Items, item_edge, reach_matrix, round_spheres
from .params import (BISECT_ATTEMPTS, INTERIOR_POINTS, PROTRUSION_LIMIT, PROTRUSION_STEP,
                     REFINE_LEVELS, ROUNDING_ALLOWANCE, SHRINK_ROUNDS)
from .set_cover import coverage_lists, minimum_cover
from .subdivision import grid_points, midpoint_split, split_long_edges

if TYPE_CHECKING:  # Type names used only in annotations.
    from .links import LinkFit
    from .mesh_geometry import MeshGeometry
    from .robot import LinkMesh
    from .tucked import Limit


def shrink_radii(items: Items, centres: np.ndarray, radii: np.ndarray, margin: float) -> np.ndarray:
    """Shrink each sphere (largest first, repeatedly) to the items no other sphere holds;
    centres stay, so no sphere grows and every bound on the radius still holds."""
    radii = radii.copy()
    reach = reach_matrix(items, centres) + margin
    for _ in range(SHRINK_ROUNDS):
        changed = False
        for j in np.argsort(-radii, kind="stable"):
            held = reach <= radii[None, :] + 1e-12
            held[:, j] = False
            own = ~held.any(axis=1)
            need = reach[own, j].max() if own.any() else 0.0
            if need < radii[j] - 1e-9:
                radii[j], changed = need, True
        if not changed:
            break
    return radii


def bounded_items(geo: MeshGeometry, edge: float, margin: float, max_radius) -> Items:
    """Surface pieces (edges <= edge) and interior points. A piece is split further until a
    sphere centred at its own centroid (a surface point, depth 0) with the largest radius
    allowed there holds it, so that a cover always exists."""
    surface = split_long_edges(geo.tris, edge)
    done = []
    for _ in range(REFINE_LEVELS + 1):
        centroid = surface.mean(axis=1)
        need = np.linalg.norm(surface - centroid[:, None], axis=2).max(axis=1) + margin
        ok = need <= max_radius(centroid, np.zeros(len(surface)))
        done.append(surface[ok])
        surface = midpoint_split(surface[~ok])
        if not len(surface):
            break
    if len(surface):
        raise RuntimeError(f"the tucked-pose keep-out leaves no room to cover the surface "
                           f"({len(surface) // 4} pieces)")
    axes, grid = grid_points(geo.lo, geo.hi, (geo.volume / INTERIOR_POINTS) ** (1 / 3))
    return Items.build(np.concatenate(done), grid[inside_grid(geo.tris, axes)])


def bounded_fit(geo: MeshGeometry, p: float, margin: float, cap: int, limit: Limit | None):
    """One bounded cover at protrusion p: (centres, radii, items, LP bound)."""
    band, delta = geo.band(p)
    band_tree = cKDTree(band) if band is not None and len(band) else None

    def max_radius(c: np.ndarray, depth: np.ndarray) -> np.ndarray:
        r = depth + p
        if band_tree is not None:
            r = np.maximum(r, band_tree.query(c, workers=-1)[0] - delta)
        return limit(c, r) if limit is not None else r

    items = bounded_items(geo, item_edge(geo, p, margin), margin, max_radius)
    centres, depth = geo.candidates()
    radii = max_radius(centres, depth)
    usable = radii > margin
    centres, radii = centres[usable], radii[usable]
    lists = coverage_lists(items, centres, radii, margin)
    held = np.zeros(len(items.corners), bool)
    for idx in lists:
        held[idx] = True
    lonely = np.nonzero(~held[:items.surface])[0]
    if len(lonely):  # add the surface centroids of the pieces no candidate holds
        extra = items.points[items.corners[lonely]].mean(axis=1)
        extra_r = max_radius(extra, np.zeros(len(extra)))
        centres, radii = np.concatenate([centres, extra]), np.concatenate([radii, extra_r])
        lists += coverage_lists(items, extra, extra_r, margin)
        for idx in lists[-len(extra):]:
            held[idx] = True
    # Interior points no sphere can hold (only possible next to a keep-out) are left out.
    keep = np.nonzero(held)[0]
    if len(keep) < len(held):
        remap = np.full(len(held), -1)
        remap[keep] = np.arange(len(keep))
        items = Items(items.points, items.corners[keep], items.surface, items.weight[keep])
        lists = [remap[idx] for idx in lists]
    chosen, bound = minimum_cover(lists, items.weight, len(items.corners), radii, cap)
    centres, radii = centres[chosen], radii[chosen]
    if len(chosen) > cap:  # the caller tries a larger bound
        return centres, radii, items, bound
    return centres, shrink_radii(items, centres, radii, margin), items, bound


def fit_bounded_link(spec: LinkMesh, geo: MeshGeometry, target: float, margin: float,
                     limit: Limit | None, fitted: dict[str, LinkFit], verbose: bool = False):
    """Centres, radii, items and the protrusion bound used: the bound starts at target and
    grows (by at least PROTRUSION_STEP, guided by the LP bound on the count) while the cover
    needs more than the link's sphere cap."""
    if spec.mirror_of:
        source = fitted[spec.mirror_of]
        p = source.target
        items = bounded_items(geo, item_edge(geo, p, margin), margin, lambda c, d: d + p)
        centres, radii = round_spheres(items, source.centres * np.array([1.0, -1.0, 1.0]),
                                       source.radii, margin)
        return centres, radii, items, p

    def attempt(p: float):
        started = time.perf_counter()
        result = bounded_fit(geo, p - ROUNDING_ALLOWANCE, margin, spec.max_spheres, limit)
        if verbose:
            print(f"  {spec.link}: bound {p * 1000:.1f} mm: {len(result[1])} spheres (LP bound "
                  f"{result[3]:.1f}, {len(result[2].corners)} items, "
                  f"{time.perf_counter() - started:.1f} s)", file=sys.stderr, flush=True)
        return result

    def on_grid(p: float) -> float:
        return math.ceil(p / PROTRUSION_STEP - 1e-9) * PROTRUSION_STEP

    # Grow the bound until the cover fits the cap, guessing from the count (about proportional
    # to (p - margin)^-1.5); then bisect between the last failure and the success.
    p, failed = target, None
    while True:
        result = attempt(p)
        if len(result[1]) <= spec.max_spheres:
            break
        if p >= PROTRUSION_LIMIT - 1e-12:
            raise RuntimeError(f"{spec.link}: {len(result[1])} spheres > cap {spec.max_spheres} "
                               f"even at protrusion {p:g} m")
        failed = p
        need = result[3] if math.isfinite(result[3]) and result[3] > spec.max_spheres else len(result[1])
        guess = margin + (p - margin) * (need / spec.max_spheres) ** (2 / 3)
        p = min(PROTRUSION_LIMIT, max(on_grid(p + PROTRUSION_STEP), on_grid(guess)))
    for _ in range(BISECT_ATTEMPTS):
        if failed is None or p - failed <= PROTRUSION_STEP + 1e-9:
            break
        middle = on_grid(0.5 * (failed + p) - 0.5 * PROTRUSION_STEP)
        trial = attempt(middle)
        if len(trial[1]) <= spec.max_spheres:
            p, result = middle, trial
        else:
            failed = middle
    centres, radii, items, _ = result
    centres, radii = round_spheres(items, centres, radii, margin)
    return centres, radii, items, p
