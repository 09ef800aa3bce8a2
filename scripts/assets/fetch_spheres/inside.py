"""Which points lie inside a closed mesh: ray parity along x, y and z with a majority vote,
so that a ray grazing an edge or a small hole in the mesh does not matter.
"""

from __future__ import annotations

import numpy as np


def _ray_crossings(tris: np.ndarray, origins: np.ndarray, ray: int):
    """Crossings of the lines through origins (n, 3) parallel to axis `ray` with the
    triangles: (origin index, coordinate along the ray) of each crossing."""
    u, v = [d for d in range(3) if d != ray]
    flat = tris[:, :, [u, v]]
    lo, hi = flat.min(axis=1), flat.max(axis=1)
    chunk = max(1, 2_000_000 // len(tris))
    rows, depths = [], []
    for start in range(0, len(origins), chunk):
        q = origins[start:start + chunk][:, [u, v]]
        qi, ti = np.nonzero((q[:, None, 0] >= lo[None, :, 0]) & (q[:, None, 0] <= hi[None, :, 0])
                            & (q[:, None, 1] >= lo[None, :, 1]) & (q[:, None, 1] <= hi[None, :, 1]))
        p, t = q[qi], flat[ti]
        # w[k]: barycentric weight of corner k, times twice the signed projected area.
        w = [(t[:, (k + 2) % 3, 0] - t[:, (k + 1) % 3, 0]) * (p[:, 1] - t[:, (k + 1) % 3, 1])
             - (t[:, (k + 2) % 3, 1] - t[:, (k + 1) % 3, 1]) * (p[:, 0] - t[:, (k + 1) % 3, 0])
             for k in range(3)]
        area = w[0] + w[1] + w[2]
        hit = (((w[0] >= 0) & (w[1] >= 0) & (w[2] >= 0))
               | ((w[0] <= 0) & (w[1] <= 0) & (w[2] <= 0))) & (area != 0)
        rows.append(start + qi[hit])
        depths.append(sum(w[k][hit] * tris[ti[hit], k, ray] for k in range(3)) / area[hit])
    return np.concatenate(rows), np.concatenate(depths)


def inside_grid(tris: np.ndarray, axes: list[np.ndarray]) -> np.ndarray:
    """Which points of the grid axes[0] x axes[1] x axes[2] lie inside the closed mesh: ray
    parity along x, y and z with a majority vote (so a ray that grazes an edge, or a small
    hole in the mesh, does not matter). One ray per grid column."""
    votes = np.zeros(tuple(len(a) for a in axes), np.int8)
    for ray in range(3):
        u, v = [d for d in range(3) if d != ray]
        gu, gv = np.meshgrid(axes[u], axes[v], indexing="ij")
        columns = np.zeros((gu.size, 3))
        columns[:, u], columns[:, v] = gu.ravel(), gv.ravel()
        rows, depths = _ray_crossings(tris, columns, ray)
        crossings = np.zeros((len(columns), len(axes[ray]) + 1), np.int32)
        np.add.at(crossings, (rows, np.searchsorted(axes[ray], depths)), 1)
        parity = (np.cumsum(crossings, axis=1)[:, :-1] % 2).astype(np.int8)
        parity = parity.reshape(len(axes[u]), len(axes[v]), len(axes[ray]))
        votes += np.transpose(parity, np.argsort([u, v, ray]))
    return votes >= 2


def inside_points(tris: np.ndarray, points: np.ndarray) -> np.ndarray:
    """Which points lie inside the closed mesh (ray parity along x, y, z, majority vote)."""
    votes = np.zeros(len(points), np.int8)
    for ray in range(3):
        rows, depths = _ray_crossings(tris, points, ray)
        above = depths > points[rows, ray]
        votes += (np.bincount(rows[above], minlength=len(points)) % 2).astype(np.int8)
    return votes >= 2
