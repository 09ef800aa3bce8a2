#pragma once
// The tables of a planner study, and its files in an output folder.
//
//   runs.csv      one row per run, in the order they ran (objective, query, planner, run):
//                 planner, objective ("length" / "privacy"), weight (1 for length), query, run,
//                 solved (0/1: an exact solution), time (s), length, length_ratio,
//                 violation_fraction (the labels' camera model), violation_fraction_cone,
//                 exposure, front_gap, then seen_<region> (seen length, labels' model) per
//                 region. Measures of unsolved runs are empty, as are a length ratio and
//                 front gap without a roadmap path.
//   summary.json  the camera, the settings, and per planner × objective: runs, solved, solved
//                 rate, violation fraction (both models), length ratio and front gap as
//                 distributions over the solved runs (statistics.hpp: mean, median, …).
//   logs/<objective>_q<query>.log   each Benchmark experiment's log in OMPL's format
//                 (benchmark_log.hpp), which ompl_benchmark_statistics.py reads.

#include <nlohmann/json.hpp>
#include <string>

#include "privmap/foundation/output_folder.hpp"
#include "privmap/planners/planner_study.hpp"

namespace privmap::batch {

/// runs.csv's text.
std::string plannerRunsCsv(const PlannerStudyResult& result);

/// summary.json's value.
nlohmann::json plannerSummary(const PlannerStudyResult& result);

/// Writes runs.csv, summary.json and logs/*.log into `folder` (the caller commits it, after
/// adding its manifest).
void writePlannerStudyFiles(const OutputFolder& folder, const PlannerStudyResult& result);

}  // namespace privmap::batch
