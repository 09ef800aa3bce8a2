# Two cameras on the two-link robot (tests/batch/camera_labels_test.cpp). The tool's own camera
# sees 0.3 m at most: the desk when it passes close, never bob. A "head" camera on the base,
# which the arm group does not move, looks along +y at bob whatever the arm does.
name: two_cameras
robot: two_link.yaml
groups: [arm]
camera: {fov_deg: 40, range: 0.3}
cameras:
  - {name: head, link: base, axis: [0, 1, 0], fov_deg: 60, range: 3.0}
obstacles:
  - {name: block, type: box, size: [0.2, 0.2, 0.2], pose: {xyz: [0.0, -0.8, 0.5]}}
privacy_regions:
  - {name: bob, center: [0.0, 2.2, 1.0], radius: 0.3}
  - {name: desk, center: [1.2, 0.0, 0.5], radius: 0.15}
