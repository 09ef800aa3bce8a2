# The crowd study of experiments/crowds.yaml at the scale a lab sends to a cluster: 12 crowd
# sizes x 50 seeds (600 crowds, each labelled with occlusion on and off) x 100 queries x 5
# weights x 2 camera models = 600,000 planned paths on one roadmap of the work floor.
#
#   scripts/run-snakemake experiments/crowds_large.yaml out/crowds_large --cores 2     # here
#   PRIVMAP_CROWD_SHARDS=50 scripts/run-snakemake experiments/crowds_large.yaml \
#       out/crowds_large --profile batch/workflow/snakemake/profiles/slurm             # Slurm
#   build/privmap run experiments/crowds_large.yaml        # the same bytes, in one process
#
# Sharded by seed (docs/workflow.md): each shard runs every size of its seeds, so each seed's
# crowd still grows from its smaller sizes, and the merge writes the study folder privmap run
# writes. Paths are relative to this file.

name: crowds_large

studies:
  - name: workfloor_crowds_large
    title: "base + head, crowds of 1-32 people x 50 seeds, occlusion on and off"
    scene: ../scenes/workfloor.yaml
    group: base_head
    # Preserving (10, 2), agnostic (1) and violating (-2, -10).
    weights: [1, 2, 10, -2, -10]
    queries: 100              # per crowd, the same for every weight
    seed: 1
    roadmap:
      seed: 1
    labels:
      model: rays
      rays: 1024
    crowd:
      sizes: [1, 2, 4, 6, 8, 10, 12, 16, 20, 24, 28, 32]
      seeds: 50               # crowds per size: seeds 1-50
      region: {x: [-3.6, 3.6], y: [-2.6, 2.6]}
      min_spacing: 0.9
      height: [1.6, 1.9]
      facing: random
      privacy_radius: 0.4
