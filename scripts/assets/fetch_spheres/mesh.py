"""Reading the collision meshes (binary STL, placed by the link's collision origin) and
per-triangle measures of a triangle soup: volume, areas, normals, distinct corners.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:  # Type names used only in annotations.
    from .robot import LinkMesh


_STL_RECORD = np.dtype([("normal", "<f4", 3), ("corners", "<f4", (3, 3)), ("attribute", "<u2")])


def load_binary_stl(path: Path) -> np.ndarray:
    """Triangles of a binary STL as a (n, 3, 3) float64 array."""
    data = path.read_bytes()
    if len(data) < 84:
        raise ValueError(f"{path}: too short for a binary STL")
    count = int(np.frombuffer(data, "<u4", 1, 80)[0])
    if len(data) != 84 + 50 * count:
        raise ValueError(f"{path}: {len(data)} bytes, expected 84 + 50 * {count} (binary STL)")
    return np.frombuffer(data, _STL_RECORD, count, 84)["corners"].astype(np.float64)


def rpy_matrix(rpy) -> np.ndarray:
    """URDF fixed-axis roll-pitch-yaw: R = Rz(yaw) Ry(pitch) Rx(roll)."""
    r, p, y = rpy
    cr, sr, cp, sp, cy, sy = math.cos(r), math.sin(r), math.cos(p), math.sin(p), math.cos(y), math.sin(y)
    return np.array([[cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
                     [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
                     [-sp, cp * sr, cp * cr]])


def mesh_volume(tris: np.ndarray) -> float:
    """Signed volume of a closed triangle mesh (divergence theorem)."""
    return float(np.einsum("ij,ij->i", tris[:, 0], np.cross(tris[:, 1], tris[:, 2])).sum() / 6)


def unique_points(points: np.ndarray, tol: float = 1e-9) -> tuple[np.ndarray, np.ndarray]:
    """Distinct points (to tol) and, per input point, the index of its distinct point."""
    key = np.ascontiguousarray(np.round(points / tol).astype(np.int64)).view(np.dtype((np.void, 24)))
    _, first, inverse = np.unique(key.reshape(-1), return_index=True, return_inverse=True)
    return points[first], inverse.reshape(-1)


def triangle_areas(tris: np.ndarray) -> np.ndarray:
    """Area of each triangle."""
    return 0.5 * np.linalg.norm(np.cross(tris[:, 1] - tris[:, 0], tris[:, 2] - tris[:, 0]), axis=1)


def unit_normals(tris: np.ndarray) -> np.ndarray:
    """Unit normal of each triangle (right-hand rule; zero for degenerate triangles)."""
    n = np.cross(tris[:, 1] - tris[:, 0], tris[:, 2] - tris[:, 0])
    length = np.linalg.norm(n, axis=1)
    return n / np.where(length > 0, length, 1.0)[:, None]


def link_triangles(spec: LinkMesh, mesh_dir: Path) -> np.ndarray:
    """A link's collision mesh as triangles in the link frame (placed by its collision origin)."""
    path = mesh_dir / spec.file
    if not path.is_file():
        raise FileNotFoundError(f"{path}: collision mesh for {spec.link} not found (see --meshes)")
    tris = load_binary_stl(path)
    return tris @ rpy_matrix(spec.rpy).T + np.asarray(spec.xyz, float)
