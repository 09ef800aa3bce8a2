#pragma once
// The bi-objective searches BOA* improves on, for `privmap bench front`: label-setting with
// the textbook dominance checks. Labels leave the open list in lexicographic order and each
// new label is checked against every label, open or closed, of its vertex, the open ones it
// dominates being deleted, where BOA* compares with g2_min once. Three strengths:
//  - plain: Martins' algorithm, labels by their costs g, nothing but the checks at vertices
//    (every vertex's Pareto set is built, the goal's among them);
//  - goal-pruned: the same, and a label dominated by a solution already found is dropped;
//  - guided: NAMOA*, labels by g + h with BOA*'s own bounds, dropped when f is dominated by a
//    solution, the hull's vertices known as solutions from the start (what BOA* is given).
// All find the same front (one cost vector per point).

#include <cstddef>
#include <span>
#include <utility>
#include <vector>

#include "privmap/fronts/goal_bounds.hpp"

namespace privmap::batch {

enum class LabelSetting { Plain, GoalPruned, Guided };

struct LabelSettingStats {
  std::size_t generated = 0, expanded = 0, comparisons = 0;
};

/// The front's (V, U) points of one query, V ascending. `bounds` and `known` (V ascending)
/// are used by the guided search only.
std::vector<std::pair<double, double>> labelSettingFront(
    const roadmap::RoadmapGraph& graph, const EdgeObjectives& objectives, const SweepQuery& query,
    LabelSetting strength, const GoalBounds& bounds, std::span<const FrontPoint> known,
    LabelSettingStats& stats);

}  // namespace privmap::batch
