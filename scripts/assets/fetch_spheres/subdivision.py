"""Surface subdivision and grids: longest-edge bisection and midpoint splits turn a mesh
into small triangles (a sphere holds a triangle exactly when it holds its corners, so small
pieces make the cover exact), and cell-centred grids sample boxes.
"""

from __future__ import annotations

import math

import numpy as np


def split_long_edges(tris: np.ndarray, max_edge: float) -> np.ndarray:
    """Longest-edge bisection until no triangle has an edge longer than max_edge."""
    done = []
    while len(tris):
        edges = np.stack([np.linalg.norm(tris[:, (k + 1) % 3] - tris[:, k], axis=1)
                          for k in range(3)], axis=1)
        too_long = edges.max(axis=1) > max_edge
        done.append(tris[~too_long])
        tris, k = tris[too_long], edges[too_long].argmax(axis=1)
        rows = np.arange(len(tris))
        a, b, c = tris[rows, k], tris[rows, (k + 1) % 3], tris[rows, (k + 2) % 3]
        mid = 0.5 * (a + b)
        tris = np.concatenate([np.stack([a, mid, c], axis=1), np.stack([mid, b, c], axis=1)])
    return np.concatenate(done)


def grid_axes(lo: np.ndarray, hi: np.ndarray, step: float) -> list[np.ndarray]:
    """Cell-centred grid coordinates covering [lo, hi], nudged off round numbers so that
    axis-parallel rays rarely pass exactly through mesh edges."""
    axes = []
    for d in range(3):
        n = max(1, math.ceil((hi[d] - lo[d]) / step))
        start = lo[d] + 0.5 * (hi[d] - lo[d] - (n - 1) * step) + step * 1e-3 * (d + 1) / 7
        axes.append(start + step * np.arange(n))
    return axes


def grid_points(lo: np.ndarray, hi: np.ndarray, step: float) -> tuple[list[np.ndarray], np.ndarray]:
    """The grid_axes of [lo, hi] and their points as an (nx, ny, nz, 3) array."""
    axes = grid_axes(lo, hi, step)
    return axes, np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1)


def midpoint_split(tris: np.ndarray) -> np.ndarray:
    """Each triangle into four (corner triangles and the middle one)."""
    a, b, c = tris[:, 0], tris[:, 1], tris[:, 2]
    ab, bc, ca = 0.5 * (a + b), 0.5 * (b + c), 0.5 * (c + a)
    return np.concatenate([np.stack(t, axis=1) for t in
                           ((a, ab, ca), (ab, b, bc), (ca, bc, c), (ab, bc, ca))])
