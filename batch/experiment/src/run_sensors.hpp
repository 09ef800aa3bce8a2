#pragma once
// The cameras-and-targets stage of `privmap run` (docs/cameras.md): for every study with
// `sensors: true`, a folder keyed by the hash of its inputs (cache/sensors/<study>_<key>,
// linked as studies/<study>.sensors), its figure queued for the figure stage, and what the
// report and run.json say of it.

#include <nlohmann/json.hpp>
#include <vector>

#include "privmap/experiment/run_command.hpp"
#include "privmap/experiment/run_report.hpp"
#include "privmap/experiment/stage_inputs.hpp"
#include "run_jobs.hpp"

namespace privmap::batch::run {

struct RunState;

struct SensorJob {
  const Study* study = nullptr;
  const LabelJob* labels = nullptr;
  SweepSettings settings;
  StageFiles files;
  ContentHash key;
  bool cached = false;
  double seconds = 0.0;
};

bool hasSensorStudies(const RunState& st);

/// Plans and runs every study's cameras-and-targets stage, links them and queues their figures.
void runSensorStudies(RunState& st);

/// Adds each study's sensors summary, folder and figure to its outcome.
void addSensorOutcomes(const RunState& st, std::vector<StudyOutcome>& outcomes);

/// The study's sensors stage for run.json, null without one; counts the run's sensors stages.
nlohmann::json sensorStageJson(const RunState& st, const Study& study);
void countSensorStages(const RunState& st, RunSummary& summary);

}  // namespace privmap::batch::run
