# privmap::workflow — an experiment as a workflow for an engine that schedules it (Snakemake,
# locally or on Slurm): the plan of stages and shards, each stage run on its own with a receipt,
# crowd studies split into shards by seed and merged into the folder `privmap run` writes. The
# Snakefile and its profiles are in snakemake/ (docs/workflow.md).
privmap_add_library(workflow
  src/workflow_plan.cpp
  src/crowd_shard.cpp
  src/sweep_shard.cpp
  src/shard_files.cpp
  src/workflow_stage.cpp
)
target_link_libraries(privmap_workflow PUBLIC privmap::experiment)
