#pragma once
// A query's hull by the dichotomic scheme of Aneja and Nair (1979): from the two exact ends of
// the front (goal_bounds.hpp), one weighted-sum search per hull edge.
//
// For two known hull points A (less V) and B (less U), the weights (α, β) ∝ (U_A − U_B,
// V_B − V_A) make A and B cost the same; the path minimising α·V + β·U either lies strictly
// below the segment AB (a new vertex: both halves are searched in turn) or does not (AB is a
// hull edge). A hull of h vertices costs 2h − 3 such searches, each an A* search whose
// heuristic α·h_V + β·h_U is exact at the ends. The weights are normalised so the smaller is 1,
// the paper's costs times |w| (w²·V + U or V + w²·U), which stay finite for any weight.

#include <cstddef>
#include <vector>

#include "privmap/fronts/goal_bounds.hpp"
#include "privmap/fronts/query_hull.hpp"
#include "privmap/roadmap/graph_search.hpp"

namespace privmap::batch {

/// The weighted searches' scratch, reused across queries: one per thread.
struct HullWorkspace {
  explicit HullWorkspace(const roadmap::RoadmapGraph& graph) : search(graph) {}
  roadmap::ShortestPathSearch search;
  std::vector<roadmap::SearchLink> start, goal;
};

/// What every search of a query reads: the roadmap and its labels, the query and its bounds.
struct QueryProblem {
  const roadmap::RoadmapGraph& graph;
  const EdgeMeasures& edges;
  const EdgeObjectives& objectives;
  std::size_t regions = 0;
  const SweepQuery& query;
  const GoalBounds& bounds;
};

/// The query's hull (unsolved when no path joins it).
QueryHull findHull(const QueryProblem& problem, HullWorkspace& workspace);

}  // namespace privmap::batch
