# Case study "arm+torso, 3 privacy regions" (paper, Fig. 2 middle): the same counter, now
# with three people queueing along it, as at a cashier's desk or a warehouse hand-off.
name: manipulation_3
description: Fetch arm over a 2.2 m counter, three people opposite.
robot: robots/fetch.yaml
groups: [arm_torso]
base_pose: {x: 0.0, y: 0.0, yaw: 0.0}
camera: {fov_deg: 42, range: 2.0}
obstacles:
  - {name: counter, type: box, size: [0.6, 2.2, 0.9], pose: {xyz: [0.85, 0.0, 0.45]}}
humans:
  - {name: left, pose: {xyz: [1.45, 0.75, 0.0], yaw: -2.8}, height: 1.68}
  - {name: centre, pose: {xyz: [1.45, 0.0, 0.0], yaw: 3.14159265}}
  - {name: right, pose: {xyz: [1.45, -0.75, 0.0], yaw: 2.8}, height: 1.82}
