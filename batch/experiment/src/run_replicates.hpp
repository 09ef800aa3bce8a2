#pragma once
// Replicates in `privmap run`: a study with `replicates: {roadmaps: R, queries: S}` runs R x S
// ordinary sweeps (replicate (i, j): the roadmap of seed roadmap.seed + i, labelled as the
// study says, and the queries of seed seed + j), each cached under cache/sweeps/ like any
// sweep, and one pooled stage on top (cache/replicates/<study>_<key>, linked as
// studies/<study>): runs.csv with every replicate's rows and its seeds as columns, and
// summary.json with the two-level bootstrap intervals, per-roadmap means and the variance
// split (run_table.hpp). Adding replicates reruns only the new sweeps and the pooled stage.
// Fronts, planner studies and pictures stay on replicate (0, 0), the study's own sweep.

#include <deque>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <vector>

#include "privmap/experiment/replicate_runs.hpp"
#include "privmap/experiment/run_command.hpp"
#include "run_jobs.hpp"

namespace privmap::batch::run {

struct RunState;

/// A replicated study's pooled stage: its sweeps, roadmap-major ((0, 0), (0, 1), …, (1, 0), …).
struct ReplicateJob {
  const Study* study = nullptr;
  std::vector<const SweepJob*> sweeps;
  std::vector<std::string> regions;
  bool has_exposure = false;
  stats::BootstrapSettings intervals;
  ContentHash key;
  std::filesystem::path folder;
  bool cached = false;
  double seconds = 0.0;
};

/// The roadmap seeds of a study's replicates: roadmap.seed + i, i < replicates.roadmaps.
std::vector<std::uint64_t> replicateRoadmapSeeds(const Study& s);

/// Plans the sweeps of study `index`'s replicates other than (0, 0) (`base`, already planned)
/// into st.replicate_sweeps, and its pooled job, when the study has more than one replicate.
void planReplicates(RunState& st, std::size_t index, const SweepJob& base);

/// Pools every replicated study's sweeps (concurrently) and links studies/<name> to the pool.
void runReplicateStage(RunState& st);

/// The runs.csv files behind the study's results: its replicates', or its one sweep's.
std::vector<ReplicateRuns> studyRuns(const RunState& st, const Study& s);

/// The key of the study's result folder (its pool's, or its sweep's): what its figure is
/// drawn from.
ContentHash studyResultKey(const RunState& st, const Study& s);

/// The folder whose runs.csv and summary.json stand for the study: its pool, or its sweep.
std::filesystem::path studyResultFolder(const RunState& st, const Study& s);

/// run.json's entry for a replicated study's replicates and pool; null without replicates.
nlohmann::json replicateStageJson(const RunState& st, const Study& s);
void countReplicateStages(const RunState& st, RunSummary& summary);

}  // namespace privmap::batch::run
