#pragma once
// The fronts stage of `privmap run`: for every study that asks for fronts, a front folder
// keyed by the hash of its inputs (cache/fronts/<study>_<key>, linked as
// studies/<study>.fronts), its figure queued for the figure stage, and what the report and
// run.json say of it.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <vector>

#include "privmap/experiment/front_folder.hpp"
#include "privmap/experiment/run_command.hpp"
#include "privmap/experiment/run_report.hpp"
#include "run_jobs.hpp"

namespace privmap::batch::run {

struct RunState;

struct FrontJob {
  const Study* study = nullptr;
  const LabelJob* labels = nullptr;
  const SweepJob* sweep = nullptr;  ///< the study's sweep (its figure marks the sweep's weights)
  FrontOptions options;
  ContentHash key;
  bool cached = false;
  double seconds = 0.0;
};

/// Whether any study asks for fronts.
bool hasFrontStudies(const RunState& st);

/// Plans and runs every study's fronts concurrently, links them and queues their figures (and
/// an overview of all) for the figure stage.
void runTradeOffStage(RunState& st);

/// Adds each study's front summary, folder and figure to its outcome, and the overview figure.
void addFrontOutcomes(const RunState& st, std::vector<StudyOutcome>& outcomes, RunFacts& facts);

/// The fronts stage of a study for run.json ({file, hash, cached, seconds}), null without one;
/// counts the run's front stages into `summary`.
nlohmann::json frontStageJson(const RunState& st, const Study& study);
void countFrontStages(const RunState& st, RunSummary& summary);

}  // namespace privmap::batch::run
