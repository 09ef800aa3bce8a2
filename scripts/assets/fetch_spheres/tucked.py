"""The tucked pose: forward kinematics over the joint table and the keep-out that makes the
arm's spheres clear the body's in Fetch's stowed pose (arm links keep a distance from the body
meshes, body links from the fitted arm spheres), and the check of the result.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from .mesh import rpy_matrix
from .params import KEEP_OUT_CLEARANCE, KEEP_OUT_DISTANCE, ROUNDING_ALLOWANCE
from .robot import JOINTS, LINK_MESHES, ROOT_LINK, TUCKED, TUCKED_ARM, TUCKED_BODY

if TYPE_CHECKING:  # Type names used only in annotations.
    from .mesh_geometry import MeshGeometry


@dataclass
class Limit:
    """Upper bounds on sphere radii from the tucked pose (see KEEP_OUT_*): spheres centred at
    c may reach no closer than `keep` to the meshes (arm links), or than `clearance` to the
    given spheres (body links). Everything in this link's frame."""
    meshes: list[tuple[MeshGeometry, np.ndarray]]  # (geometry, 4x4 from this link to its frame)
    keep: float
    spheres: np.ndarray  # (n, 4) centre and radius
    clearance: float

    def __call__(self, c: np.ndarray, r: np.ndarray) -> np.ndarray:
        r = r.copy()
        for geo, t in self.meshes:
            q = c @ t[:3, :3].T + t[:3, 3]
            reach = np.minimum(r, 1.0) + self.keep
            near = np.nonzero(((q > geo.lo - reach[:, None]) & (q < geo.hi + reach[:, None])).all(axis=1))[0]
            if len(near):
                near = near[geo.approx_distance(q[near], reach[near].max() + geo.slack) - geo.slack
                            < reach[near]]
            if len(near):
                r[near] = np.minimum(r[near], geo.distance(q[near]) - self.keep)
        if len(self.spheres):
            for start in range(0, len(c), 20000):
                d = np.linalg.norm(c[start:start + 20000, None, :] - self.spheres[None, :, :3], axis=2)
                r[start:start + 20000] = np.minimum(
                    r[start:start + 20000], (d - self.spheres[None, :, 3]).min(axis=1) - self.clearance)
        return r


def axis_rotation(axis, angle: float) -> np.ndarray:
    """Rotation by angle about axis (Rodrigues' formula)."""
    k = np.asarray(axis, float) / np.linalg.norm(axis)
    cross = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    return np.eye(3) + math.sin(angle) * cross + (1 - math.cos(angle)) * cross @ cross


def link_poses(q: dict[str, float]) -> dict[str, np.ndarray]:
    """Forward kinematics over JOINTS: each link's 4x4 pose in the base_link frame."""
    poses = {ROOT_LINK: np.eye(4)}
    for j in JOINTS:  # a parent's joint always comes before its children's
        origin = np.eye(4)
        origin[:3, :3], origin[:3, 3] = rpy_matrix(j.rpy), j.xyz
        motion = np.eye(4)
        value = q.get(j.name, 0.0)
        if j.type in ("revolute", "continuous"):
            motion[:3, :3] = axis_rotation(j.axis, value)
        elif j.type == "prismatic":
            motion[:3, 3] = np.asarray(j.axis, float) * value
        poses[j.child] = poses[j.parent] @ origin @ motion
    return poses


def adjacent(a: str, b: str) -> bool:
    """privmap's adjacency (exempt from self-collision): one link is the other's nearest
    ancestor that has spheres."""
    parent = {j.child: j.parent for j in JOINTS}
    with_spheres = {spec.link for spec in LINK_MESHES}

    def up(link: str) -> str | None:
        link = parent.get(link)
        while link is not None and link not in with_spheres:
            link = parent.get(link)
        return link

    return up(a) == b or up(b) == a


def keep_out_pairs() -> list[tuple[str, str]]:
    """The (arm link, body link) pairs the tucked-pose keep-out applies to (adjacent ones exempt)."""
    return [(a, b) for a in TUCKED_ARM for b in TUCKED_BODY if not adjacent(a, b)]


def relative(poses: dict[str, np.ndarray], frm: str, to: str) -> np.ndarray:
    """4x4 taking points in link frm's frame to link to's frame."""
    return np.linalg.inv(poses[to]) @ poses[frm]


def keep_out_limit(link: str, geometries: dict[str, MeshGeometry], fits: dict[str, "LinkFit"]) -> Limit | None:
    """The tucked-pose bound for one link: an arm link keeps KEEP_OUT_DISTANCE from the body
    meshes; a body link keeps KEEP_OUT_CLEARANCE from the (already fitted) arm spheres. Both
    add ROUNDING_ALLOWANCE for the rounding of the written numbers."""
    poses = link_poses(TUCKED)
    pairs = keep_out_pairs()
    meshes = [(geometries[b], relative(poses, link, b)) for a, b in pairs if a == link]
    spheres = []
    for a, b in pairs:
        if b == link:
            t = relative(poses, a, link)
            fit = fits[a]
            spheres.append(np.column_stack([fit.centres @ t[:3, :3].T + t[:3, 3], fit.radii]))
    if not meshes and not spheres:
        return None
    return Limit(meshes, KEEP_OUT_DISTANCE + ROUNDING_ALLOWANCE,
                 np.concatenate(spheres) if spheres else np.zeros((0, 4)),
                 KEEP_OUT_CLEARANCE + ROUNDING_ALLOWANCE)


def tucked_clearances(fits: dict[str, "LinkFit"]) -> list[tuple[float, str, str]]:
    """Per arm/body pair (adjacent pairs excluded), the smallest sphere-to-sphere distance in
    the tucked pose (negative: overlap), smallest first."""
    poses = link_poses(TUCKED)
    out = []
    for a, b in keep_out_pairs():
        if a in fits and b in fits:
            t = relative(poses, a, b)
            ca = fits[a].centres @ t[:3, :3].T + t[:3, 3]
            d = np.linalg.norm(ca[:, None] - fits[b].centres[None], axis=2)
            out.append((float((d - fits[a].radii[:, None] - fits[b].radii[None]).min()), a, b))
    return sorted(out)
