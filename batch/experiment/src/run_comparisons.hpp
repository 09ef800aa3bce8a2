#pragma once
// The run's paired comparisons between studies: every pair of weight studies that answer the
// same queries (the same scene, group, roadmaps, weights, queries and replicates) with
// different labels, e.g. the paper's cone against the rays with occlusion. Computed from the
// studies' runs.csv whenever the report is written (a few seconds at most), written to
// comparisons.json beside the report.

#include <nlohmann/json.hpp>

namespace privmap::batch::run {

struct RunState;

/// A list of compareStudies() results, in study order (the first of each pair first).
nlohmann::json compareRunStudies(const RunState& st);

}  // namespace privmap::batch::run
