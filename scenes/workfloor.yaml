# The environment of the crowd studies (experiments/crowds.yaml): navigation_9's 8 m x 6 m work
# floor with its two benches and pillar, and nobody on it. A crowd study adds generated crowds of
# each size to it; the scene itself has no humans and no `crowd:` block.
name: workfloor
description: Fetch base and head on an empty 8 m x 6 m work floor with two benches and a pillar.
robot: robots/fetch.yaml
groups: [base_head]
state: tucked
joints: {torso_lift_joint: 0.0}
workspace: {x: [-4.0, 4.0], y: [-3.0, 3.0]}
camera: {fov_deg: 42, range: 2.0}
obstacles:
  # Two workbenches (1.2 m x 0.6 m, 0.9 m high), as in navigation_9.
  - {name: bench_west, type: box, size: [1.2, 0.6, 0.9], pose: {xyz: [-1.3, 0.9, 0.45]}}
  - {name: bench_east, type: box, size: [1.2, 0.6, 0.9], pose: {xyz: [1.3, -0.9, 0.45]}}
  # A structural pillar.
  - {name: pillar, type: cylinder, radius: 0.2, length: 3.0, pose: {xyz: [0.0, 0.0, 1.5]}}
