#!/usr/bin/python3
"""Write privmap's standing-human mesh, scenes/assets/human.obj.

A low-poly adult, 1.75 m tall, standing on z = 0 and facing +x (nose and toes point +x,
shoulders along y, 0.42 m across the shoulders), arms hanging at the sides. The head is a
sphere of radius HEAD_RADIUS centred exactly at HEAD_CENTRE, so the top of the head is at
1.75 m; scenes can use that centre as the person's face position.

Method: the body is a union of separate closed parts (they overlap, they are not merged):
head, nose, neck, torso, shoulders, upper arms, forearms, hands, thighs, shins and feet. All
but the feet are "ring solids": stacked elliptical rings around a local axis, closed by a
vertex (or a flat fan) at each end, which gives spheres, ellipsoids, capsules, cylinders and the
lofted torso from one generator; the local axis is then turned onto the limb's direction. The
feet are boxes. Every part is checked to be watertight (each edge shared by exactly two
triangles, in opposite directions) with outward, counter-clockwise winding (positive enclosed
volume) before the file is written. Vertices are written to 0.1 mm; the output is the same on
every run.

Usage:
    scripts/assets/make_human_mesh.py             # writes scenes/assets/human.obj
    scripts/assets/make_human_mesh.py --check     # exit 1 if that file is out of date
"""

from __future__ import annotations

import argparse
import math
import sys
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from asset_output import write_or_check

REPO_ROOT = Path(__file__).resolve().parents[2]
DEFAULT_OUT = REPO_ROOT / "scenes" / "assets" / "human.obj"

HEIGHT = 1.75
HEAD_RADIUS = 0.11
HEAD_CENTRE = (0.0, 0.0, HEIGHT - HEAD_RADIUS)  # (0, 0, 1.64)
SHOULDER_WIDTH = 0.42  # outer width across the shoulder caps


@dataclass
class Part:
    name: str
    vertices: np.ndarray  # (n, 3)
    triangles: np.ndarray  # (m, 3) vertex indices, counter-clockwise seen from outside


# ----------------------------------------------------------------------------------------------
# Primitive generators.


def ring_solid(name: str, rings: list[tuple[float, float, float]], segments: int) -> Part:
    """Closed solid from elliptical rings (semi-axis x, semi-axis y, height z) listed bottom to
    top along the local z axis. The first and last rings must be points (semi-axes 0): they
    close the solid (a pole above or below the next ring, or a flat cap at the same height)."""
    if rings[0][:2] != (0.0, 0.0) or rings[-1][:2] != (0.0, 0.0):
        raise ValueError(f"{name}: first and last rings must be poles")
    theta = 2 * math.pi * np.arange(segments) / segments
    vertices = [np.array([[0.0, 0.0, rings[0][2]]])]
    for ax, ay, z in rings[1:-1]:
        vertices.append(np.stack([ax * np.cos(theta), ay * np.sin(theta), np.full(segments, z)], 1))
    vertices.append(np.array([[0.0, 0.0, rings[-1][2]]]))
    vertices = np.concatenate(vertices)

    bottom, top = 0, len(vertices) - 1
    j = np.arange(segments)
    k = (j + 1) % segments

    def ring(i):  # index of the first vertex of inner ring i (0-based)
        return 1 + i * segments

    faces = [np.stack([np.full(segments, bottom), ring(0) + k, ring(0) + j], 1)]
    for i in range(len(rings) - 3):
        a, b = ring(i) + j, ring(i) + k
        c, d = ring(i + 1) + k, ring(i + 1) + j
        faces += [np.stack([a, b, c], 1), np.stack([a, c, d], 1)]
    last = ring(len(rings) - 3)
    faces.append(np.stack([np.full(segments, top), last + j, last + k], 1))
    return Part(name, vertices, np.concatenate(faces))


def ellipsoid_rings(a: float, b: float, c: float, bands: int):
    """Rings of an ellipsoid with semi-axes a, b, c (c along the local z axis)."""
    rings = []
    for i in range(bands + 1):
        phi = math.pi * i / bands  # 0 at the bottom pole
        s = math.sin(phi)
        rings.append((0.0 if i in (0, bands) else a * s, 0.0 if i in (0, bands) else b * s,
                      -c * math.cos(phi)))
    return rings


def capsule_rings(radius: float, length: float, cap_bands: int):
    """Rings of a capsule: hemispheres of `cap_bands` bands on a cylinder of `length`, from
    z = -radius to z = length + radius."""
    rings = []
    for i in range(cap_bands + 1):  # bottom hemisphere, pole to equator
        phi = 0.5 * math.pi * i / cap_bands
        r = 0.0 if i == 0 else radius * math.sin(phi)
        rings.append((r, r, -radius * math.cos(phi)))
    for i in range(cap_bands, -1, -1):  # top hemisphere, equator to pole
        phi = 0.5 * math.pi * i / cap_bands
        r = 0.0 if i == 0 else radius * math.sin(phi)
        rings.append((r, r, length + radius * math.cos(phi)))
    return rings


def cylinder_rings(radius: float, length: float):
    return [(0.0, 0.0, 0.0), (radius, radius, 0.0), (radius, radius, length), (0.0, 0.0, length)]


def rotation_z_to(direction: np.ndarray) -> np.ndarray:
    """Proper rotation taking +z onto the unit vector direction."""
    z = np.array([0.0, 0.0, 1.0])
    d = direction / np.linalg.norm(direction)
    axis = np.cross(z, d)
    s, c = np.linalg.norm(axis), float(z @ d)
    if s < 1e-12:
        return np.eye(3) if c > 0 else np.diag([1.0, -1.0, -1.0])
    k = axis / s
    K = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    return np.eye(3) + s * K + (1 - c) * K @ K


def placed(part: Part, origin, direction=(0.0, 0.0, 1.0)) -> Part:
    """The part with its local z axis turned onto direction and its local origin at origin."""
    rot = rotation_z_to(np.asarray(direction, float))
    return Part(part.name, part.vertices @ rot.T + np.asarray(origin, float), part.triangles)


def limb(name: str, start, end, radius: float, segments: int = 10, cap_bands: int = 2) -> Part:
    """Capsule whose axis runs from start to end."""
    start, end = np.asarray(start, float), np.asarray(end, float)
    length = float(np.linalg.norm(end - start))
    return placed(ring_solid(name, capsule_rings(radius, length, cap_bands), segments),
                  start, end - start)


def box(name: str, lo, hi) -> Part:
    lo, hi = np.asarray(lo, float), np.asarray(hi, float)
    corners = np.array([[(hi if (i >> d) & 1 else lo)[d] for d in range(3)] for i in range(8)])
    # Corner i has bit d set when it is on the hi side of axis d; faces CCW seen from outside.
    quads = [(0, 2, 3, 1), (4, 5, 7, 6),  # z = lo, z = hi
             (0, 1, 5, 4), (2, 6, 7, 3),  # y = lo, y = hi
             (0, 4, 6, 2), (1, 3, 7, 5)]  # x = lo, x = hi
    triangles = [t for a, b, c, d in quads for t in ((a, b, c), (a, c, d))]
    return Part(name, corners, np.array(triangles))


# ----------------------------------------------------------------------------------------------
# The body.


def human_parts() -> list[Part]:
    half_shoulder = SHOULDER_WIDTH / 2
    deltoid_r = 0.05
    parts = [
        placed(ring_solid("head", ellipsoid_rings(HEAD_RADIUS, HEAD_RADIUS, HEAD_RADIUS, 8), 14),
               HEAD_CENTRE),
        placed(ring_solid("nose", ellipsoid_rings(0.025, 0.015, 0.025, 4), 8),
               (HEAD_CENTRE[0] + 0.1, 0.0, HEAD_CENTRE[2] - 0.015), (1.0, 0.0, 0.0)),
        placed(ring_solid("neck", cylinder_rings(0.055, 0.14), 12), (0.0, 0.0, 1.42)),
        ring_solid("torso", [(0.0, 0.0, 0.86),  # flat bottom
                             (0.10, 0.16, 0.86),  # hips
                             (0.095, 0.145, 1.05),  # waist
                             (0.11, 0.16, 1.25),  # chest
                             (0.10, 0.17, 1.40),  # shoulders
                             (0.06, 0.11, 1.46),  # base of the neck
                             (0.0, 0.0, 1.46)], 16),
    ]
    for side, sign in (("left", 1.0), ("right", -1.0)):
        y = sign  # left is +y when facing +x
        parts += [
            placed(ring_solid(f"{side}_shoulder",
                              ellipsoid_rings(deltoid_r, deltoid_r, deltoid_r, 6), 8),
                   (0.0, y * (half_shoulder - deltoid_r), 1.40)),
            limb(f"{side}_upper_arm", (0.0, y * 0.185, 1.38), (0.0, y * 0.20, 1.10), 0.042),
            limb(f"{side}_forearm", (0.0, y * 0.20, 1.10), (0.03, y * 0.205, 0.85), 0.036),
            placed(ring_solid(f"{side}_hand", ellipsoid_rings(0.045, 0.022, 0.08, 5), 8),
                   (0.035, y * 0.205, 0.77)),
            limb(f"{side}_thigh", (0.0, y * 0.09, 0.90), (0.01, y * 0.095, 0.50), 0.075),
            limb(f"{side}_shin", (0.01, y * 0.095, 0.50), (0.0, y * 0.10, 0.10), 0.05),
            box(f"{side}_foot", (-0.06, y * 0.10 - 0.045, 0.0), (0.20, y * 0.10 + 0.045, 0.07)),
        ]
    return parts


# ----------------------------------------------------------------------------------------------
# Checks and output.


def check_closed_outward(part: Part) -> None:
    """Watertight and consistently wound: every directed edge appears once and its reverse
    once; the enclosed volume is positive (outward normals)."""
    t = part.triangles
    edges = np.concatenate([t[:, [0, 1]], t[:, [1, 2]], t[:, [2, 0]]])
    directed = {tuple(e) for e in edges.tolist()}
    if len(directed) != len(edges):
        raise AssertionError(f"{part.name}: a directed edge is used twice (inconsistent winding)")
    if any((b, a) not in directed for a, b in directed):
        raise AssertionError(f"{part.name}: open edge (not watertight)")
    v = part.vertices[t]
    volume = np.einsum("ij,ij->i", v[:, 0], np.cross(v[:, 1], v[:, 2])).sum() / 6
    if volume <= 0:
        raise AssertionError(f"{part.name}: normals point inwards (volume {volume:.6f})")
    areas = np.linalg.norm(np.cross(v[:, 1] - v[:, 0], v[:, 2] - v[:, 0]), axis=1)
    if (areas <= 1e-12).any():
        raise AssertionError(f"{part.name}: degenerate triangle")


def coord(value: float) -> str:
    text = f"{value:.4f}"
    return "0.0000" if text == "-0.0000" else text


def obj_text(parts: list[Part]) -> str:
    n_tris = sum(len(p.triangles) for p in parts)
    lines = [
        "# Generated by scripts/assets/make_human_mesh.py - do not edit; rerun the script.",
        f"# Standing human, {HEIGHT:g} m tall, feet on z = 0, facing +x, shoulders along y"
        f" ({SHOULDER_WIDTH:g} m wide).",
        f"# Head: sphere centre ({HEAD_CENTRE[0]:g}, {HEAD_CENTRE[1]:g}, {HEAD_CENTRE[2]:g}),"
        f" radius {HEAD_RADIUS:g} m.",
        f"# {len(parts)} closed parts, {n_tris} triangles, counter-clockwise seen from outside;"
        " units: metres.",
    ]
    base = 1
    for part in parts:
        lines.append(f"o {part.name}")
        lines += [f"v {coord(x)} {coord(y)} {coord(z)}" for x, y, z in part.vertices]
        lines += [f"f {a + base} {b + base} {c + base}" for a, b, c in part.triangles.tolist()]
        base += len(part.vertices)
    return "\n".join(lines) + "\n"


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("-o", "--output", type=Path, default=DEFAULT_OUT,
                        help="OBJ file to write (default: %(default)s)")
    parser.add_argument("--check", action="store_true",
                        help="do not write; exit 1 if the output file differs from what would be written")
    args = parser.parse_args()

    parts = human_parts()
    for part in parts:
        # Check what is written: the vertices rounded to the output precision.
        part.vertices = np.round(part.vertices, 4) + 0.0
        check_closed_outward(part)
    allv = np.concatenate([p.vertices for p in parts])
    lo, hi = allv.min(axis=0), allv.max(axis=0)
    n_tris = sum(len(p.triangles) for p in parts)
    print(f"{len(parts)} parts, {n_tris} triangles, {len(allv)} vertices", file=sys.stderr)
    print(f"bounding box min ({lo[0]:.4f}, {lo[1]:.4f}, {lo[2]:.4f}) "
          f"max ({hi[0]:.4f}, {hi[1]:.4f}, {hi[2]:.4f})", file=sys.stderr)
    print(f"head centre ({HEAD_CENTRE[0]:g}, {HEAD_CENTRE[1]:g}, {HEAD_CENTRE[2]:g}), "
          f"radius {HEAD_RADIUS:g}", file=sys.stderr)
    if abs(lo[2]) > 1e-9 or abs(hi[2] - HEIGHT) > 1e-9:
        raise AssertionError(f"height span {lo[2]}..{hi[2]}, expected 0..{HEIGHT}")

    text = obj_text(parts)
    return write_or_check(args.output, text, args.check, "scripts/assets/make_human_mesh.py")

if __name__ == "__main__":
    sys.exit(main())
