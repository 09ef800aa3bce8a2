"""The minimum enclosing ball of a point set (Welzl's algorithm on a growing core set),
which the k-centre fit moves its centres to.
"""

from __future__ import annotations

import numpy as np


def _ball_on(points: np.ndarray) -> tuple[np.ndarray, float]:
    """Smallest ball with all (up to four) points on its boundary."""
    origin = points[0]
    if len(points) == 1:
        return origin.copy(), 0.0
    rel = points[1:] - origin
    lam = np.linalg.lstsq(rel @ rel.T, 0.5 * (rel * rel).sum(axis=1), rcond=None)[0]
    centre = origin + rel.T @ lam
    return centre, float(np.linalg.norm(points - centre, axis=1).max())


def _welzl(points: np.ndarray, todo: int, boundary: list[int]) -> tuple[np.ndarray, float]:
    """Welzl's recursion over points[:todo] with the given boundary points."""
    if todo == 0 or len(boundary) == 4:
        return _ball_on(points[boundary]) if boundary else (np.zeros(3), -1.0)
    centre, radius = _welzl(points, todo - 1, boundary)
    if radius >= 0 and np.linalg.norm(points[todo - 1] - centre) <= radius * (1 + 1e-12) + 1e-15:
        return centre, radius
    return _welzl(points, todo - 1, boundary + [todo - 1])


def min_enclosing_ball(points: np.ndarray) -> tuple[np.ndarray, float]:
    """Exact (to rounding) minimum enclosing ball: Welzl on a core set that grows by the
    farthest point until it holds everything. Returns centre and the max distance to it."""
    a = int(np.argmax(((points - points.mean(axis=0)) ** 2).sum(axis=1)))
    b = int(np.argmax(((points - points[a]) ** 2).sum(axis=1)))
    core = [a] if a == b else [a, b]
    while True:
        centre, radius = _welzl(points[core], len(core), [])
        dist = np.linalg.norm(points - centre, axis=1)
        far = int(np.argmax(dist))
        if dist[far] <= radius * (1 + 1e-9) + 1e-12 or far in core:
            return centre, float(dist.max())
        core.append(far)
