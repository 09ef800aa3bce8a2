"""The Fetch robot as data: the published joint table (kinematics), which links get spheres
from which collision mesh with what sphere budget, and the tucked pose whose arm/body clearance
the fit guarantees. Nothing here is read from a reference URDF at run time.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Joint:
    """One URDF joint as the published Fetch numbers give it."""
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


@dataclass(frozen=True)
class LinkMesh:
    """A link that gets spheres: its collision mesh file and origin and its sphere budget."""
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
