#pragma once
// The bi-objective search BOA* improves on, for `privmap bench front`: label-setting with the
// textbook dominance checks (Martins' algorithm; NAMOA* with heuristics). Labels leave the
// open list in lexicographic order of f = g + h (h: the same bounds as BOA*'s, or 0), and
// each new label is checked against every label, open or closed, of its vertex and against
// every solution, the open ones it dominates being deleted, where BOA* compares with g2_min
// once. It finds the same front (one cost vector per point).

#include <cstddef>
#include <span>
#include <utility>
#include <vector>

#include "privmap/fronts/goal_bounds.hpp"

namespace privmap::batch {

struct LabelSettingStats {
  std::size_t generated = 0, expanded = 0, comparisons = 0;
};

/// The front's (V, U) points of one query, V ascending. `guided`: order by g + h with the
/// query's bounds and start with `known` as solutions (what BOA* is given), else by g alone
/// from nothing.
std::vector<std::pair<double, double>> labelSettingFront(const roadmap::RoadmapGraph& graph,
                                                         const EdgeObjectives& objectives,
                                                         const SweepQuery& query,
                                                         const GoalBounds& bounds, bool guided,
                                                         std::span<const FrontPoint> known,
                                                         LabelSettingStats& stats);

}  // namespace privmap::batch
