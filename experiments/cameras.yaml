# The paper's last two risks (section V: "multiple sensors and targeted data gathering among
# multiple regions"), measured on the shipped scenes: the Fetch's wrist and head cameras over the
# counter with three people (the head camera rides along on the torso while the arm moves), and
# among nine people while the base drives (the tucked arm's wrist camera rides along); then a
# double agent targeting each person in turn. docs/cameras.md explains the study.
#
#   build/privmap run experiments/cameras.yaml        # -> out/cameras/report.md
name: cameras
defaults:
  weights: [1, 5, -2, -5, -10]
  queries: 100
  labels: {model: rays, occlusion: true, cameras: [wrist, head]}
studies:
  - name: manipulation_3_cameras
    title: "arm + torso, 3 people: wrist and head cameras"
    scene: ../scenes/manipulation_3.yaml
    group: arm_torso
    sensors: true
  - name: navigation_9_cameras
    title: "base + head, 9 people: head and wrist cameras"
    scene: ../scenes/navigation_9.yaml
    group: base_head
    sensors: true
