name: two_link
urdf: two_link.urdf
planar_base: base
groups:
  arm:
    joints: [shoulder, elbow]
    camera: {link: tool, axis: [1, 0, 0]}
  mobile:
    joints: [base_x, base_y, base_yaw]
    camera: {link: tool, axis: [1, 0, 0]}
named_states:
  folded: {elbow: 3.0}
floor_contact: [base]
