# The crowd studies the paper could not run: how much a robot's camera sees of people's privacy
# as the crowd around it grows, and how far the paper's occlusion-free camera model overestimates
# it once people hide one another.
#
# One environment (scenes/workfloor.yaml: navigation_9's work floor, benches and pillar, nobody
# on it) and one crowd generator. For every crowd size and seed, that many people are placed at
# random in the region, at least min_spacing apart; each crowd is labelled twice with the same
# 1024-ray bundle, occlusion on (people and obstacles block rays) and off (every ray sees as far
# as the camera's range, which converges to the paper's exact cone), and the same queries are
# answered for every weight. Comparing the two, crowd by crowd and query by query, measures the
# occlusion-free model's overestimate; following the sizes shows the exposure as the crowd grows.
#
#   privmap run experiments/crowds.yaml           # everything lands in out/crowds/<study>/
#
# Paths are relative to this file. Unknown fields are errors, so a typo never goes unnoticed.

name: crowds                  # names the output folder (out/crowds); letters, digits, _ and -

studies:
  # Fetch base + head (5-D) crossing the work floor among 1 to 32 generated people.
  - name: workfloor_crowds
    title: "base + head, crowds of 1-32 people, occlusion on and off"
    scene: ../scenes/workfloor.yaml
    group: base_head
    # Privacy weights swept: preserving (10), agnostic (1, plain path length) and violating
    # (-10, the "double agent"), the extremes of the paper's sweep.
    weights: [1, 10, -10]
    queries: 30               # random valid start/goal pairs per crowd, the same for every weight
    seed: 1                   # the queries' seed
    roadmap:
      seed: 1                 # PRM* sampling seed
      # vertices: 2000        # unset: the group's default (base_head 2000)
    labels:
      model: rays             # required for a crowd study (occlusion on and off are compared)
      rays: 1024              # bundle size; `occlusion` is not given: both are run
    crowd:
      sizes: [1, 2, 4, 8, 16, 32]   # people per crowd
      seeds: 3                # crowds per size: seeds 1, 2 and 3
      # Inside the 8 m x 6 m workspace with 0.4 m to spare on every side, room for the robot
      # (radius about 0.3 m) to pass along the walls.
      region: {x: [-3.6, 3.6], y: [-2.6, 2.6]}
      min_spacing: 0.9        # between people's vertical axes, metres: 32 fit with room left
                              # (seeds 1-3 place 38-42 before the region is full)
      height: [1.6, 1.9]      # drawn uniformly, metres
      facing: random          # each person's yaw drawn at random
      privacy_radius: 0.4     # around each head, as in the paper
