"""One link's mesh with what the bounded fit asks of it: exact and approximate
distances to the surface, candidate sphere centres inside it (a grid and approximate medial-axis
points) with their depths, and the band of outside points at distance p used to bound the
candidates' radii.
"""

from __future__ import annotations

import math

import numpy as np
from scipy.spatial import cKDTree

from .inside import inside_grid, inside_points
from .mesh import mesh_volume, triangle_areas, unique_points, unit_normals
from .params import (BAND_REACH, BAND_STEP, GRID_CANDIDATES, INDEX_EDGE, MEDIAL_FRACTIONS,
                     MEDIAL_ITERATIONS, MEDIAL_SAMPLES, SAMPLE_EDGE)
from .subdivision import grid_points, split_long_edges


def closest_points_on_triangles(p: np.ndarray, a: np.ndarray, b: np.ndarray, c: np.ndarray) -> np.ndarray:
    """Closest point of triangle (a[i], b[i], c[i]) to p[i], all (n, 3): the Voronoi-region
    cases of Ericson, Real-Time Collision Detection, 5.1.5."""
    ab, ac = b - a, c - a
    ap, bp, cp = p - a, p - b, p - c
    d1, d2 = (ab * ap).sum(1), (ac * ap).sum(1)
    d3, d4 = (ab * bp).sum(1), (ac * bp).sum(1)
    d5, d6 = (ab * cp).sum(1), (ac * cp).sum(1)
    va, vb, vc = d3 * d6 - d5 * d4, d5 * d2 - d1 * d6, d1 * d4 - d3 * d2
    out = np.empty_like(p)
    todo = np.ones(len(p), bool)

    def take(mask, value):
        mask &= todo
        out[mask] = value[mask] if value.ndim == 2 else value
        todo[mask] = False

    with np.errstate(divide="ignore", invalid="ignore"):
        take((d1 <= 0) & (d2 <= 0), a)
        take((d3 >= 0) & (d4 <= d3), b)
        take((d6 >= 0) & (d5 <= d6), c)
        take((vc <= 0) & (d1 >= 0) & (d3 <= 0), a + (d1 / (d1 - d3))[:, None] * ab)
        take((vb <= 0) & (d2 >= 0) & (d6 <= 0), a + (d2 / (d2 - d6))[:, None] * ac)
        take((va <= 0) & (d4 >= d3) & (d5 >= d6),
             b + ((d4 - d3) / ((d4 - d3) + (d5 - d6)))[:, None] * (c - b))
        total = va + vb + vc
        take(np.ones(len(p), bool), a + (vb / total)[:, None] * ab + (vc / total)[:, None] * ac)
    return out


class MeshGeometry:
    """One link's mesh (link frame) with what the bounded fit asks of it: distances to the
    surface, candidate centres with their depths, and the band of points at distance p."""

    def __init__(self, tris: np.ndarray):
        self.tris = tris
        flat = tris.reshape(-1, 3)
        self.lo, self.hi = flat.min(axis=0), flat.max(axis=0)
        self.diag = float(np.linalg.norm(self.hi - self.lo))
        self.volume = abs(mesh_volume(tris))
        self.samples = unique_points(split_long_edges(tris, SAMPLE_EDGE).reshape(-1, 3))[0]
        self.sample_tree = cKDTree(self.samples)
        # Every surface point is within SAMPLE_EDGE / sqrt(3) of a sample (a corner of its
        # small triangle), so the distance to the nearest sample overestimates by at most that.
        self.slack = SAMPLE_EDGE / math.sqrt(3)
        self.pieces = split_long_edges(tris, INDEX_EDGE)
        centroids = self.pieces.mean(axis=1)
        self.piece_reach = float(np.linalg.norm(self.pieces - centroids[:, None], axis=2).max())
        self.piece_tree = cKDTree(centroids)
        self._candidates = None
        self._band = None

    def approx_distance(self, q: np.ndarray, bound: float | np.ndarray = np.inf) -> np.ndarray:
        """Distance to the nearest surface sample: the exact distance is in [d - slack, d].
        inf where that is beyond bound (queries far from the surface are slow otherwise)."""
        bound = np.broadcast_to(np.asarray(bound, float), (len(q),))
        out = np.full(len(q), np.inf)
        finite = np.isfinite(bound)
        if (~finite).any():
            out[~finite] = self.sample_tree.query(q[~finite], workers=-1)[0]
        if finite.any():
            # One bound per query call: group by value (few distinct values in practice).
            values, groups = np.unique(bound[finite], return_inverse=True)
            rows = np.nonzero(finite)[0]
            if len(values) > 8:
                values, groups = np.array([values.max()]), np.zeros(len(rows), np.int64)
            for k, v in enumerate(values):
                sel = rows[groups == k]
                out[sel] = self.sample_tree.query(q[sel], workers=-1, distance_upper_bound=v)[0]
        return out

    def distance(self, q: np.ndarray, chunk: int = 4000) -> np.ndarray:
        """Exact distance from each point to the mesh surface: the nearest triangle piece lies
        within the nearest sample's distance, so only pieces whose centroid is within that
        plus the largest centroid-to-corner distance are tried."""
        out = np.empty(len(q))
        for start in range(0, len(q), chunk):
            qq = q[start:start + chunk]
            near = self.approx_distance(qq)
            lists = self.piece_tree.query_ball_point(qq, near + self.piece_reach + 1e-9, workers=-1)
            counts = np.fromiter((len(x) for x in lists), np.int64, len(lists))
            pieces = np.fromiter((i for x in lists for i in x), np.int64, int(counts.sum()))
            rows = np.repeat(np.arange(len(qq)), counts)
            t = self.pieces[pieces]
            d = np.linalg.norm(qq[rows] - closest_points_on_triangles(qq[rows], t[:, 0], t[:, 1], t[:, 2]),
                               axis=1)
            best = np.full(len(qq), np.inf)
            np.minimum.at(best, rows, d)
            out[start:start + chunk] = best
        return out

    def medial_points(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """About MEDIAL_SAMPLES surface points s (one per grid cell), their outward normals n and
        the radius t of the largest inscribed ball touching s (shrinking-ball iteration)."""
        spacing = math.sqrt(4 * triangle_areas(self.tris).sum() / MEDIAL_SAMPLES)
        pieces = split_long_edges(self.tris, spacing)
        s, n = pieces.mean(axis=1), unit_normals(pieces)
        _, first = np.unique(np.floor((s - self.lo) / spacing).astype(np.int64), axis=0, return_index=True)
        first = np.sort(first)
        s, n = s[first], n[first]
        t = np.full(len(s), 0.5 * self.diag)
        active = np.arange(len(s))
        for _ in range(MEDIAL_ITERATIONS):
            d, j = self.sample_tree.query(s[active] - t[active, None] * n[active], workers=-1)
            shrinking = d < t[active] - self.slack - 1e-6
            active, j = active[shrinking], j[shrinking]
            if not len(active):
                break
            to_q = s[active] - self.samples[j]
            along = 2 * (to_q * n[active]).sum(axis=1)
            ball = (to_q * to_q).sum(axis=1) / np.maximum(along, 1e-12)
            t[active] = np.where(along > 1e-12, np.minimum(t[active], ball), 0.5 * t[active])
        return s, n, t

    def candidates(self) -> tuple[np.ndarray, np.ndarray]:
        """Candidate centres inside the mesh and their exact depth below the surface: a grid
        of about GRID_CANDIDATES points plus medial points and points part-way to them."""
        if self._candidates is None:
            axes, grid = grid_points(self.lo, self.hi, (self.volume / GRID_CANDIDATES) ** (1 / 3))
            parts = [grid[inside_grid(self.tris, axes)]]
            s, n, t = self.medial_points()
            parts += [s - (f * t)[:, None] * n for f in MEDIAL_FRACTIONS]
            centres = np.concatenate(parts)
            centres = centres[inside_points(self.tris, centres)]
            self._candidates = (centres, self.distance(centres))
        return self._candidates

    def band(self, p: float) -> tuple[np.ndarray | None, float]:
        """Grid points (spacing BAND_STEP) outside the mesh whose distance to it may be p:
        every point at distance exactly p has one within delta = BAND_STEP * sqrt(3) / 2.
        Found via a coarse grid (spacing 2 BAND_STEP); the distances of the fine points are
        kept for bounds up to p + BAND_REACH. None when p is too small for the coarse grid
        (then only depth + p bounds the radii)."""
        h = BAND_STEP
        delta = h * math.sqrt(3) / 2
        cell = 2 * delta  # half-diagonal of a coarse cell
        # A fine point is on its coarse point's side of the surface when both are farther from
        # the surface than the cell's half-diagonal.
        if p - delta <= cell + self.slack:
            return None, 0.0
        if self._band is None or not (self._band[0] <= p <= self._band[1]):
            lo, hi = p, p + BAND_REACH
            top = hi + delta + self.slack
            axes, grid = grid_points(self.lo - top - 2 * h, self.hi + top + 2 * h, 2 * h)
            d = self.approx_distance(grid.reshape(-1, 3), top + cell).reshape(grid.shape[:3])
            near = (d - self.slack - cell <= top) & (d + cell >= lo - delta)
            near &= ~inside_grid(self.tris, axes)
            offsets = np.array([-0.5, 0.5]) * h
            o = np.stack(np.meshgrid(offsets, offsets, offsets, indexing="ij"), axis=-1).reshape(-1, 3)
            fine = (grid[near][:, None, :] + o[None]).reshape(-1, 3)
            fd = self.approx_distance(fine, top)
            keep = (fd >= lo - delta) & (fd - self.slack <= hi + delta)
            self._band = (lo, hi, fine[keep], fd[keep])
        _, _, points, d = self._band
        return points[(d >= p - delta) & (d - self.slack <= p + delta)], delta
