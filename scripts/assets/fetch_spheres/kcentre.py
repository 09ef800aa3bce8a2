"""The k-centre fit (--fit kcentre, the earlier method, no protrusion bound): a fixed
number of spheres per link by Lloyd iterations from several seeded starts, then shrinking;
the start with the smallest union volume wins.
"""

from __future__ import annotations

import math

import numpy as np

from .inside import inside_grid
from .items import CoverItems, element_edge, reach_matrix
from .mesh import mesh_volume
from .params import INTERIOR_POINTS, LLOYD_ITERATIONS, RESTARTS, SHRINK_ROUNDS
from .subdivision import grid_points


def union_volume(centres: np.ndarray, radii: np.ndarray, samples: int = 4000) -> float:
    """Monte Carlo volume of a union of balls: each ball's volume times the share of its
    samples that no earlier ball contains. Fixed seed, so deterministic."""
    rng = np.random.default_rng(12345)
    u = rng.normal(size=(samples, 3))
    u *= (rng.random(samples) ** (1 / 3) / np.linalg.norm(u, axis=1))[:, None]
    total = 0.0
    for j in range(len(radii)):
        p = centres[j] + radii[j] * u
        earlier = np.linalg.norm(p[:, None, :] - centres[None, :j], axis=2) <= radii[None, :j]
        total += 4 / 3 * math.pi * radii[j] ** 3 * (~earlier.any(axis=1)).mean()
    return total


def lloyd(cover: CoverItems, centres: np.ndarray) -> np.ndarray:
    """k-centre Lloyd iterations: assign items to the nearest centre (by needed radius), move
    each centre to the minimum enclosing ball of its items. An emptied centre restarts at the
    item that needs the largest radius."""
    centres = centres.copy()
    for _ in range(LLOYD_ITERATIONS):
        reach = reach_matrix(cover, centres)
        owner = reach.argmin(axis=1)
        moved = centres.copy()
        for j in range(len(centres)):
            mine = owner == j
            if mine.any():
                moved[j] = cover.ball_around(mine)[0]
            else:
                moved[j] = cover.points[cover.corners[int(np.argmax(reach.min(axis=1))), 0]]
        if np.allclose(moved, centres, rtol=0, atol=1e-7):
            return moved
        centres = moved
    return centres


def radii_for(cover: CoverItems, centres: np.ndarray, margin: float) -> np.ndarray:
    """Radii that cover every item, each item counted by its nearest centre."""
    reach = reach_matrix(cover, centres)
    owner = reach.argmin(axis=1)
    return np.array([reach[owner == j, j].max() if (owner == j).any() else -margin
                     for j in range(len(centres))]) + margin


def shrink(cover: CoverItems, centres: np.ndarray, radii: np.ndarray, margin: float):
    """Replace each sphere by the smallest ball around the items only it holds; never
    uncovers an item, never grows a sphere; drops spheres that hold nothing of their own."""
    centres, radii = centres.copy(), radii.copy()
    reach = reach_matrix(cover, centres) + margin
    for _ in range(SHRINK_ROUNDS):
        changed = False
        for j in np.argsort(-radii, kind="stable"):
            if radii[j] <= 0:
                continue
            held = reach <= radii[None, :] + 1e-12
            held[:, j] = False
            own = ~held.any(axis=1)
            if not own.any():
                radii[j], changed = 0.0, True
                continue
            centre, r = cover.ball_around(own)
            if r + margin < radii[j] - 1e-9:
                centres[j], radii[j] = centre, r + margin
                reach[:, j] = cover.reach(centre) + margin
                changed = True
        if not changed:
            break
    keep = radii > 0
    return centres[keep], radii[keep]


def principal_axis_start(cover: CoverItems, k: int) -> np.ndarray:
    """k centres spread along the principal axis of the points, at equal-count quantiles."""
    mean = cover.points.mean(axis=0)
    axis = np.linalg.svd(cover.points - mean, full_matrices=False)[2][0]
    along = (cover.points - mean) @ axis
    return mean + np.quantile(along, (np.arange(k) + 0.5) / k)[:, None] * axis


def farthest_point_start(cover: CoverItems, k: int, rng: np.random.Generator) -> np.ndarray:
    """k centres: a random item corner, then repeatedly the corner farthest from those chosen."""
    pts = cover.points
    chosen = [pts[rng.integers(len(pts))]]
    dist = np.linalg.norm(pts - chosen[0], axis=1)
    for _ in range(k - 1):
        chosen.append(pts[int(np.argmax(dist))])
        dist = np.minimum(dist, np.linalg.norm(pts - chosen[-1], axis=1))
    return np.array(chosen)


def cover_items(tris: np.ndarray) -> CoverItems:
    """The k-centre fit's items: surface pieces of element_edge(diagonal) and interior grid
    points (about INTERIOR_POINTS)."""
    lo, hi = tris.reshape(-1, 3).min(axis=0), tris.reshape(-1, 3).max(axis=0)
    max_edge = element_edge(float(np.linalg.norm(hi - lo)))
    axes, grid = grid_points(lo, hi, (abs(mesh_volume(tris)) / INTERIOR_POINTS) ** (1 / 3))
    return CoverItems(tris, max_edge, grid[inside_grid(tris, axes)])


def fit_spheres(cover: CoverItems, k: int, margin: float, seed: int):
    """k spheres covering the items: Lloyd iterations and shrinking from the principal-axis start
    and RESTARTS farthest-point starts; the result with the smallest union volume wins."""
    rng = np.random.default_rng(seed)
    starts = [principal_axis_start(cover, k)]
    starts += [farthest_point_start(cover, k, rng) for _ in range(RESTARTS)]
    best = None
    for start in starts:
        centres = lloyd(cover, start)
        centres, radii = shrink(cover, centres, radii_for(cover, centres, margin), margin)
        volume = union_volume(centres, radii)
        if best is None or volume < best[0] - 1e-12:
            best = (volume, centres, radii)
    return best[1], best[2]
