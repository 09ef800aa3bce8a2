"""What a cover must hold ("items": small surface triangles and interior points), for both
fits, and what both fits do with a set of spheres over them: the radius each centre needs per
item, and rounding the written numbers without uncovering an item.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from .enclosing_ball import min_enclosing_ball
from .mesh import triangle_areas, unique_points
from .params import (ELEMENT_EDGE_FRACTION, ELEMENT_EDGE_MAX, ELEMENT_EDGE_MIN, ITEM_EDGE_FACTOR,
                     ROUND)
from .subdivision import split_long_edges

if TYPE_CHECKING:  # Type names used only in annotations.
    from .mesh_geometry import MeshGeometry


def element_edge(diag: float) -> float:
    """Item edge length for a link of bounding-box diagonal diag: ELEMENT_EDGE_FRACTION of it,
    clamped to [ELEMENT_EDGE_MIN, ELEMENT_EDGE_MAX]."""
    return float(np.clip(diag * ELEMENT_EDGE_FRACTION, ELEMENT_EDGE_MIN, ELEMENT_EDGE_MAX))


class HeldItems:
    """Items held by spheres: each is three corner indices into points (an interior point
    repeats one index three times); a sphere holds an item when it holds its corners."""

    points: np.ndarray
    corners: np.ndarray

    def reach(self, centre: np.ndarray) -> np.ndarray:
        """Per item: the radius a sphere at centre needs to hold it."""
        return np.linalg.norm(self.points - centre, axis=1)[self.corners].max(axis=1)


def reach_matrix(items: HeldItems, centres: np.ndarray) -> np.ndarray:
    """(items, centres): the radius a sphere at each centre needs to hold each item."""
    return np.stack([items.reach(c) for c in centres], axis=1)


def round_spheres(items: HeldItems, centres: np.ndarray, radii: np.ndarray, margin: float):
    """Round centres to ROUND and radii up to ROUND, keeping every item held: each item stays
    with the sphere that held it with the most room (a sphere that is nobody's best holder is
    dropped); radii are recomputed from the rounded centres. (The bounded fit aims
    ROUNDING_ALLOWANCE below its bounds, which this can use up.)"""
    reach = reach_matrix(items, centres) + margin
    owner = np.argmax(radii[None, :] - reach, axis=1)
    used = np.unique(owner)
    rounded = np.round(centres[used] / ROUND) * ROUND
    out = [math.ceil((items.reach(c)[owner == j].max() + margin) / ROUND) * ROUND
           for j, c in zip(used, rounded)]
    return rounded, np.array(out)


class CoverItems(HeldItems):
    """What the k-centre fit must cover: small surface triangles (three corners each) and
    interior points (one point, stored as a triangle with three equal corners)."""

    def __init__(self, tris: np.ndarray, max_edge: float, interior: np.ndarray):
        small = split_long_edges(tris, max_edge).reshape(-1, 3)
        key = np.round(small / 1e-9).astype(np.int64)
        _, first, inverse = np.unique(key, axis=0, return_index=True, return_inverse=True)
        n = len(first)
        self.points = np.concatenate([small[first], interior])
        inner = np.arange(n, n + len(interior))
        self.corners = np.concatenate([inverse.reshape(-1, 3), np.stack([inner] * 3, axis=1)])

    def ball_around(self, selected: np.ndarray) -> tuple[np.ndarray, float]:
        """The minimum enclosing ball of the selected items' corners."""
        return min_enclosing_ball(self.points[np.unique(self.corners[selected].ravel())])


@dataclass
class Items(HeldItems):
    """What a bounded cover must hold: small surface triangles (three corners) and interior
    points (stored with three equal corners). points[corners] are the corner coordinates."""
    points: np.ndarray
    corners: np.ndarray  # (n, 3) point indices
    surface: int  # the first `surface` items are triangles
    weight: np.ndarray

    @staticmethod
    def build(surface: np.ndarray, interior: np.ndarray) -> "Items":
        points, inverse = unique_points(surface.reshape(-1, 3))
        n = len(points)
        points = np.concatenate([points, interior])
        corners = np.concatenate([inverse.reshape(-1, 3),
                                  np.repeat(np.arange(n, n + len(interior))[:, None], 3, axis=1)])
        area = triangle_areas(surface)
        weight = np.concatenate([area, np.full(len(interior), area.mean() * 0.1)])
        return Items(points, corners, len(surface), weight)


def item_edge(geo: MeshGeometry, p: float, margin: float) -> float:
    """Edge length of the bounded fit's surface items at protrusion p: the k-centre element
    edge, or less when p - margin is small (ITEM_EDGE_FACTOR)."""
    return min(element_edge(geo.diag), ITEM_EDGE_FACTOR * (p - margin))
