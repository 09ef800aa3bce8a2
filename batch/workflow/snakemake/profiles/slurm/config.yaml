# Snakemake profile: a Slurm cluster with a filesystem shared by every node
# (scripts/run-snakemake EXPERIMENT OUT --profile batch/workflow/snakemake/profiles/slurm).
# Each stage of the plan is one Slurm job, submitted by Snakemake's own Slurm support
# (`--slurm`: sbatch, then sacct or scontrol for the status); Snakemake itself runs on the
# login node and only waits. The run folder, the privmap executable and the experiment's
# scenes must be at the same paths on every node.
#
# What each kind of stage needs (measured on the shipped experiments; docs/workflow.md):
#   roadmap      PRM* build, parallel; about 1-10 s per 1000 vertices on 2 cores
#   labels       ray tracing, parallel; the dearest per-roadmap stage
#   sweep        one job per weight study; memory grows with queries x weights
#   sweep_shard  a range of a weight study's queries (PRIVMAP_SWEEP_SHARDS); sweep_merge joins them
#   crowd_shard  a few seeds of a crowd study, every size; the bulk of a crowd sweep
#   crowd_merge  reads the shards, writes the study folder; single-threaded, I/O
#   report       privmap run over the finished cache: figures, pictures, report.md
slurm: true
jobs: 100                  # at most this many jobs queued or running at once
latency-wait: 60           # seconds to wait for a job's output to appear on the shared disk
restart-times: 2           # a failed job (node failure, preemption) is submitted again
rerun-incomplete: true
max-status-checks-per-second: 1
default-resources:
  # slurm_partition unset: the cluster's default partition (the one sinfo marks with *);
  # set it here, or with --default-resources slurm_partition=NAME, for another.
  # slurm_account unset: Snakemake guesses it (sacct); set slurm_account=NAME if yours needs one.
  - runtime=60             # minutes
  - mem_mb=2000
set-threads:
  - roadmap=4
  - labels=8
  - sweep=4
  - sweep_shard=4
  - sweep_merge=1
  - crowd_shard=4
  - crowd_merge=1
  - report=2
set-resources:
  - roadmap:mem_mb=4000
  - roadmap:runtime=60
  - labels:mem_mb=8000
  - labels:runtime=240
  - sweep:mem_mb=4000
  - sweep:runtime=60
  - sweep_shard:mem_mb=4000
  - sweep_shard:runtime=60
  - sweep_merge:mem_mb=8000
  - sweep_merge:runtime=30
  - crowd_shard:mem_mb=4000
  - crowd_shard:runtime=240
  - crowd_merge:mem_mb=8000
  - crowd_merge:runtime=30
  - report:mem_mb=4000
  - report:runtime=60
