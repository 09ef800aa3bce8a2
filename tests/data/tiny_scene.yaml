# A tiny scene for tests: the two-link robot, a box, a person, a free privacy region.
name: tiny
robot: two_link.yaml
groups: [arm, mobile]
workspace: {x: [-2, 2], y: [-2, 2]}
obstacles:
  - {name: block, type: box, size: [0.2, 0.2, 0.2], pose: {xyz: [0.0, 0.8, 0.5]}}
  - {name: ball, type: sphere, radius: 0.1, pose: {xyz: [-0.8, 0.0, 0.5]}}
humans:
  - {name: alice, pose: {xyz: [1.5, 0.0, 0.0], yaw: 3.14159265}}
privacy_regions:
  - {name: desk, center: [0.0, -1.5, 1.0], radius: 0.3}
