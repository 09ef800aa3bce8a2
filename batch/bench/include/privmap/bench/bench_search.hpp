#pragma once
// `privmap bench search`: the sweep's search (bidirectional, steered by the straight-line bound
// L/|w|: roadmap/bidirectional_search.hpp) against Dijkstra's, measured in one run on the same
// queries, costs and thread.
//
// For each group's case study (manipulation_3 / arm_torso, navigation_9 / base_head) and each
// roadmap size (default 4,000 and 16,000 vertices; 300 quick; `--vertices` sets them, e.g.
// 64000), it builds and labels the roadmap (rays, occlusion), draws 100 random-configuration
// queries (20 quick) connected and labelled as a sweep's, and for each of the paper's seven
// weights runs both searches on one thread. Reported per weight and in total: seconds, settled
// vertices and the speed-up; `costs_identical` (every cost bit-identical, every query solved
// alike) and how many paths differ (only exact ties may).

#include <nlohmann/json.hpp>

#include "privmap/bench/bench.hpp"

namespace privmap::batch {

/// Roadmap sizes from options.vertices (empty: the defaults above).
nlohmann::json benchSearch(const BenchOptions& options);

}  // namespace privmap::batch
