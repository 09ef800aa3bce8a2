#pragma once
// Two exhaustive searches back from a query's goal, on lexicographic (V, U) and (U, V) costs.
//
// They give, for every vertex, the least violation and the least unseen length still to pay
// to reach the goal: exact lower bounds, hence consistent heuristics for every weighted-sum
// search of the hull (α·V + β·U ≥ α·h_V + β·h_U) and for the bi-objective search, which needs
// one per objective. At the query's start they give the two ends of its front, exactly: the
// careful end (least V, then least U: optimal as w → +∞) and the double agent's end (least U,
// then least V: optimal as w → −∞).

#include <cstdint>
#include <optional>
#include <vector>

#include "privmap/fronts/front_point.hpp"
#include "privmap/roadmap/graph_search.hpp"

namespace privmap::batch {

struct GoalBounds {
  std::vector<double> violation;  ///< per vertex: least V from it to the goal, +inf if none
  std::vector<double> unseen;     ///< per vertex: least U from it to the goal, +inf if none
  /// The front's two ends (links, vertices and edges set); unset when no path joins the query.
  std::optional<PathRecord> careful, agent;
  std::size_t settled = 0;  ///< vertices settled by both searches (work done, for reports)
};

/// The searches' scratch, reused across queries: one per thread.
struct GoalBoundsWorkspace {
  explicit GoalBoundsWorkspace(const roadmap::RoadmapGraph& graph) : search(graph) {}
  roadmap::BasicShortestPathSearch<roadmap::CostPair> search;
  std::vector<roadmap::BasicSearchLink<roadmap::CostPair>> links;
};

/// Fills `out` for one query (its vectors are reused).
void computeGoalBounds(const EdgeObjectives& objectives, const SweepQuery& query,
                       GoalBoundsWorkspace& workspace, GoalBounds& out);

}  // namespace privmap::batch
