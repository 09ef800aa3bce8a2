#pragma once
// The planner stage of `privmap run`: for every study with a `planners:` entry, OMPL's
// planners on the study's first queries (privmap/planners/planner_stage.hpp), a folder keyed by
// the hash of its inputs (cache/planners/<study>_<key>, linked as studies/<study>.planners),
// its figure queued for the figure stage, and what the report and run.json say of it.
//
// Planner studies run one after another: OMPL's random seed and message handler belong to the
// process, and time-budgeted solves running beside each other would measure each other.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <vector>

#include "privmap/experiment/run_command.hpp"
#include "privmap/experiment/run_report.hpp"
#include "privmap/planners/planner_study_settings.hpp"
#include "run_jobs.hpp"

namespace privmap::batch::run {

struct RunState;

struct PlannerJob {
  const Study* study = nullptr;
  const LabelJob* labels = nullptr;
  PlannerStudySettings settings;
  std::filesystem::path folder;
  ContentHash key;
  bool cached = false;
  double seconds = 0.0;
};

/// Whether any study asks for a planner study.
bool hasPlannerStudies(const RunState& st);

/// Plans and runs every planner study in turn, links them and queues their figures.
void runPlannerStage(RunState& st);

/// Adds each study's planner summary, folder and figure to its outcome.
void addPlannerOutcomes(const RunState& st, std::vector<StudyOutcome>& outcomes);

/// The planner stage of a study for run.json ({file, hash, cached, seconds}), null without
/// one; counts the run's planner stages into `summary`.
nlohmann::json plannerStageJson(const RunState& st, const Study& study);
void countPlannerStages(const RunState& st, RunSummary& summary);

}  // namespace privmap::batch::run
