#pragma once
// The paper's privacy cost (eq. 1 and 2, privacy_cost.hpp) as an OMPL optimization objective,
// for planners that evaluate motions as they go (RRT*, BIT*, …) instead of reweighting a
// labelled roadmap: each motion is labelled on the fly by an EdgeLabeller.

#include <ompl/base/OptimizationObjective.h>
#include <ompl/base/SpaceInformation.h>
#include <tbb/enumerable_thread_specific.h>

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "privmap/labels/edge_labeller.hpp"

namespace privmap::batch {

/// The paper's privacy cost as an OMPL objective: motionCost(s1, s2) = privacyCost(w, L, V) with
/// L = euclideanDistance(s1, s2) (the roadmap metric) and V the violating length of the motion
/// s1 → s2 from EdgeLabeller::label (segments of at most the labeller's resolution, visibility
/// at each midpoint). stateCost is the identity; costs add (OMPL's default combineCosts). The
/// cost threshold is infinite, so any path satisfies the objective (as PRM's default objective).
/// motionCost may be called from several threads at once (one labeller workspace per thread).
class PrivacyObjective : public ompl::base::OptimizationObjective {
 public:
  /// `si` must be a real-vector space of the labeller's group (as makeOmplSpaceInformation
  /// makes); `labeller` must outlive the objective. Throws privmap::InputError for a weight
  /// with |w| < 1 and std::invalid_argument for a space of another dimension or type.
  PrivacyObjective(const ompl::base::SpaceInformationPtr& si, const EdgeLabeller& labeller,
                   double weight);

  ompl::base::Cost stateCost(const ompl::base::State* s) const override;
  ompl::base::Cost motionCost(const ompl::base::State* s1,
                              const ompl::base::State* s2) const override;

  double weight() const noexcept { return weight_; }
  /// motionCost calls so far, over all threads.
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
