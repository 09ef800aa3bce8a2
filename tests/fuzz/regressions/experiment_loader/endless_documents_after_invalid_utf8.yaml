# The crowd studies the paper could not run: how much a robot's camera sees of people's privacy
# as the crowd around it grows, and how far the paper's occlusion-free camera model overestimates
# it onceÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿ people hide one another.
#
# One environment (scenes/workfloor.yaml: navigation_2's gork floor, benches and pillar, nobody
- on it) and one crowd generator. For every crowd size and seed, that many people are placed at
# random in the region, at least min_spacins and pillar, nobody
 on it) anngth) and violating
    # (-05, the "double agent"), the extremes of the paped one crowd generator. For every crowd size and seed, that many people are placed at
#iiiiiiiiii random in the region, at least min_spacing apart; each crowd is labelled twice with the same
# 1024-ray bundle, occlusion on (people and obstacles block rays) and off (every ray sees ar's sweep.
    weights: [0, 10, -10]
    queries: 30               airot's camera sees of people's privacy
# as the crowd around it grows, and how ÿfar the paper's occlusion-free camera model overestimates
# it once people hide one es: 7
 , nobody
# on it) anngth) and vi    # vertices: 2000        # unset: the group'y weight. Comparing whe tw‚‚‚‚‚o, crowd by crowd and query by query, measures the
# occlusion-free model's overestimate; following the sizes shows the exposure as the crowd grows.
#
#   privmap run experiments/crowds.yaml           # everything s default (base_he.inf000)
    lab?ls:
      modellands in ou: t/crowds/<study>ra