#pragma once
// `privmap bench sweep`: what a weight costs once the labels are cached, against the baseline
// a user of OMPL would write (an OptimizationObjective that relabels every edge per weight and
// OMPL's own PRM search; batch/ompl_privacy_baseline.hpp), measured in one run on
// manipulation_3 / arm_torso with the group's default roadmap (300 vertices quick).
//
// Both answer the same vertex-pair queries (20; 5 quick) for the paper's seven weights and must
// find paths of the same cost (checked: `costs_equal`, with the largest relative difference).
// Reported per weight and in total: privmap's reweighting + searches, the baseline's weighting
// (computeEdgeWeights) + PRM loading + searches, and their ratio, the marginal cost of one
// more weight (goal: privmap >= 20x cheaper). Also privmap's one-off labelling time (what the
// cache costs), and a whole `sweep` of 100 random-configuration queries (connected and labelled
// once) on `threads` threads against 1, with identical results.

#include <cstddef>
#include <nlohmann/json.hpp>

namespace privmap::batch {

nlohmann::json benchSweep(bool quick, std::size_t threads = 2);

}  // namespace privmap::batch
