#pragma once
// The files of a sweep folder (columns and fields documented in the README):
//  - runs.csv: tidy, one row per query × weight (query-major, weights in the given order);
//  - timings.csv: the search time of each row (kept apart so runs.csv is the same bytes on
//    every run and thread count);
//  - summary.json: per weight, distributions of violation fraction (of all solved queries, and
//    of those whose start and goal are out of view) and length, the mean paired length ratio,
//    exposure, solved counts, each mean with its bootstrap interval, and paired comparisons
//    with the agnostic weight (run_table.hpp);
//  - paths.jsonl (optional): each solved path's roadmap vertices and configurations.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "privmap/stats/bootstrap.hpp"
#include "privmap/sweep/sweep.hpp"

namespace privmap::batch {

/// `regions`: the region names (one "seen:<name>" column each); `has_exposure`: the labels came
/// from the rays model (else the exposure column is empty).
std::string runsCsv(const SweepResult& result, const std::vector<std::string>& regions,
                    bool has_exposure);

std::string timingsCsv(const SweepResult& result);

/// runTableSummary of the sweep's table (one roadmap: intervals over queries).
nlohmann::json sweepSummary(const SweepResult& result, const std::vector<std::string>& regions,
                            bool has_exposure, const stats::BootstrapSettings& intervals = {});

/// A solved path's configurations as JSON: [start, roadmap vertices..., goal].
nlohmann::json pathConfigurations(const PathRecord& path, const roadmap::RoadmapGraph& graph,
                                  const SweepQuery& query);

/// One JSON object per solved (query, weight): {"query", "weight", "vertices": [...],
/// "configurations": [start, roadmap vertices..., goal]}.
std::string pathsJsonl(const SweepResult& result, const roadmap::RoadmapGraph& graph,
                       const std::vector<SweepQuery>& queries);

}  // namespace privmap::batch
