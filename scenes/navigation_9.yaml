# Case study "base+head, 9 privacy regions" (paper, Fig. 2 right): the mobile base crosses
# an 8 m x 6 m work floor among nine co-workers while the head camera pans and tilts.
name: navigation_9
description: Fetch base and head on an 8 m x 6 m work floor among nine people and two benches.
robot: robots/fetch.yaml
groups: [base_head]
state: tucked
joints: {torso_lift_joint: 0.0}
workspace: {x: [-4.0, 4.0], y: [-3.0, 3.0]}
camera: {fov_deg: 42, range: 2.0}
obstacles:
  # Two workbenches (1.2 m x 0.6 m, 0.9 m high) that people work at.
  - {name: bench_west, type: box, size: [1.2, 0.6, 0.9], pose: {xyz: [-1.3, 0.9, 0.45]}}
  - {name: bench_east, type: box, size: [1.2, 0.6, 0.9], pose: {xyz: [1.3, -0.9, 0.45]}}
  # A structural pillar.
  - {name: pillar, type: cylinder, radius: 0.2, length: 3.0, pose: {xyz: [0.0, 0.0, 1.5]}}
humans:
  - {name: worker_1, pose: {xyz: [-2.8, -2.0, 0.0], yaw: 0.6}}
  - {name: worker_2, pose: {xyz: [-0.2, -2.1, 0.0], yaw: 1.6}, height: 1.66}
  - {name: worker_3, pose: {xyz: [2.7, -2.2, 0.0], yaw: 2.4}, height: 1.80}
  - {name: worker_4, pose: {xyz: [-2.6, 0.3, 0.0], yaw: -0.3}, height: 1.70}
  - {name: worker_5, pose: {xyz: [-1.3, 1.55, 0.0], yaw: -1.57}}
  - {name: worker_6, pose: {xyz: [1.3, -1.55, 0.0], yaw: 1.57}, height: 1.62}
  - {name: worker_7, pose: {xyz: [2.8, 0.4, 0.0], yaw: 3.0}, height: 1.85}
  - {name: worker_8, pose: {xyz: [-0.4, 2.3, 0.0], yaw: -2.0}}
  - {name: worker_9, pose: {xyz: [2.4, 2.2, 0.0], yaw: -2.6}, height: 1.72}
