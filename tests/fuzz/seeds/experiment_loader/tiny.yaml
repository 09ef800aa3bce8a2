# The experiment format's fields the shipped experiments leave out, on the tests' tiny scene.
name: tiny-fuzz_1
defaults:
  weights: [1, 3, -3]
  queries: 5
  seed: 2
  roadmap: {vertices: 50, seed: 3}
  labels: {model: analytic, resolution: 0.05}
studies:
  - name: arm
    scene: ../tiny_scene.yaml
    group: arm
  - name: mobile_rays
    title: "mobile, rays"
    scene: ../tiny_scene.yaml
    group: mobile
    weights: [1, -10]
    labels: {model: rays, occlusion: off, rays: 64}
  - name: crowded
    scene: ../scenes/workfloor.yaml
    group: base_head
    labels: {model: rays, rays: 16}
    crowd:
      sizes: [1, 2]
      seeds: [4, 7]
      region: {x: [-2, 2], y: [-2, 2]}
      min_spacing: 0.9
      height: 1.7
      facing: [0.5, 0.5]
      privacy_radius: 0.3
      mesh: ../scenes/assets/human.obj
