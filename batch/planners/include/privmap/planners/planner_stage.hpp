#pragma once
// A planner study as one library call on a scene, its roadmap and the roadmap's labels, as
// the sweep and front stages are called: inputs checked against each other, the sweep's
// queries drawn (the same start/goal pairs as a sweep of the same count and seed), the
// study run, and its folder written.

#include <filesystem>

#include "privmap/foundation/content_hash.hpp"
#include "privmap/foundation/progress.hpp"
#include "privmap/labels/label_file.hpp"
#include "privmap/planners/planner_study.hpp"
#include "privmap/scenes/loaded_scene.hpp"
#include "privmap/sweep/sweep_stage.hpp"

namespace privmap::batch {

/// Where the study's folder goes (planner_outputs.hpp); an empty path writes nothing.
/// `inputs_hash` names what the folder is computed from (output_folder.hpp: a folder of other
/// inputs is never replaced); it is recorded in the folder's manifest.json.
struct PlannerStudyOutput {
  std::filesystem::path folder;
  ContentHash inputs_hash;
};

/// Checks the settings and the inputs (requireSweepInputsMatch), builds the labels' camera and
/// the analytic cone at the labels' resolution, draws settings.queries queries with
/// settings.seed (drawStageQueries, as a sweep does), runs the study (runPlannerStudy) and,
/// given a folder, writes it whole (runs.csv, summary.json, logs/, and manifest.json with
/// "kind": "planners" and the inputs hash) before returning. The folder is checked before any
/// work, so a folder of other results fails at once.
PlannerStudyResult runPlannerStage(const scenes::LoadedScene& scene,
                                   const roadmap::Roadmap& roadmap, const LabelFile& labels,
                                   const PlannerStudySettings& settings,
                                   const PlannerStudyOutput& output = {},
                                   const Progress& progress = {},
                                   const SweepInputNames& names = {});

}  // namespace privmap::batch
