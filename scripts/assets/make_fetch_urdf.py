#!/usr/bin/python3
"""Write privmap's Fetch robot model, scenes/robots/fetch.urdf.

The URDF has two parts, both produced here:

Kinematics
    The table JOINTS below holds the published Fetch numbers (joint names and types, parent and
    child links, origins, axes, limits). It is the script's own data: nothing is read from a
    reference URDF at run time. Continuous joints get no lower/upper limit (the loader bounds
    them to [-pi, pi]). Visuals and inertials are left out: privmap only uses collision spheres.

Collision spheres
    Each link listed in LINK_MESHES gets spheres that cover its Fetch collision mesh (binary
    STL, read from --meshes, placed by the link's collision origin). The cover is exact, not
    sampled: every point of the mesh surface lies at least --margin inside some sphere. What
    is covered ("items"): the surface split by longest-edge bisection into small triangles (a
    sphere contains a triangle exactly when it contains its three corners, so "all three
    corners within radius - margin of one sphere" certifies the whole surface), plus grid
    points inside the solid (about INTERIOR_POINTS, found by ray parity along x, y and z with
    a majority vote) as one-point items, so the spheres also fill the solid.

    Protrusion, the quantity the default fit bounds: the largest distance from a point of the
    union of a link's spheres to the link's mesh, points inside the mesh counting 0 (the
    one-sided Hausdorff distance from the union to the solid: how far the spheres reach into
    free space around the link).

    Bounded fit (default, --fit bounded). Each link gets the fewest spheres whose protrusion
    is at most a bound p. p starts at --max-protrusion; while the cover needs more spheres
    than the link's cap (LinkMesh.max_spheres), p grows in PROTRUSION_STEP steps (a guess
    from the count first, then up to BISECT_ATTEMPTS bisection steps back down). Per p:

    1. Items: surface triangles with edges <= ITEM_EDGE_FACTOR * (p - margin) (and the
       k-centre rule below), split further where the tucked-pose keep-out (below) leaves
       too little room, until a sphere centred at the piece's own centroid could hold it;
       so a cover always exists.
    2. Candidate centres inside the mesh: a grid of about GRID_CANDIDATES points, plus for
       about MEDIAL_SAMPLES surface points the centre of the largest inscribed ball touching
       there (shrinking-ball iteration: an approximate medial axis) and points MEDIAL_FRACTIONS
       of the way to it, plus, for pieces no candidate holds, the piece centroid. Each gets
       the largest radius the bound allows, r(c) = max(depth(c) + p, dist(c, band) - delta):
       a. depth(c) is the exact distance from c to the surface. A point x of the ball outside
          the mesh is reached from c across the surface at some s with |s - c| >= depth(c),
          so its distance to the mesh is at most |x - s| <= r - depth(c) <= p.
       b. band: grid points (spacing BAND_STEP) outside the mesh whose distance to it may be
          p, so that every point at distance exactly p has one within delta = BAND_STEP *
          sqrt(3) / 2. A ball around c (inside) that reached a point farther than p would
          cross distance p at some y with |y - c| <= r, and y has a band point within delta:
          impossible when r <= dist(c, band) - delta. This lets spheres span slots and
          pockets (torso_lift_link, base_link) where depth alone is small.
       The distances come from surface samples (spacing SAMPLE_EDGE; the exact distance is
       within SAMPLE_EDGE / sqrt(3) below) and, for depth, exact point-triangle distances.
    3. Set cover: the fewest candidates that hold every item (each with margin). The LP
       relaxation is solved by row generation (HiGHS via scipy.optimize), then the integer
       problem over the LP's support and a greedy cover (within ILP_GAP, at most ILP_NODES
       nodes); costs are 1 plus a 1e-3 share of the radius, so among equal counts smaller
       spheres win. Then each sphere (largest first) shrinks to what the items only it holds
       need; centres stay, so every bound above still holds.
    4. Centres are rounded to 0.1 mm, radii recomputed from the rounded centres and rounded
       up; the fit aims ROUNDING_ALLOWANCE inside every bound so the written numbers keep it.

    Tucked pose. In Fetch's stowed pose TUCKED the real meshes of the arm and the body
    (TUCKED_ARM, TUCKED_BODY) are only 21-58 mm apart. The arm links are fitted first, and
    with an extra bound: in the tucked pose an arm sphere stays KEEP_OUT_DISTANCE from the
    body meshes. The body links are fitted next and stay KEEP_OUT_CLEARANCE from those arm
    spheres. So in the tucked pose no arm sphere touches a body sphere, by construction;
    the script checks it and reports the closest pair. Pairs that privmap treats as adjacent
    (shoulder_pan_link / torso_lift_link) are exempt.

    k-centre fit (--fit kcentre; the earlier method, no protrusion bound): LinkMesh.spheres
    spheres per link by Lloyd iterations for the k-centre problem, from a principal-axis
    start and RESTARTS farthest-point starts (each item goes to the centre whose sphere
    would need the smallest radius to hold it, then each centre moves to the minimum
    enclosing ball of its items, by Welzl's algorithm on a growing core set); shrinking
    (each sphere, largest first, replaced by the minimum enclosing ball of the items no other
    sphere holds); the start with the smallest union volume wins; rounding as above. Its
    items have edges <= ELEMENT_EDGE_FRACTION of the link's bounding-box diagonal, clamped
    to [ELEMENT_EDGE_MIN, ELEMENT_EDGE_MAX].

    Both fits check the written spheres against the mesh again: every item, every mesh
    vertex and edge midpoint and area-weighted random surface points must lie at least
    margin inside a sphere; the bounded fit also re-checks the keep-out and measures the
    protrusion (below), which must not exceed the link's bound. The script fails otherwise.
    The left finger and wheel reuse the right one's centres mirrored in y (radii are refitted
    on their own mesh), so the pairs are symmetric. Everything is deterministic (seeded from
    the link name where random), so two runs write identical bytes, whatever --jobs.

    Per link the script reports on stderr: sphere count and cap; the protrusion bound used;
    the coverage gap, the largest distance from a surface point to the nearest sphere
    boundary (negative: inside, and at most -margin); the union volume over the mesh volume;
    the measured protrusion: PROTRUSION_DIRECTIONS points on each sphere (Fibonacci lattice)
    that lie in no other sphere and outside the mesh, the largest exact distance from one of
    them to the mesh; and the seconds spent. Then the closest arm/body pair in the tucked pose.

Notes
    The margin (default 5 mm) is pure clearance: the cover is exact, so no part of it is
    spent on sampling gaps. Interior points are covered at grid resolution only (small
    pockets between spheres deep inside a link are possible and harmless); next to the
    keep-out an interior point no sphere may hold is left out.
    Sharp convex edges and the margin set the sphere count: a sphere that holds a 90-degree
    edge with margin m and protrudes at most p from both faces holds at most 2 sqrt(2) (p - m)
    of it, and the flat end cap of an arm tube of radius a (about 52 mm) is held by a single
    sphere only when p - m >= a / (1 + sqrt(2)), about 21.5 mm. Hence the 30 mm default, at
    which the arm links need 2-9 spheres each, and the caps, under which the large boxy links
    (base, torso, bellows) end near 45-50 mm (about 200 spheres in all; see the table).
    Run time: about 2-3 minutes with two cores (--jobs), 4-5 with one; needs scipy
    (Debian: python3-scipy) besides numpy.
    base_link and the wheels reach below z = 0, so they must be exempt from the floor test.
    The published numbers give the wheel, torso_lift and torso_fixed joints a roll of
    -6.1e-17 rad; it is written as 0.

Usage:
    scripts/assets/make_fetch_urdf.py                 # writes scenes/robots/fetch.urdf
    scripts/assets/make_fetch_urdf.py --check         # exit 1 if that file is out of date
    scripts/assets/make_fetch_urdf.py -v              # also report each bounded fit attempt
"""

from __future__ import annotations

import argparse
import heapq
import math
import multiprocessing
import os
import sys
import time
import zlib
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from asset_output import write_or_check

try:  # Debian: python3-scipy
    from scipy import sparse
    from scipy.optimize import Bounds, LinearConstraint, linprog, milp
    from scipy.spatial import cKDTree
except ImportError:  # pragma: no cover - reported by main()
    sparse = None

REPO_ROOT = Path(__file__).resolve().parents[2]
DEFAULT_MESHES = REPO_ROOT.parent / "shared" / "reference" / "fetch" / "collision_meshes"
DEFAULT_OUT = REPO_ROOT / "scenes" / "robots" / "fetch.urdf"

DEFAULT_MARGIN = 0.005  # m: every surface point lies at least this far inside a sphere
DEFAULT_MAX_PROTRUSION = 0.030  # m: bounded fit, protrusion target for every link

# Bounded fit (see the module docstring).
SAMPLE_EDGE = 0.003  # m: surface samples for distance bounds (within SAMPLE_EDGE/sqrt(3))
INDEX_EDGE = 0.01  # m: triangle pieces for exact point-to-surface distances
GRID_CANDIDATES = 2000  # interior grid points as candidate centres
MEDIAL_SAMPLES = 2000  # surface points whose medial (inscribed-ball) centres are candidates
MEDIAL_FRACTIONS = (1.0, 0.6)  # candidates at these fractions of the inscribed-ball radius
MEDIAL_ITERATIONS = 30
BAND_STEP = 0.004  # m: grid of the band of points at distance p outside the mesh
BAND_REACH = 0.03  # m: one band grid serves bounds from p to p + this
ITEM_EDGE_FACTOR = 0.5  # surface pieces have edges <= this times (protrusion - margin)
REFINE_LEVELS = 4  # pieces are split at most this often to fit next to a keep-out
DOMINANCE_ROWS = 8000  # row-dominance reduction for the integer problem up to this size
HOPELESS = 1.7  # a greedy cover this many times the cap: a larger bound is tried at once
GREEDY_EXCESS = 1.3  # typical greedy count / LP bound
ILP_GAP = 0.02  # stop the integer search within this share of the optimum
ILP_NODES = 1000  # or after this many branch-and-bound nodes (the best cover found so far)
LP_ROWS = 1000  # rows per round of the LP's row generation
ROUNDING_ALLOWANCE = 0.0003  # m: the fit aims this far inside its bounds; rounding uses it up
PROTRUSION_STEP = 0.0025  # m: bound increments when a link's sphere cap binds
BISECT_ATTEMPTS = 2  # fits spent narrowing the bound down after the first that fits
PROTRUSION_LIMIT = 0.15  # m: give up beyond this
KEEP_OUT_DISTANCE = 0.013  # m: tucked pose, arm spheres stay this far from the body meshes
KEEP_OUT_CLEARANCE = 0.001  # m: tucked pose, body spheres stay this far from the arm spheres

# k-centre fit (--fit kcentre; see the module docstring).
ELEMENT_EDGE_FRACTION = 1.0 / 40.0
ELEMENT_EDGE_MIN = 0.004  # m
ELEMENT_EDGE_MAX = 0.02  # m
INTERIOR_POINTS = 1500
RESTARTS = 8
LLOYD_ITERATIONS = 40
SHRINK_ROUNDS = 30
CHECK_SAMPLES_PER_M2 = 200_000  # random surface points for the final check
PROTRUSION_DIRECTIONS = 400  # points per sphere for the measured protrusion
ROUND = 1e-4  # m: written precision of centres and radii


# ----------------------------------------------------------------------------------------------
# Kinematics: the published Fetch numbers.


@dataclass(frozen=True)
class Joint:
    name: str
    type: str  # fixed, revolute, continuous, prismatic
    parent: str
    child: str
    xyz: tuple[float, float, float] = (0.0, 0.0, 0.0)
    rpy: tuple[float, float, float] = (0.0, 0.0, 0.0)
    axis: tuple[float, float, float] | None = None  # movable joints only
    lower: float | None = None  # revolute and prismatic only
    upper: float | None = None
    velocity: float | None = None
    effort: float | None = None


ROOT_LINK = "base_link"

# In tree order; each joint's child is written right after its parent's subtree starts.
JOINTS: tuple[Joint, ...] = (
    Joint("r_wheel_joint", "continuous", "base_link", "r_wheel_link",
          xyz=(0.0012914, -0.18738, 0.055325), axis=(0, 1, 0), velocity=17.4, effort=8.85),
    Joint("l_wheel_joint", "continuous", "base_link", "l_wheel_link",
          xyz=(0.0012914, 0.18738, 0.055325), axis=(0, 1, 0), velocity=17.4, effort=8.85),
    Joint("torso_lift_joint", "prismatic", "base_link", "torso_lift_link",
          xyz=(-0.086875, 0, 0.37743), axis=(0, 0, 1),
          lower=0.0, upper=0.38615, velocity=0.1, effort=450.0),
    Joint("head_pan_joint", "revolute", "torso_lift_link", "head_pan_link",
          xyz=(0.053125, 0, 0.603001417713939), axis=(0, 0, 1),
          lower=-1.57, upper=1.57, velocity=1.57, effort=0.32),
    Joint("head_tilt_joint", "revolute", "head_pan_link", "head_tilt_link",
          xyz=(0.14253, 0, 0.057999), axis=(0, 1, 0),
          lower=-0.76, upper=1.45, velocity=1.57, effort=0.68),
    Joint("shoulder_pan_joint", "revolute", "torso_lift_link", "shoulder_pan_link",
          xyz=(0.119525, 0, 0.34858), axis=(0, 0, 1),
          lower=-1.6056, upper=1.6056, velocity=1.256, effort=33.82),
    Joint("shoulder_lift_joint", "revolute", "shoulder_pan_link", "shoulder_lift_link",
          xyz=(0.117, 0, 0.06), axis=(0, 1, 0),
          lower=-1.221, upper=1.518, velocity=1.454, effort=131.76),
    Joint("upperarm_roll_joint", "continuous", "shoulder_lift_link", "upperarm_roll_link",
          xyz=(0.219, 0, 0), axis=(1, 0, 0), velocity=1.571, effort=76.94),
    Joint("elbow_flex_joint", "revolute", "upperarm_roll_link", "elbow_flex_link",
          xyz=(0.133, 0, 0), axis=(0, 1, 0),
          lower=-2.251, upper=2.251, velocity=1.521, effort=66.18),
    Joint("forearm_roll_joint", "continuous", "elbow_flex_link", "forearm_roll_link",
          xyz=(0.197, 0, 0), axis=(1, 0, 0), velocity=1.571, effort=29.35),
    Joint("wrist_flex_joint", "revolute", "forearm_roll_link", "wrist_flex_link",
          xyz=(0.1245, 0, 0), axis=(0, 1, 0),
          lower=-2.16, upper=2.16, velocity=2.268, effort=25.7),
    Joint("wrist_roll_joint", "continuous", "wrist_flex_link", "wrist_roll_link",
          xyz=(0.1385, 0, 0), axis=(1, 0, 0), velocity=2.268, effort=7.36),
    Joint("gripper_axis", "fixed", "wrist_roll_link", "gripper_link", xyz=(0.16645, 0, 0)),
    Joint("r_gripper_finger_joint", "prismatic", "gripper_link", "r_gripper_finger_link",
          xyz=(0, 0.015425, 0), axis=(0, 1, 0),
          lower=0.0, upper=0.05, velocity=0.05, effort=60.0),
    Joint("l_gripper_finger_joint", "prismatic", "gripper_link", "l_gripper_finger_link",
          xyz=(0, -0.015425, 0), axis=(0, -1, 0),
          lower=0.0, upper=0.05, velocity=0.05, effort=60.0),
    Joint("bellows_joint", "prismatic", "torso_lift_link", "bellows_link", axis=(0, 0, -1),
          lower=0.0, upper=0.4, velocity=0.1, effort=5.0),
    Joint("bellows_joint2", "fixed", "torso_lift_link", "bellows_link2"),
    Joint("estop_joint", "fixed", "base_link", "estop_link",
          xyz=(-0.12465, 0.23892, 0.31127), rpy=(1.5708, 0, 0)),
    Joint("laser_joint", "fixed", "base_link", "laser_link",
          xyz=(0.235, 0, 0.2878), rpy=(3.14159265359, 0, 0)),
    Joint("torso_fixed_joint", "fixed", "base_link", "torso_fixed_link",
          xyz=(-0.086875, 0, 0.377425)),
    Joint("head_camera_joint", "fixed", "head_tilt_link", "head_camera_link",
          xyz=(0.055, 0, 0.0225)),
    Joint("head_camera_rgb_joint", "fixed", "head_camera_link", "head_camera_rgb_frame",
          xyz=(0, 0.02, 0)),
    Joint("head_camera_rgb_optical_joint", "fixed", "head_camera_rgb_frame",
          "head_camera_rgb_optical_frame", rpy=(-1.57079632679, 0, -1.57079632679)),
    Joint("head_camera_depth_joint", "fixed", "head_camera_link", "head_camera_depth_frame",
          xyz=(0, 0.045, 0)),
    Joint("head_camera_depth_optical_joint", "fixed", "head_camera_depth_frame",
          "head_camera_depth_optical_frame", rpy=(-1.57079632679, 0, -1.57079632679)),
)


# ----------------------------------------------------------------------------------------------
# Which links get spheres: mesh file, collision origin (as in the Fetch description) and the
# sphere budget. Links not listed get none: bellows_link2 (a duplicate of bellows_link at the
# same pose while bellows_joint is at 0), estop_link and laser_link (no collision mesh in the
# reference set; both sit inside the base's spheres) and the camera frames.


@dataclass(frozen=True)
class LinkMesh:
    link: str
    file: str
    spheres: int  # --fit kcentre: sphere count
    max_spheres: int  # bounded fit: cap on the count (the protrusion bound grows past it)
    xyz: tuple[float, float, float] = (0.0, 0.0, 0.0)
    rpy: tuple[float, float, float] = (0.0, 0.0, 0.0)
    mirror_of: str | None = None  # reuse that link's centres mirrored in y


LINK_MESHES: tuple[LinkMesh, ...] = (
    LinkMesh("base_link", "base_link_collision.STL", 14, 48),
    LinkMesh("r_wheel_link", "r_wheel_link_collision.STL", 1, 2),
    LinkMesh("l_wheel_link", "l_wheel_link_collision.STL", 1, 2, mirror_of="r_wheel_link"),
    LinkMesh("torso_fixed_link", "torso_fixed_link.STL", 6, 24),
    LinkMesh("torso_lift_link", "torso_lift_link_collision.STL", 10, 48),
    LinkMesh("bellows_link", "bellows_link_collision.STL", 6, 16),
    LinkMesh("head_pan_link", "head_pan_link_collision.STL", 6, 16),
    LinkMesh("head_tilt_link", "head_tilt_link_collision.STL", 3, 8),
    LinkMesh("shoulder_pan_link", "shoulder_pan_link_collision.STL", 3, 8),
    LinkMesh("shoulder_lift_link", "shoulder_lift_link_collision.STL", 3, 8),
    LinkMesh("upperarm_roll_link", "upperarm_roll_link_collision.STL", 3, 8),
    LinkMesh("elbow_flex_link", "elbow_flex_link_collision.STL", 3, 10),
    LinkMesh("forearm_roll_link", "forearm_roll_link_collision.STL", 3, 10),
    LinkMesh("wrist_flex_link", "wrist_flex_link_collision.STL", 3, 10),
    LinkMesh("wrist_roll_link", "wrist_roll_link_collision.STL", 1, 8),
    LinkMesh("gripper_link", "gripper_link.STL", 4, 8),
    LinkMesh("r_gripper_finger_link", "r_gripper_finger_link.STL", 3, 4, xyz=(0, 0.101425, 0)),
    LinkMesh("l_gripper_finger_link", "l_gripper_finger_link.STL", 3, 4, xyz=(0, -0.101425, 0),
             mirror_of="r_gripper_finger_link"),
)


# The tucked pose (fetch.yaml's named state `tucked`, torso down, gripper closed): in it the
# arm's spheres must not touch the body's. Pairs that privmap treats as adjacent are exempt.
TUCKED = {"shoulder_pan_joint": 1.32, "shoulder_lift_joint": 1.40, "upperarm_roll_joint": -0.2,
          "elbow_flex_joint": 1.72, "forearm_roll_joint": 0.0, "wrist_flex_joint": 1.66,
          "wrist_roll_joint": 0.0}
TUCKED_ARM = ("shoulder_pan_link", "shoulder_lift_link", "upperarm_roll_link", "elbow_flex_link",
              "forearm_roll_link", "wrist_flex_link", "wrist_roll_link", "gripper_link",
              "r_gripper_finger_link", "l_gripper_finger_link")
TUCKED_BODY = ("base_link", "torso_lift_link", "torso_fixed_link", "bellows_link")


# ----------------------------------------------------------------------------------------------
# Geometry helpers.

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


def mesh_volume(tris: np.ndarray) -> float:
    return float(np.einsum("ij,ij->i", tris[:, 0], np.cross(tris[:, 1], tris[:, 2])).sum() / 6)


def fibonacci_sphere(n: int) -> np.ndarray:
    i = np.arange(n) + 0.5
    polar = np.arccos(1 - 2 * i / n)
    azimuth = math.pi * (1 + 5 ** 0.5) * i
    return np.stack([np.cos(azimuth) * np.sin(polar), np.sin(azimuth) * np.sin(polar),
                     np.cos(polar)], axis=1)


# ----------------------------------------------------------------------------------------------
# Minimum enclosing ball.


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


# ----------------------------------------------------------------------------------------------
# Sphere fitting.


class CoverItems:
    """What must be covered: small surface triangles (three corners each) and interior points
    (one point, stored as a triangle with three equal corners). points[items] are the corners."""

    def __init__(self, tris: np.ndarray, max_edge: float, interior: np.ndarray):
        small = split_long_edges(tris, max_edge).reshape(-1, 3)
        key = np.round(small / 1e-9).astype(np.int64)
        _, first, inverse = np.unique(key, axis=0, return_index=True, return_inverse=True)
        n = len(first)
        self.points = np.concatenate([small[first], interior])
        inner = np.arange(n, n + len(interior))
        self.items = np.concatenate([inverse.reshape(-1, 3), np.stack([inner] * 3, axis=1)])

    def reach(self, centre: np.ndarray) -> np.ndarray:
        """Per item: the radius a sphere at centre needs to hold it."""
        return np.linalg.norm(self.points - centre, axis=1)[self.items].max(axis=1)

    def ball_around(self, selected: np.ndarray) -> tuple[np.ndarray, float]:
        return min_enclosing_ball(self.points[np.unique(self.items[selected].ravel())])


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
        reach = np.stack([cover.reach(c) for c in centres], axis=1)
        owner = reach.argmin(axis=1)
        moved = centres.copy()
        for j in range(len(centres)):
            mine = owner == j
            if mine.any():
                moved[j] = cover.ball_around(mine)[0]
            else:
                moved[j] = cover.points[cover.items[int(np.argmax(reach.min(axis=1))), 0]]
        if np.allclose(moved, centres, rtol=0, atol=1e-7):
            return moved
        centres = moved
    return centres


def radii_for(cover: CoverItems, centres: np.ndarray, margin: float) -> np.ndarray:
    """Radii that cover every item, each item counted by its nearest centre."""
    reach = np.stack([cover.reach(c) for c in centres], axis=1)
    owner = reach.argmin(axis=1)
    return np.array([reach[owner == j, j].max() if (owner == j).any() else -margin
                     for j in range(len(centres))]) + margin


def shrink(cover: CoverItems, centres: np.ndarray, radii: np.ndarray, margin: float):
    """Replace each sphere by the smallest ball around the items only it holds; never
    uncovers an item, never grows a sphere; drops spheres that hold nothing of their own."""
    centres, radii = centres.copy(), radii.copy()
    reach = np.stack([cover.reach(c) for c in centres], axis=1) + margin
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
    pts = cover.points
    chosen = [pts[rng.integers(len(pts))]]
    dist = np.linalg.norm(pts - chosen[0], axis=1)
    for _ in range(k - 1):
        chosen.append(pts[int(np.argmax(dist))])
        dist = np.minimum(dist, np.linalg.norm(pts - chosen[-1], axis=1))
    return np.array(chosen)


def round_cover(cover: CoverItems, centres: np.ndarray, radii: np.ndarray, margin: float):
    """Round centres to ROUND and radii up to ROUND, keeping every item covered: each item
    stays with the sphere that held it with the most room; radii are recomputed from the
    rounded centres."""
    reach = np.stack([cover.reach(c) for c in centres], axis=1) + margin
    owner = np.argmax(radii[None, :] - reach, axis=1)
    used = np.unique(owner)  # a sphere that is nobody's best holder is not needed
    centres = np.round(centres[used] / ROUND) * ROUND
    out = []
    for j, c in zip(used, centres):
        need = cover.reach(c)[owner == j].max() + margin
        out.append(math.ceil(need / ROUND) * ROUND)
    return centres, np.array(out)


# ----------------------------------------------------------------------------------------------
# Bounded-protrusion fit (the default; see the module docstring).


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


def unique_points(points: np.ndarray, tol: float = 1e-9) -> tuple[np.ndarray, np.ndarray]:
    """Distinct points (to tol) and, per input point, the index of its distinct point."""
    key = np.ascontiguousarray(np.round(points / tol).astype(np.int64)).view(np.dtype((np.void, 24)))
    _, first, inverse = np.unique(key.reshape(-1), return_index=True, return_inverse=True)
    return points[first], inverse.reshape(-1)


def triangle_areas(tris: np.ndarray) -> np.ndarray:
    return 0.5 * np.linalg.norm(np.cross(tris[:, 1] - tris[:, 0], tris[:, 2] - tris[:, 0]), axis=1)


def unit_normals(tris: np.ndarray) -> np.ndarray:
    n = np.cross(tris[:, 1] - tris[:, 0], tris[:, 2] - tris[:, 0])
    length = np.linalg.norm(n, axis=1)
    return n / np.where(length > 0, length, 1.0)[:, None]


def grid_points(lo: np.ndarray, hi: np.ndarray, step: float) -> tuple[list[np.ndarray], np.ndarray]:
    axes = grid_axes(lo, hi, step)
    return axes, np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1)


def midpoint_split(tris: np.ndarray) -> np.ndarray:
    """Each triangle into four (corner triangles and the middle one)."""
    a, b, c = tris[:, 0], tris[:, 1], tris[:, 2]
    ab, bc, ca = 0.5 * (a + b), 0.5 * (b + c), 0.5 * (c + a)
    return np.concatenate([np.stack(t, axis=1) for t in
                           ((a, ab, ca), (ab, b, bc), (ca, bc, c), (ab, bc, ca))])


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


@dataclass
class Items:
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

    def reach(self, centre: np.ndarray) -> np.ndarray:
        """Per item: the radius a sphere at centre needs to hold it."""
        return np.linalg.norm(self.points - centre, axis=1)[self.corners].max(axis=1)


def coverage_lists(items: Items, centres: np.ndarray, radii: np.ndarray, margin: float) -> list[np.ndarray]:
    """Per candidate sphere: the sorted indices of the items it holds with the margin (all three
    corners within radius - margin). An item's centroid is within that radius when it is held,
    so a ball query on the centroids finds every held item."""
    tree = cKDTree(items.points[items.corners].mean(axis=1))
    out = []
    for start in range(0, len(centres), 256):
        cc, rr = centres[start:start + 256], radii[start:start + 256] - margin
        for c, r, found in zip(cc, rr, tree.query_ball_point(cc, np.maximum(rr, 0.0), workers=-1)):
            idx = np.fromiter(found, np.int64, len(found))
            if len(idx):
                far = ((items.points[items.corners[idx]] - c) ** 2).sum(axis=2).max(axis=1)
                idx = np.sort(idx[far <= r * r])
            out.append(idx)
    return out


def greedy_cover(lists: list[np.ndarray], weight: np.ndarray, n_items: int) -> list[int]:
    """Weighted greedy set cover (lazy gains), ties to the lower index; then drops spheres
    whose items are all held by later choices."""
    open_ = np.zeros(n_items, bool)
    for idx in lists:
        open_[idx] = True
    heap = [(-float(weight[idx].sum()), j) for j, idx in enumerate(lists) if len(idx)]
    heapq.heapify(heap)
    chosen = []
    while open_.any() and heap:
        _, j = heapq.heappop(heap)
        gain = float(weight[lists[j][open_[lists[j]]]].sum())
        if gain <= 0:
            continue
        if heap and gain < -heap[0][0]:
            heapq.heappush(heap, (-gain, j))
            continue
        chosen.append(j)
        open_[lists[j]] = False
    held = np.zeros(n_items, np.int32)
    for j in chosen:
        held[lists[j]] += 1
    keep = []
    for j in reversed(chosen):
        if (held[lists[j]] >= 2).all():
            held[lists[j]] -= 1
        else:
            keep.append(j)
    return sorted(keep)


def distinct_rows(a):
    """The distinct rows of a sparse 0/1 matrix (empty rows dropped)."""
    a = a.tocsr()
    a.sort_indices()
    rows, seen = [], set()
    for r in np.nonzero(np.diff(a.indptr))[0]:
        key = a.indices[a.indptr[r]:a.indptr[r + 1]].tobytes()
        if key not in seen:
            seen.add(key)
            rows.append(r)
    return a[np.array(rows, np.int64)]


def essential_rows(a):
    """Set-cover rows not implied by another: a row whose columns include all of another
    row's is dropped. Dense check, skipped for large matrices. Returns float CSR."""
    a = sparse.csr_matrix(a, dtype=np.float32)
    n = a.shape[0]
    if n > DOMINANCE_ROWS:
        return a.astype(float)
    dense = a.toarray()
    size = dense.sum(axis=1)
    keep = np.ones(n, bool)
    overlap = dense @ dense.T  # overlap[i, j]: columns rows i and j share
    for i in np.argsort(size, kind="stable"):
        if keep[i]:
            implied = (overlap[i] >= size[i] - 0.5) & keep
            implied[i] = False
            keep &= ~implied
    return sparse.csr_matrix(dense[keep].astype(float))


def minimum_cover(lists: list[np.ndarray], weight: np.ndarray, n_items: int, radii: np.ndarray,
                  cap: int) -> tuple[list[int], float]:
    """Fewest spheres holding every item: the LP relaxation of the set-cover problem (HiGHS),
    then the integer problem restricted to the LP's support and the greedy cover. Costs are
    1 + a small share of the radius, so among equal counts smaller spheres win. Returns the
    chosen candidates and the LP bound; when the bound already exceeds cap, the greedy cover."""
    greedy = greedy_cover(lists, weight, n_items)
    if len(greedy) <= 1 or (len(greedy) == 2 and max(len(x) for x in lists) < n_items):
        return greedy, float(len(greedy))  # optimal already
    if len(greedy) > HOPELESS * cap:  # the LP would not get under the cap either: an estimate
        return greedy, len(greedy) / GREEDY_EXCESS
    # Candidates holding the same items are one column: keep the smallest sphere.
    columns, seen = [], {}
    for j in np.argsort(radii, kind="stable"):
        key = lists[j].tobytes()
        if len(lists[j]) and key not in seen:
            seen[key] = j
            columns.append(j)
    columns = np.sort(np.array(columns))
    greedy = [int(np.searchsorted(columns, seen[lists[j].tobytes()])) for j in greedy]
    lists, radii = [lists[j] for j in columns], radii[columns]
    counts = np.fromiter((len(x) for x in lists), np.int64, len(lists))
    a = sparse.csr_matrix((np.ones(int(counts.sum()), np.int8),
                           (np.concatenate(lists), np.repeat(np.arange(len(lists)), counts))),
                          shape=(n_items, len(lists)))
    a = distinct_rows(a)
    cost = 1.0 + 1e-3 * radii / radii.max()
    # The LP by row generation: solve on a subset of the rows (the items with the fewest
    # holders first), add the rows the solution leaves short, repeat until none is.
    holders = np.diff(a.indptr)
    rows = np.sort(np.argsort(holders, kind="stable")[:LP_ROWS])
    while True:
        lp = linprog(cost, A_ub=-a[rows].astype(float), b_ub=-np.ones(len(rows)), bounds=(0, 1),
                     method="highs")
        if lp.status != 0:
            return sorted(int(columns[j]) for j in greedy), float("nan")
        short = np.nonzero(a @ lp.x < 1 - 1e-7)[0]
        if not len(short):
            break
        rows = np.union1d(rows, short[np.argsort(a[short] @ lp.x, kind="stable")[:LP_ROWS]])
    bound = float(lp.x.sum())
    if bound > cap + 1e-6:
        return sorted(int(columns[j]) for j in greedy), bound
    # The integer problem over the LP's support and the greedy cover, on the LP's rows; rows
    # the solution misses are added and it is solved again.
    support = np.union1d(np.nonzero(lp.x > 1e-7)[0], greedy)
    sub = a[:, support]
    chosen = greedy
    for _ in range(4):
        ilp = milp(cost[support], integrality=np.ones(len(support)), bounds=Bounds(0, 1),
                   constraints=LinearConstraint(essential_rows(distinct_rows(sub[rows])), lb=1,
                                                ub=np.inf),
                   options={"mip_rel_gap": ILP_GAP, "node_limit": ILP_NODES})
        if ilp.x is None:
            break
        pick = np.round(ilp.x) > 0.5
        short = np.nonzero(sub[:, pick].sum(axis=1).A1 == 0)[0]
        if not len(short):
            if pick.sum() <= len(greedy):
                chosen = support[pick]
            break
        rows = np.union1d(rows, short)
    return sorted(int(columns[j]) for j in chosen), bound


def shrink_radii(items: Items, centres: np.ndarray, radii: np.ndarray, margin: float) -> np.ndarray:
    """Shrink each sphere (largest first, repeatedly) to the items no other sphere holds;
    centres stay, so no sphere grows and every bound on the radius still holds."""
    radii = radii.copy()
    reach = np.stack([items.reach(c) for c in centres], axis=1) + margin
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


def round_bounded(items: Items, centres: np.ndarray, radii: np.ndarray, margin: float):
    """Round centres to ROUND and radii up to ROUND, keeping every item held: each item stays
    with the sphere that held it with the most room; radii are recomputed from the rounded
    centres. (The fit aims ROUNDING_ALLOWANCE below its bounds, which this can use up.)"""
    reach = np.stack([items.reach(c) for c in centres], axis=1) + margin
    owner = np.argmax(radii[None, :] - reach, axis=1)
    used = np.unique(owner)
    rounded = np.round(centres[used] / ROUND) * ROUND
    out = [math.ceil((items.reach(c)[owner == j].max() + margin) / ROUND) * ROUND
           for j, c in zip(used, rounded)]
    return rounded, np.array(out)


# ----------------------------------------------------------------------------------------------
# The tucked pose.


def axis_rotation(axis, angle: float) -> np.ndarray:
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


# ----------------------------------------------------------------------------------------------
# Per link.


@dataclass
class LinkFit:
    link: str
    centres: np.ndarray
    radii: np.ndarray
    gap: float  # max over surface samples of (distance to the nearest sphere boundary)
    volume_ratio: float  # union volume / mesh volume
    protrusion: float  # max distance from the union's boundary to the mesh surface
    target: float  # bounded fit: the protrusion bound used (nan for --fit kcentre)
    seconds: float


def link_triangles(spec: LinkMesh, mesh_dir: Path) -> np.ndarray:
    path = mesh_dir / spec.file
    if not path.is_file():
        raise FileNotFoundError(f"{path}: collision mesh for {spec.link} not found (see --meshes)")
    tris = load_binary_stl(path)
    return tris @ rpy_matrix(spec.rpy).T + np.asarray(spec.xyz, float)


def cover_items(tris: np.ndarray) -> CoverItems:
    lo, hi = tris.reshape(-1, 3).min(axis=0), tris.reshape(-1, 3).max(axis=0)
    max_edge = float(np.clip(np.linalg.norm(hi - lo) * ELEMENT_EDGE_FRACTION,
                             ELEMENT_EDGE_MIN, ELEMENT_EDGE_MAX))
    step = (abs(mesh_volume(tris)) / INTERIOR_POINTS) ** (1 / 3)
    axes = grid_axes(lo, hi, step)
    grid = np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1)
    return CoverItems(tris, max_edge, grid[inside_grid(tris, axes)])


def fit_spheres(cover: CoverItems, k: int, margin: float, seed: int):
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


def check_samples(tris: np.ndarray, seed: int) -> np.ndarray:
    """Mesh vertices, edge midpoints and area-weighted random surface points."""
    rng = np.random.default_rng(seed)
    area = 0.5 * np.linalg.norm(np.cross(tris[:, 1] - tris[:, 0], tris[:, 2] - tris[:, 0]), axis=1)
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
    axes = grid_axes(lo, hi, step)
    grid = np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1).reshape(-1, 3)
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


def item_edge(geo: MeshGeometry, p: float, margin: float) -> float:
    return min(float(np.clip(geo.diag * ELEMENT_EDGE_FRACTION, ELEMENT_EDGE_MIN, ELEMENT_EDGE_MAX)),
               ITEM_EDGE_FACTOR * (p - margin))


def fit_bounded_link(spec: LinkMesh, geo: MeshGeometry, target: float, margin: float,
                     limit: Limit | None, fitted: dict[str, LinkFit], verbose: bool = False):
    """Centres, radii, items and the protrusion bound used: the bound starts at target and
    grows (by at least PROTRUSION_STEP, guided by the LP bound on the count) while the cover
    needs more than the link's sphere cap."""
    if spec.mirror_of:
        source = fitted[spec.mirror_of]
        p = source.target
        items = bounded_items(geo, item_edge(geo, p, margin), margin, lambda c, d: d + p)
        centres, radii = round_bounded(items, source.centres * np.array([1.0, -1.0, 1.0]),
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
    centres, radii = round_bounded(items, centres, radii, margin)
    return centres, radii, items, p


def fit_link(spec: LinkMesh, geo: MeshGeometry, args, limit: Limit | None,
             fitted: dict[str, LinkFit]) -> LinkFit:
    start = time.perf_counter()
    margin = args.margin
    tris = geo.tris
    seed = zlib.crc32(spec.link.encode())
    if args.fit == "bounded":
        centres, radii, items, target = fit_bounded_link(spec, geo, args.max_protrusion, margin,
                                                         limit, fitted, args.verbose)
        reach = np.stack([items.reach(c) for c in centres], axis=1)
    else:
        cover = cover_items(tris)
        if spec.mirror_of:
            source = fitted[spec.mirror_of]
            centres = source.centres * np.array([1.0, -1.0, 1.0])
            radii = radii_for(cover, centres, margin)
        else:
            centres, radii = fit_spheres(cover, spec.spheres, margin, seed)
        centres, radii = round_cover(cover, centres, radii, margin)
        reach, target = np.stack([cover.reach(c) for c in centres], axis=1), math.nan

    held = reach + margin <= radii[None] + 1e-9
    if not held.any(axis=1).all():
        raise RuntimeError(f"{spec.link}: {int((~held.any(axis=1)).sum())} surface pieces uncovered")
    gap = coverage_gap(check_samples(tris, seed + 1), centres, radii)
    if gap > -margin + 1e-9:
        raise RuntimeError(f"{spec.link}: coverage gap {gap:.6f} m exceeds -margin")
    if limit is not None and not spec.mirror_of:
        room = limit(centres, np.full(len(radii), np.inf)) + ROUNDING_ALLOWANCE
        if (radii > room + 1e-9).any():
            raise RuntimeError(f"{spec.link}: a sphere breaks the tucked-pose keep-out by "
                               f"{(radii - room).max():.6f} m")
    ratio, protrusion = tightness(geo, centres, radii)
    if args.fit == "bounded" and protrusion > target + 1e-6:
        raise RuntimeError(f"{spec.link}: protrusion {protrusion:.6f} m exceeds its bound {target:g} m")
    return LinkFit(spec.link, centres, radii, gap, ratio, protrusion, target,
                   time.perf_counter() - start)


# ----------------------------------------------------------------------------------------------
# Output.


def num(value: float) -> str:
    text = f"{value:.15g}"
    return "0" if text in ("-0", "0") else text


def triple(values) -> str:
    return " ".join(num(float(v)) for v in values)


def fixed4(value: float) -> str:
    text = f"{value:.4f}"
    return "0.0000" if text == "-0.0000" else text


def link_xml(name: str, fit: LinkFit | None) -> list[str]:
    if fit is None:
        return [f'  <link name="{name}"/>']
    lines = [f'  <link name="{name}">']
    if not math.isnan(fit.target):
        lines.append(f"    <!-- {len(fit.radii)} spheres; protrusion <= {fit.target:g} m -->")
    for c, r in zip(fit.centres, fit.radii):
        lines += ["    <collision>",
                  f'      <origin xyz="{fixed4(c[0])} {fixed4(c[1])} {fixed4(c[2])}"/>',
                  f'      <geometry><sphere radius="{fixed4(r)}"/></geometry>',
                  "    </collision>"]
    return lines + ["  </link>"]


def joint_xml(j: Joint) -> list[str]:
    lines = [f'  <joint name="{j.name}" type="{j.type}">',
             f'    <parent link="{j.parent}"/>',
             f'    <child link="{j.child}"/>',
             f'    <origin xyz="{triple(j.xyz)}" rpy="{triple(j.rpy)}"/>']
    if j.axis is not None:
        lines.append(f'    <axis xyz="{triple(j.axis)}"/>')
    if j.type != "fixed":
        limit = [f'effort="{num(j.effort)}"']
        if j.lower is not None:
            limit += [f'lower="{num(j.lower)}"', f'upper="{num(j.upper)}"']
        limit.append(f'velocity="{num(j.velocity)}"')
        lines.append(f'    <limit {" ".join(limit)}/>')
    return lines + ["  </joint>"]


def urdf_text(fits: dict[str, LinkFit], args) -> str:
    total = sum(len(f.radii) for f in fits.values())
    margin = args.margin
    header = [
        '<?xml version="1.0"?>',
        "<!-- Generated by scripts/assets/make_fetch_urdf.py - do not edit; rerun the script.",
        "     Kinematics: the published Fetch numbers (joint names, types, origins, axes, limits),",
        "     held as data in the script. Continuous joints carry no position limits.",
        "     Collision: spheres only, fitted to the Fetch collision meshes so that every point of",
        f"     each mesh surface lies at least {margin:g} m inside a sphere (exact cover of the surface",
        "     split into small triangles, plus interior points).",
    ]
    if args.fit == "bounded":
        header += [
            "     Bounded fit: no point of a link's spheres lies farther from its mesh than the bound",
            f"     in the link's comment ({args.max_protrusion:g} m, raised where the link's sphere cap"
            " binds);",
            "     fewest spheres (set-cover LP/ILP over inner candidate centres). In the tucked pose",
            f"     the arm's spheres stay {KEEP_OUT_DISTANCE:g} m from the body meshes and the body's"
            f" {KEEP_OUT_CLEARANCE:g} m from the arm's.",
        ]
    else:
        header += [
            f"     k-centre Lloyd iterations from {RESTARTS + 1} seeded starts and shrinking.",
        ]
    header += [
        f"     Centres rounded to 0.1 mm, radii up. {total} spheres.",
        "     bellows_link2 duplicates bellows_link and has none. -->",
        '<robot name="fetch">',
    ]
    body = []
    children = {}
    for j in JOINTS:
        children.setdefault(j.parent, []).append(j)

    def walk(link: str):
        body.extend(link_xml(link, fits.get(link)))
        for j in children.get(link, []):
            body.extend(joint_xml(j))
            walk(j.child)

    walk(ROOT_LINK)
    return "\n".join(header + body + ["</robot>", ""])


def check_tables() -> None:
    """The joint table forms a tree over unique links rooted at ROOT_LINK."""
    children = [j.child for j in JOINTS]
    if len(set(children)) != len(children) or ROOT_LINK in children:
        raise AssertionError("joint table: a link has two parents, or the root has one")
    known = {ROOT_LINK, *children}
    for j in JOINTS:
        if j.parent not in known:
            raise AssertionError(f"joint {j.name}: unknown parent {j.parent}")
        movable = j.type != "fixed"
        if movable != (j.axis is not None) or movable != (j.effort is not None):
            raise AssertionError(f"joint {j.name}: axis/limits do not match type {j.type}")
        if (j.type in ("revolute", "prismatic")) != (j.lower is not None):
            raise AssertionError(f"joint {j.name}: lower/upper only for revolute and prismatic")
    for spec in LINK_MESHES:
        if spec.link not in known:
            raise AssertionError(f"mesh for unknown link {spec.link}")


_JOB: dict = {}  # what forked workers of fit_links read


def _fit_job(link: str) -> LinkFit:
    geometries, args, fits = _JOB["geometries"], _JOB["args"], _JOB["fits"]
    spec = next(s for s in LINK_MESHES if s.link == link)
    limit = keep_out_limit(link, geometries, fits) if args.fit == "bounded" and not spec.mirror_of else None
    return fit_link(spec, geometries[link], args, limit, fits)


def fit_links(links: list[str], geometries: dict[str, MeshGeometry], args, fits: dict[str, LinkFit]):
    """Fit the links (each on its own, given the earlier fits), --jobs at a time; yields the
    fits in the order of links. The result does not depend on --jobs."""
    _JOB.update(geometries=geometries, args=args, fits=dict(fits))
    jobs = min(args.jobs, len(links))
    if jobs <= 1:
        yield from map(_fit_job, links)
        return
    with multiprocessing.get_context("fork").Pool(jobs) as pool:
        yield from pool.imap(_fit_job, links)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--meshes", type=Path, default=DEFAULT_MESHES,
                        help="folder of the Fetch collision meshes (default: %(default)s)")
    parser.add_argument("-o", "--output", type=Path, default=DEFAULT_OUT,
                        help="URDF to write (default: %(default)s)")
    parser.add_argument("--margin", type=float, default=DEFAULT_MARGIN,
                        help="m; every surface point lies at least this far inside a sphere "
                             "(default: %(default)s)")
    parser.add_argument("--fit", choices=("bounded", "kcentre"), default="bounded",
                        help="bounded: fewest spheres within a protrusion bound (default); "
                             "kcentre: the LinkMesh sphere counts, no bound")
    parser.add_argument("--max-protrusion", type=float, default=DEFAULT_MAX_PROTRUSION,
                        help="m; bounded fit: protrusion target for every link, raised per link "
                             "where its sphere cap binds (default: %(default)s)")
    parser.add_argument("--check", action="store_true",
                        help="do not write; exit 1 if the output file differs from what would be written")
    parser.add_argument("-j", "--jobs", type=int, default=min(4, os.cpu_count() or 1),
                        help="links fitted in parallel (default: %(default)s)")
    parser.add_argument("-v", "--verbose", action="store_true",
                        help="report each bounded fit attempt on stderr")
    args = parser.parse_args()
    if args.margin < 0:
        parser.error("--margin must be >= 0")
    if args.fit == "bounded" and args.max_protrusion < args.margin + 0.002:
        parser.error("--max-protrusion must be at least --margin + 0.002")
    if sparse is None:
        print("error: scipy is required (Debian: apt install python3-scipy)", file=sys.stderr)
        return 1

    if not args.meshes.is_dir():
        parser.error(f"--meshes {args.meshes}: not a folder")
    check_tables()
    started = time.perf_counter()
    fits: dict[str, LinkFit] = {}
    print(f"{'link':24s} {'spheres':>7s} {'cap':>4s} {'bound mm':>8s} {'gap mm':>7s} "
          f"{'vol ratio':>9s} {'protr. mm':>9s} {'s':>5s}", file=sys.stderr)
    specs = {spec.link: spec for spec in LINK_MESHES}
    try:
        geometries = {spec.link: MeshGeometry(link_triangles(spec, args.meshes)) for spec in LINK_MESHES}
        # The arm before the body: the body's tucked-pose keep-out needs the arm's spheres.
        # Mirrored links follow their source.
        first = [s.link for s in LINK_MESHES if s.link not in TUCKED_BODY and not s.mirror_of]
        mirrors = [s.link for s in LINK_MESHES if s.mirror_of]
        for phase in (first, mirrors, list(TUCKED_BODY)):
            for fit in fit_links(phase, geometries, args, fits):
                fits[fit.link] = fit
                spec = specs[fit.link]
                bound = f"{fit.target * 1000:8.1f}" if not math.isnan(fit.target) else f"{'-':>8s}"
                print(f"{fit.link:24s} {len(fit.radii):7d} {spec.max_spheres:4d} {bound} "
                      f"{fit.gap * 1000:7.1f} {fit.volume_ratio:9.2f} {fit.protrusion * 1000:9.1f} "
                      f"{fit.seconds:5.1f}", file=sys.stderr, flush=True)
    except (OSError, ValueError, RuntimeError) as error:
        print(f"error: {error}", file=sys.stderr)
        return 1
    total = sum(len(f.radii) for f in fits.values())
    print(f"{'total':24s} {total:7d}   ({time.perf_counter() - started:.0f} s)", file=sys.stderr)
    clear = tucked_clearances(fits)
    overlaps = [f"{a}/{b} {d * 1000:.1f} mm" for d, a, b in clear if d < 0]
    print(f"tucked pose, arm vs body spheres: closest {clear[0][1]}/{clear[0][2]} "
          f"{clear[0][0] * 1000:.1f} mm; " + (f"overlapping: {', '.join(overlaps)}" if overlaps
                                               else "no overlap"), file=sys.stderr)

    text = urdf_text(fits, args)
    return write_or_check(args.output, text, args.check, "scripts/assets/make_fetch_urdf.py")

if __name__ == "__main__":
    sys.exit(main())
