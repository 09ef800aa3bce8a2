#!/usr/bin/env bash
# The experiment through Snakemake, against `privmap run` (ctest workflow.snakemake_*):
#
#   tests/workflow/snakemake_test.sh local PRIVMAP   # Snakemake here, --cores 2
#   tests/workflow/snakemake_test.sh kill PRIVMAP    # Snakemake killed midway, run again
#   tests/workflow/snakemake_test.sh slurm PRIVMAP   # a local single-node Slurm, --slurm
#
# Each runs a miniature experiment (two weight studies on the tiny scene, each in 2 shards by
# query but on Slurm, one with two roadmap replicates that the report stage pools; a crowd
# study of 3 seeds in 2 shards on the work floor) with `privmap run` and with
# scripts/run-snakemake, and checks that every study's runs.csv and summary.json are the same
# bytes and that report.md has the same tables.
set -euo pipefail

mode="$1"
privmap="$2"
repo="$(cd "$(dirname "$0")/../.." && pwd)"
work="$(mktemp -d "${TMPDIR:-/tmp}/privmap-snakemake-XXXXXX")"
slurm_dir=""
cleanup() {
  if [ -n "$slurm_dir" ]; then slurm_stop "$slurm_dir"; fi
  rm -rf "$work"
}
trap cleanup EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
# The crowd study in 2 shards by seed; here (not on Slurm, where each job costs a Snakemake
# start-up on the node) each weight study in 2 shards by query.
export PRIVMAP="$privmap" PRIVMAP_CROWD_SHARDS=2 PRIVMAP_REPORT_OPTIONS=--no-plots
jobs_expected=14
if [ "$mode" = slurm ]; then
  export PRIVMAP_SWEEP_SHARDS=1
  jobs_expected=10
else
  export PRIVMAP_SWEEP_SHARDS=2
fi

cp "$repo/tests/data/tiny_scene.yaml" "$work/tiny.yaml"
cp "$repo/tests/data/two_link.yaml" "$repo/tests/data/two_link.urdf" "$work/"
cat >"$work/mini.yaml" <<YAML
name: mini
defaults: {queries: 30, roadmap: {vertices: 300}}
studies:
  - {name: arm_cone, scene: tiny.yaml, group: arm, labels: {model: analytic}}
  - {name: arm_rays, scene: tiny.yaml, group: arm, weights: [1, 5, -5],
     replicates: {roadmaps: 2}}
  - name: floor
    scene: $repo/scenes/workfloor.yaml
    group: base_head
    weights: [1, 10]
    queries: 3
    roadmap: {vertices: 80}
    crowd: {sizes: [1, 4], seeds: 3, region: {x: [-3, 3], y: [-2, 2]}}
YAML
studies=(arm_cone arm_rays floor)

# The reference: the same experiment in one process.
"$privmap" run "$work/mini.yaml" -o "$work/reference" --no-plots 2>"$work/reference.log" >/dev/null

same_results() {  # same_results OUT: every study's tables and the report's tables as the reference's
  local out="$1" study file
  for study in "${studies[@]}"; do
    for file in runs.csv summary.json; do
      cmp "$work/reference/studies/$study/$file" "$out/studies/$study/$file" ||
        fail "$out/studies/$study/$file differs from privmap run's"
    done
  done
  cmp <(grep '^|' "$work/reference/report.md") <(grep '^|' "$out/report.md") ||
    fail "$out/report.md: its tables differ from privmap run's"
  [ "$(grep -c '^|' "$out/report.md")" -gt 5 ] || fail "$out/report.md has no tables"
  for file in report.md run.json; do [ -s "$out/$file" ] || fail "$out/$file missing"; done
  ls "$out/cache/roadmaps"/*.roadmap "$out/cache/labels"/*.labels >/dev/null ||
    fail "$out/cache: no roadmaps or labels"
  # The crowd study came from its two shards, merged; so did the sweeps when sharded.
  [ "$(ls -d "$out"/cache/crowd-shards/floor_*/shard-*-of-2 | wc -l)" -eq 2 ] ||
    fail "$out: the crowd study was not run in 2 shards"
  ls "$out"/workflow/stages/crowd_merge/*.json >/dev/null || fail "$out: no crowd merge ran"
  if [ "$PRIVMAP_SWEEP_SHARDS" = 2 ]; then
    [ "$(ls -d "$out"/cache/sweep-shards/arm_*/shard-*-of-2 | wc -l)" -eq 4 ] ||
      fail "$out: the sweeps were not run in 2 shards each"
  fi
  echo "same bytes: runs.csv and summary.json of ${studies[*]}, report tables ($out)"
}

receipts() {  # receipts OUT: how many stages have finished
  { find "$1/workflow/stages" -name '*.json' 2>/dev/null || true; } | wc -l
}

run_snakemake() {  # run_snakemake OUT [snakemake options...]
  local out="$1"
  shift
  "$repo/scripts/run-snakemake" "$work/mini.yaml" "$out" "$@"
}

case "$mode" in
  local)
    run_snakemake "$work/local" --cores 2 --quiet >"$work/local.log" 2>&1 ||
      { cat "$work/local.log"; fail "run-snakemake --cores 2 failed"; }
    same_results "$work/local"
    jobs=$(receipts "$work/local")
    [ "$jobs" -eq "$jobs_expected" ] || fail "expected $jobs_expected stage jobs, found $jobs receipts"
    # Run again: nothing to do, the same bytes.
    before=$(md5sum "$work/local/studies/floor/runs.csv")
    run_snakemake "$work/local" --cores 2 >"$work/again.log" 2>&1 || fail "second run failed"
    grep -q "Nothing to be done" "$work/again.log" || { cat "$work/again.log"; fail "the second run redid work"; }
    [ "$before" = "$(md5sum "$work/local/studies/floor/runs.csv")" ] || fail "runs.csv changed"
    ;;
  kill)
    # Killed (SIGKILL to Snakemake and every job it started) once the first stages are done.
    setsid "$repo/scripts/run-snakemake" "$work/mini.yaml" "$work/killed" --cores 2 \
      >"$work/killed.log" 2>&1 &
    leader=$!
    for _ in $(seq 1 600); do
      n=$(receipts "$work/killed")
      [ "$n" -ge 3 ] && break
      kill -0 "$leader" 2>/dev/null || break
      sleep 0.05
    done
    kill -KILL -- "-$leader" 2>/dev/null || fail "the run finished before it could be killed"
    wait "$leader" 2>/dev/null || true
    [ ! -e "$work/killed/report.md" ] || fail "the killed run had finished"
    echo "killed after $(receipts "$work/killed") of $jobs_expected stages"
    run_snakemake "$work/killed" --cores 2 --quiet >"$work/rerun.log" 2>&1 ||
      { cat "$work/rerun.log"; fail "the rerun after the kill failed"; }
    same_results "$work/killed"
    ! find "$work/killed" -name '.*.partial-*' | grep -q . || fail "a partial folder was left"
    ;;
  slurm)
    # shellcheck source=local_slurm.sh
    source "$repo/tests/workflow/local_slurm.sh"
    slurm_dir="$work/slurm"
    slurm_start "$slurm_dir"
    run_snakemake "$work/cluster" --profile "$repo/batch/workflow/snakemake/profiles/slurm" \
      --max-threads "$(nproc)" --latency-wait 5 >"$work/cluster.log" 2>&1 ||
      {
        cat "$work/cluster.log"
        # The daemons' logs and each failed job's own log, so a failure says why.
        tail -n 20 "$slurm_dir"/log/*.log "$work"/cluster/.snakemake/slurm_logs/*/*.log 2>/dev/null
        fail "run-snakemake on Slurm failed"
      }
    same_results "$work/cluster"
    submitted=$(grep -c "has been submitted with SLURM jobid" "$work/cluster.log" || true)
    [ "$submitted" -eq "$jobs_expected" ] ||
      { cat "$work/cluster.log"; fail "expected $jobs_expected Slurm jobs, $submitted submitted"; }
    ran=$(ls "$work"/cluster/workflow/.snakemake/slurm_logs/rule_*/*.log | wc -l)
    [ "$ran" -eq "$jobs_expected" ] || fail "expected $jobs_expected Slurm job logs, found $ran"
    echo "$submitted Slurm jobs"
    ;;
  *)
    fail "unknown mode $mode (local, kill or slurm)"
    ;;
esac
