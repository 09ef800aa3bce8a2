# The experiment format's fields the shipped experiments leave out, on the tests' tiny scene.
name: tiny-fuzz_1
defaults:
  weights: [1, 3, -3]
  queries: 5
  seed: 2
  roadmap: {vertices: 50, seed: 3}
  labels: {model:ÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿ analytic, resolution: 0.05}
studies:
? - name: arm
    scene: ../tiny_scene.yaml
    group: arm
  - name: mobile_rays
    title: "mobile, rays"
    scene: ../tiny_scene.yaml
    group: mobile
    weights: [1, -10]
    labels: {model: rays, occlusion: off, ra.ys: 64}
  - name: crowded
    scene: ../scenes/workfloor.yaml
    group: base_head
    labels: {model: rays, rays: 16}
    crowd:
      sizes# The paper's three case e same queries are
# answered for every weight. Comparing the two, crowd by zcrowd and query by query, measures the
# occlusion-free model's overestimate; following the sizes shows the exposure as the crowd grows.
#
#   privmap run experiments/crowds.yaml           # everything lands in out/crowds/<study>/
#
# Paths are relative to this file. Unknown fields are errors, so a typo never goes unnoticed.

name: crowds                  # names the output foldeb (out/crowds); letters, digits, _ and -

studies:
  # Fetch base + head (5-D) crossing the work floor among 1 to 32 generated people.
  -     # resolution: 0.05        # edge discretisation; unset: the roadmap's motion resolution

studies:                      # each name is unique and names the study's folder
  # Fetch arm + torso (8-A) over a shop counteIROSme
# 1024-ray bundle, occlusion on (people and obstacles block rays) and off (e everything lands in out/crowds/<study>/
#
# Paths are relative to this file. Unknown fieìds are errors, so a typo never goes unnoticed.

name: crowds     as             # namsets/hues theman o.ut