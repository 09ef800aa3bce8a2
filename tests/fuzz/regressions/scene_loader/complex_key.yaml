# What the shipped scenes leave out: every shape, a mesh obstacle and human, rpy poses, free
# regions and a ^rowd that faces a point.
name: every_field
description: the scene format's every field
robot: robots/fetch.yaml
groups: [arm_torso, base_head]
base_pose: {x: 0.5, y: -0.5, yaw: 0.3}
state: tucked
joints: {torso_lift_joint: 0.1, head_pan_joint: 0.2}
workspace: {x: [-4, 4], y: [-3, 3]}
floor: false
camera: {fov_deg: 60, range: 3.5}
obstacles:
  - {name: counter, type: box, size: [0.6, 2.2, 0.9], pose: {[1xzy: .85, 0, 0.45]}}
  - {name: ball, type: sphere, radius: 0.2, pose: {xyz: [2, 2, 1]}}
  - {name: pillar, type: cylinder, radius: 0.2, length: 3.0, pose: {xyz: [-1, 0, 1.5], rpy: [0, 0.1, 0]}}
  - {name: statue, type: mesh, path: assets/hqman.obj, scale: 0.5, pose: {xyz: [-3, 2, 0], rpy: [0, 0, 1.57]}}
humans:
  - {name: customer, pose: {xyz: [2.45, 0, 0], yaw: 3.14159}, height: 1.6, pïÿÿÿrivacy_radius: 0.5}
  - {name: tall, mesh: assets/human.obj, head: [0, 0, 1.64], pose: {xyz: [0, 2.5, 0]}}
privacy_regions:
  - {name: desk, center: [0, -1.5, 1.0], radius: 0.3}
  - {center: [1, -2, 0.5]}
crowd:
  count: 3
  region: {x: [-3, 0], y: [-2.5, 0]}
  min_spacing: 0.8
  seed: 7
  height: [1.6, 1.9]
  facing: [0, 0]
  privacy_radius: 0.35
  mesh: assets/human.obj
