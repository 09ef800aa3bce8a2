# Snakemake profile: a laptop or workstation (scripts/run-snakemake EXPERIMENT OUT --profile
# batch/workflow/snakemake/profiles/local). Jobs run here, as many at once as the cores allow;
# each stage job asks for 2 threads (the Snakefile's `threads:`), fewer when fewer cores are
# given.
cores: 2
rerun-incomplete: true   # a job killed midway is run again (its output never appeared)
restart-times: 1         # one retry of a failed job
printshellcmds: true
