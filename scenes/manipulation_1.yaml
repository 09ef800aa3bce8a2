# Case study "arm+torso, 1 privacy region" (paper, Fig. 2 left): a Fetch works over a shop
# counter with one customer standing opposite it. The wrist camera moves with the arm.
name: manipulation_1
description: Fetch arm over a 0.9 m shop counter, one customer opposite.
robot: robots/fetch.yaml
groups: [arm_torso]
base_pose: {x: 0.0, y: 0.0, yaw: 0.0}
camera: {fov_deg: 42, range: 2.0}
obstacles:
  # Counter: 0.6 m deep, 1.6 m long, 0.9 m high (a common retail counter height); its near
  # edge 0.55 m in front of the base centre, clear of the base (radius about 0.3 m).
  - {name: counter, type: box, size: [0.6, 1.6, 0.9], pose: {xyz: [0.85, 0.0, 0.45]}}
humans:
  # Standing 0.3 m behind the counter's far edge, facing the robot.
  - {name: customer, pose: {xyz: [1.45, 0.0, 0.0], yaw: 3.14159265}}
