#pragma once
// Every query's trade-off between privacy and length, for every weight at once: its hull
// (hull_search.hpp) and, optionally, its full Pareto front (bi_objective_search.hpp).
//
// Work is parallel over queries with TBB, one workspace per thread; each query's answer
// depends only on its inputs, so results are the same for any thread count.

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "privmap/foundation/progress.hpp"
#include "privmap/fronts/query_hull.hpp"

namespace privmap::batch {

/// One query's trade-off.
struct QueryTradeOff {
  QueryHull hull;
  /// With the full front: its paths that are no hull vertex (not optimal for any weight), by V
  /// ascending. Hull vertices and these are the whole front.
  std::vector<FrontPoint> unsupported;
  std::size_t front_labels = 0;  ///< labels the bi-objective search expanded (0 without it)
  double hull_seconds = 0.0;     ///< wall time of the bounds and the hull (not deterministic)
  double front_seconds = 0.0;    ///< wall time of the full front (not deterministic)

  std::size_t frontSize() const noexcept { return hull.vertices.size() + unsupported.size(); }
};

struct TradeOffSettings {
  bool full = false;        ///< also every non-dominated path, by BOA*
  std::size_t threads = 0;  ///< 0: all cores
};

struct TradeOffResult {
  std::vector<QueryTradeOff> queries;
  std::vector<std::uint8_t> ends_in_view;  ///< per query: how many of its ends are in view
  bool full = false;
  double seconds = 0.0;
};

/// One count per solved query (hull vertices, front size, searches…), for summaries.
std::vector<double> perSolvedQuery(const TradeOffResult& result,
                                   std::size_t (*count)(const QueryTradeOff&));

/// Every query's trade-off. `blocked` (empty: none) marks edges no path may use. Cancellable
/// between queries; progress counts queries.
TradeOffResult computeTradeOffs(const roadmap::RoadmapGraph& graph, const EdgeMeasures& edges,
                                std::size_t regions, std::span<const SweepQuery> queries,
                                const TradeOffSettings& settings,
                                std::span<const std::uint8_t> blocked = {},
                                const Progress& progress = {});

}  // namespace privmap::batch
