# How much OMPL's planners let the camera see (docs/planners.md): on manipulation_3 (the
# Fetch's arm and torso, wrist camera) and navigation_9 (base and head, head camera), the
# sweep's first 10 queries are solved by six privacy-agnostic planners on path length and by
# three asymptotically optimal ones on privmap's PrivacyObjective at w = 5 and w = -5, every
# solve with a 2 s budget through ompl::tools::Benchmark, every path labelled densely and
# compared with the labelled roadmap's shortest path and trade-off hull for the same query.
#
#   privmap run experiments/planners.yaml         # out/planners/: report.md, figures/, studies/
#
# About 13 minutes on 2 cores (360 solves of 2 s, one after another, and two roadmaps). The
# paths depend on how far each planner gets in its budget, so they are not bit-reproducible.

name: planners

defaults:
  weights: [1, 5, -5]         # the sweep beside each planner study (the roadmap's answers)
  queries: 100
  seed: 1
  labels: {model: rays, occlusion: on, rays: 1024}

studies:
  - name: manipulation_3
    title: "manipulation_3, arm + torso (wrist camera)"
    scene: ../scenes/manipulation_3.yaml
    group: arm_torso
    planners:
      agnostic: [RRTConnect, RRTstar, BITstar, PRM, LazyPRMstar, KPIECE1]
      privacy: [RRTstar, BITstar, AITstar]
      weights: [5, -5]
      budget: 2
      queries: 10
  - name: navigation_9
    title: "navigation_9, base + head (head camera)"
    scene: ../scenes/navigation_9.yaml
    group: base_head
    planners:
      agnostic: [RRTConnect, RRTstar, BITstar, PRM, LazyPRMstar, KPIECE1]
      privacy: [RRTstar, BITstar, AITstar]
      weights: [5, -5]
      budget: 2
      queries: 10
  - name: manipulation_3_unsimplified   # the same, without SimpleSetup's path simplification:
    title: "manipulation_3, paths as the planners return them"
    scene: ../scenes/manipulation_3.yaml    # (it shortens by length whatever the objective)
    group: arm_torso
    planners:
      agnostic: [RRTConnect, RRTstar, BITstar, PRM, LazyPRMstar, KPIECE1]
      privacy: [RRTstar, BITstar, AITstar]
      weights: [5, -5]
      budget: 2
      queries: 10
      simplify: false
