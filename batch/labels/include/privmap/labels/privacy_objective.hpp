#pragma once
// The paper's privacy cost (eq. 1 and 2, privacy_cost.hpp) as an OMPL optimization objective,
// for planners that evaluate motions as they go (RRT*, Informed RRT*, BIT*, AIT*, …) instead of
// reweighting a labelled roadmap: each motion is labelled on the fly by an EdgeLabeller.

#include <ompl/base/OptimizationObjective.h>
#include <ompl/base/SpaceInformation.h>
#include <tbb/enumerable_thread_specific.h>

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "privmap/labels/edge_labeller.hpp"

namespace privmap::batch {

/// The paper's privacy cost as an OMPL objective.
///
/// Cost. motionCost(s1, s2) = privacyCost(w, L, V) with L = euclideanDistance(s1, s2) (the
/// roadmap metric, which is also the real-vector space's distance) and V the length of the
/// straight motion s1 → s2 along which the camera sees someone:
///   w > 1:   c = w·V + (L − V)/w        w < −1:  c = V/|w| + |w|·(L − V)        |w| = 1:  c = L.
/// V comes from EdgeLabeller::label and measures(): the motion is cut into segments of at most
/// the labeller's resolution and its visibility kernel is asked at each midpoint, so any
/// visibility model the kernel was built with (the exact cone, or the ray bundle with occlusion
/// on or off) works unchanged, and a motion costs here exactly what the same edge costs from
/// its cached labels in a sweep. stateCost is the identity (the cost lives on motions, not on
/// states) and costs add (OMPL's default combineCosts). The cost threshold is 0, as for OMPL's
/// path length: no path satisfies the objective, so anytime planners (RRT*, BIT*) keep
/// improving until their time is up; setCostThreshold(infiniteCost()) makes them stop at their
/// first solution instead.
///
/// Heuristics. Every motion costs at least L/|w|: for w > 1, w·V ≥ V/w; for w < −1,
/// |w|·(L − V) ≥ (L − V)/|w|; for |w| = 1 the cost is L. A path's length is at least the
/// straight-line distance between its ends (triangle inequality), so
///   - motionCostHeuristic(s1, s2) = distance(s1, s2)/|w| never exceeds the cost of any path
///     s1 → s2 (admissible), and equals the true cost of a straight unseen motion (w > 1) or a
///     straight fully seen one (w < −1). It is also consistent, h(x, g) ≤ c(x, y) + h(y, g)
///     (triangle inequality again), so an A* on a graph (PRM's search) never reopens a vertex;
///   - the cost-to-go heuristic (costToGo, set by the constructor) is, for a goal that is an
///     ompl::base::GoalRegion (GoalState, GoalStates, any GoalSampleableRegion),
///     max(distanceGoal(s) − threshold, 0)/|w|: OMPL's goalRegionCostToGo divided by |w|. It is
///     admissible whenever distanceGoal is at most the length of a path to the goal, as for
///     GoalState and GoalStates (the space's distance to the nearest goal state). Other goals
///     get the identity cost (0), which is admissible too.
/// BIT*, AIT* and Informed RRT* order and prune with these two functions (and sample with
/// allocInformedStateSampler, below); OMPL 1.5 has no motionCostBestEstimate (it came later).
/// Reversing a motion visits the same midpoints up to rounding, so its cost is symmetric, as
/// OMPL's default isSymmetric() (true on a real-vector space) tells planners, except where a
/// midpoint lies on the edge of a region's visibility to the last bit.
///
/// Informed sampling. A path of cost c has length at most |w|·c (c ≥ L/|w|), so the states of
/// every path cheaper than c lie in the path-length informed set of length |w|·c (the prolate
/// hyperspheroid with the start and goal as foci), widened by the goal threshold, since a path
/// may end anywhere within it. allocInformedStateSampler samples that set directly (OMPL's
/// PathLengthDirectInfSampler at the scaled length) for a goal that is a GoalSampleableRegion,
/// and falls back to OMPL's rejection sampler on the heuristics above for any other goal. Both
/// are conservative: they never reject a state of a path cheaper than the bound. The set is
/// tight for a best solution that pays the least per length, unseen for w > 1 or seen for
/// w < −1 (c = L/|w|), and loose for one that pays the most (an unseen path at w = −5 costs
/// 5·L, and the set then admits paths 25·L long): sampling then still works, with less focus.
///
/// Threads. motionCost and the heuristics may be called from several threads at once: each
/// thread labels with its own labeller workspace (tbb::enumerable_thread_specific), the
/// labeller and its kernel are only read, and the call counter is atomic. The informed sampler
/// it allocates is, like every OMPL sampler, for one thread.
class PrivacyObjective : public ompl::base::OptimizationObjective {
 public:
  /// `si` must be a real-vector space of the labeller's group (as makeOmplSpaceInformation
  /// makes); `labeller` must outlive the objective. Throws privmap::InputError for a weight
  /// with |w| < 1 and std::invalid_argument for a space of another dimension or type.
  PrivacyObjective(const ompl::base::SpaceInformationPtr& si, const EdgeLabeller& labeller,
                   double weight);

  /// The identity cost: states are free, motions pay.
  ompl::base::Cost stateCost(const ompl::base::State* s) const override;
  /// privacyCost(w, L, V) of the straight motion s1 → s2, labelled now.
  ompl::base::Cost motionCost(const ompl::base::State* s1,
                              const ompl::base::State* s2) const override;
  /// distance(s1, s2)/|w|: a lower bound on the cost of every path s1 → s2. Labels nothing.
  ompl::base::Cost motionCostHeuristic(const ompl::base::State* s1,
                                       const ompl::base::State* s2) const override;
  /// The path-length informed set at |w| times the cost (plus the goal threshold), sampled
  /// directly for a GoalSampleableRegion, by rejection on the heuristics otherwise.
  ompl::base::InformedSamplerPtr allocInformedStateSampler(
      const ompl::base::ProblemDefinitionPtr& problem, unsigned int max_calls) const override;

  double weight() const noexcept { return weight_; }
  /// motionCost calls so far, over all threads (the heuristics are not counted).
  std::uint64_t motionCostCalls() const noexcept { return calls_.load(); }

 private:
  struct Scratch {
    EdgeLabeller::Workspace labeller;
    std::vector<RegionSeen> seen;
  };

  const EdgeLabeller& labeller_;
  double weight_;
  std::size_t dimension_;
  mutable tbb::enumerable_thread_specific<Scratch> scratch_;
  mutable std::atomic<std::uint64_t> calls_{0};
};

}  // namespace privmap::batch
