# The paper's three case studies (Shome, Kingston, Kavraki, "Robots as AI Double Agents: Privacy
# in Motion Planning", IROS 2023), each in two variants:
#   *_cone  the paper's camera model: the exact cone, blind to occlusion (labels model analytic);
#   *_rays  privmap's: a bundle of 1024 rays that people and obstacles block (model rays).
#
#   privmap run experiments/paper.yaml            # everything lands in out/paper/<study>/
#
# To make your own: copy this file, rename it and its `name`, then edit the studies. Paths are
# relative to this file. Unknown fields are errors, so a typo never goes unnoticed.

name: paper                   # names the output folder (out/paper); letters, digits, _ and -

# Every study starts from these; a study may override any of them. `roadmap` and `labels`
# merge field by field (a study giving labels: {model: analytic} keeps occlusion and rays).
defaults:
  # Privacy weights swept, |w| >= 1: w > 1 protects privacy, w < -1 seeks it (the "double
  # agent"), w = 1 ignores it (plain path length).
  weights: [1, 2, 5, 10, -2, -5, -10]
  queries: 100                # random valid start/goal pairs, the same for every weight
  seed: 1                     # the queries' seed (replicate j: seed + j)
  roadmap:
    seed: 1                   # PRM* sampling seed (replicate i: seed + i)
    # vertices: 4000          # unset: the group's default (arm_torso 4000, base_head 2000)
  labels:
    model: rays               # rays (occlusion-aware bundle) or analytic (exact cone)
    occlusion: on             # rays only: humans and obstacles hide what is behind them
    rays: 1024                # rays only: bundle size
    # resolution: 0.05        # edge discretisation; unset: the roadmap's motion resolution
  # Uncertainty (docs/statistics.md): 5 PRM* roadmaps x 3 query sets, each an ordinary cached
  # sweep, pooled per study; every mean then comes with a two-level bootstrap 95% interval
  # (roadmaps, then queries) and each claim is judged on it. Fronts stay on roadmap 1, queries 1.
  replicates: {roadmaps: 5, queries: 3}
  # Every weight at once (docs/fronts.md): per query, the paths optimal for some weight (the
  # hull, with each path's interval of w) and, with full, every Pareto-optimal path and what a
  # careful planner and a double agent reach within ×1.05, ×1.1, ×1.2 and ×1.4 the shortest
  # length (budgets: [...] to ask others).
  fronts: {full: true}

studies:                      # each name is unique and names the study's folder
  # Fetch arm + torso (8-D) over a shop counter, one customer opposite (paper Fig. 2 left).
  - name: manipulation_1_cone
    title: "arm + torso, 1 person, occlusion-free cone (paper)"
    scene: ../scenes/manipulation_1.yaml
    group: arm_torso
    labels: {model: analytic}
  - name: manipulation_1_rays
    title: "arm + torso, 1 person, rays with occlusion"
    scene: ../scenes/manipulation_1.yaml
    group: arm_torso

  # The same counter, three people queueing along it (paper Fig. 2 middle).
  - name: manipulation_3_cone
    title: "arm + torso, 3 people, occlusion-free cone (paper)"
    scene: ../scenes/manipulation_3.yaml
    group: arm_torso
    labels: {model: analytic}
  - name: manipulation_3_rays
    title: "arm + torso, 3 people, rays with occlusion"
    scene: ../scenes/manipulation_3.yaml
    group: arm_torso

  # Fetch base + head (5-D) crossing a work floor among nine people (paper Fig. 2 right).
  - name: navigation_9_cone
    title: "base + head, 9 people, occlusion-free cone (paper)"
    scene: ../scenes/navigation_9.yaml
    group: base_head
    labels: {model: analytic}
  - name: navigation_9_rays
    title: "base + head, 9 people, rays with occlusion"
    scene: ../scenes/navigation_9.yaml
    group: base_head
