"""Checks of a link's written spheres against its mesh: random and structural surface
samples must lie margin inside a sphere (the coverage gap), and the measured tightness (union
volume over mesh volume, and the protrusion of the union's boundary beyond the mesh).
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np

from .inside import inside_grid, inside_points
from .mesh import triangle_areas
from .params import CHECK_SAMPLES_PER_M2, PROTRUSION_DIRECTIONS
from .subdivision import grid_points

if TYPE_CHECKING:  # Type names used only in annotations.
    from .mesh_geometry import MeshGeometry


def fibonacci_sphere(n: int) -> np.ndarray:
    """n nearly evenly spread unit vectors (a Fibonacci lattice on the sphere)."""
    i = np.arange(n) + 0.5
    polar = np.arccos(1 - 2 * i / n)
    azimuth = math.pi * (1 + 5 ** 0.5) * i
    return np.stack([np.cos(azimuth) * np.sin(polar), np.sin(azimuth) * np.sin(polar),
                     np.cos(polar)], axis=1)


def check_samples(tris: np.ndarray, seed: int) -> np.ndarray:
    """Mesh vertices, edge midpoints and area-weighted random surface points."""
    rng = np.random.default_rng(seed)
    area = triangle_areas(tris)
    n = max(2000, int(area.sum() * CHECK_SAMPLES_PER_M2))
    pick = rng.choice(len(tris), size=n, p=area / area.sum())
    u, v = rng.random(n), rng.random(n)
    flip = u + v > 1
    u[flip], v[flip] = 1 - u[flip], 1 - v[flip]
    t = tris[pick]
    random = t[:, 0] + u[:, None] * (t[:, 1] - t[:, 0]) + v[:, None] * (t[:, 2] - t[:, 0])
    mids = 0.5 * (tris + np.roll(tris, -1, axis=1)).reshape(-1, 3)
    return np.concatenate([tris.reshape(-1, 3), mids, random])


def coverage_gap(points: np.ndarray, centres: np.ndarray, radii: np.ndarray) -> float:
    """Max over points of the signed distance to the nearest sphere boundary (< 0: inside)."""
    gap = -np.inf
    for start in range(0, len(points), 20000):
        p = points[start:start + 20000]
        d = np.linalg.norm(p[:, None, :] - centres[None], axis=2) - radii[None]
        gap = max(gap, float(d.min(axis=1).max()))
    return gap


def tightness(geo: MeshGeometry, centres: np.ndarray, radii: np.ndarray) -> tuple[float, float]:
    """Union volume / mesh volume (grid estimate) and the protrusion: PROTRUSION_DIRECTIONS
    points on each sphere (a Fibonacci lattice) that lie in no other sphere (so on the union's
    boundary) and outside the mesh; the largest exact distance from one of them to the mesh
    surface."""
    tris = geo.tris
    lo = (centres - radii[:, None]).min(axis=0)
    hi = (centres + radii[:, None]).max(axis=0)
    step = (np.prod(hi - lo) / 200_000) ** (1 / 3)
    axes, grid = grid_points(lo, hi, step)
    grid = grid.reshape(-1, 3)
    in_union = np.zeros(len(grid), bool)
    for c, r in zip(centres, radii):
        in_union |= np.linalg.norm(grid - c, axis=1) <= r
    in_mesh = inside_grid(tris, axes).reshape(-1)
    ratio = float(in_union.sum() / max(1, (in_mesh & in_union).sum()))

    boundary = []
    dirs = fibonacci_sphere(PROTRUSION_DIRECTIONS)
    for c, r in zip(centres, radii):
        p = c + r * dirs
        inside_other = (np.linalg.norm(p[:, None, :] - centres[None], axis=2) < radii[None] - 1e-9)
        boundary.append(p[~inside_other.any(axis=1)])
    boundary = np.concatenate(boundary)
    # Boundary points inside the mesh are small pockets between spheres, not protrusions.
    boundary = boundary[~inside_points(tris, boundary)]
    if not len(boundary):
        return ratio, 0.0
    return ratio, float(geo.distance(boundary).max())
