#include "privmap/labels/privacy_objective.hpp"

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/goals/GoalRegion.h>
#include <ompl/base/samplers/informed/PathLengthDirectInfSampler.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

#include "privmap/labels/privacy_cost.hpp"
#include "privmap/roadmap/ompl_adapters.hpp"

namespace privmap::batch {

namespace ob = ompl::base;

namespace {

/// OMPL's direct path-length sampler asked in length units: a cost bound c becomes the length
/// bound |w|·c + threshold (every path cheaper than c is at most that long, header), and the
/// length of the shortest path through a state, divided by |w|, is its heuristic cost.
class ScaledPathLengthSampler : public ob::InformedSampler {
 public:
  ScaledPathLengthSampler(const ob::ProblemDefinitionPtr& problem, unsigned int max_calls,
                          double magnitude)
      : ob::InformedSampler(problem, max_calls),
        lengths_(problem, max_calls),
        magnitude_(magnitude),
        slack_(problem->getGoal()->as<ob::GoalRegion>()->getThreshold()) {}

  bool sampleUniform(ob::State* s, const ob::Cost& max_cost) override {
    return lengths_.sampleUniform(s, length(max_cost));
  }
  bool sampleUniform(ob::State* s, const ob::Cost& min_cost, const ob::Cost& max_cost) override {
    return lengths_.sampleUniform(s, length(min_cost), length(max_cost));
  }
  bool hasInformedMeasure() const override { return true; }
  double getInformedMeasure(const ob::Cost& max_cost) const override {
    return lengths_.getInformedMeasure(length(max_cost));
  }
  ob::Cost heuristicSolnCost(const ob::State* s) const override {
    return ob::Cost(std::max(lengths_.heuristicSolnCost(s).value() - slack_, 0.0) / magnitude_);
  }

 private:
  // Rounded up by a relative 1e-12 so that rounding never drops a state on the bound.
  ob::Cost length(const ob::Cost& c) const {
    return ob::Cost((magnitude_ * c.value() + slack_) * (1.0 + 1e-12));
  }

  ob::PathLengthDirectInfSampler lengths_;
  double magnitude_;
  double slack_;
};

}  // namespace

PrivacyObjective::PrivacyObjective(const ob::SpaceInformationPtr& si, const EdgeLabeller& labeller,
                                   double weight)
    : ob::OptimizationObjective(si),
      labeller_(labeller),
      weight_(weight),
      dimension_(labeller.checker().group().dimension()),
      scratch_([&labeller] {
        return Scratch{labeller.makeWorkspace(), {}};
      }) {
  batch::requireValidPrivacyWeight(weight, "weights");
  if (si->getStateSpace()->getType() != ob::STATE_SPACE_REAL_VECTOR ||
      si->getStateDimension() != dimension_)
    throw std::invalid_argument("PrivacyObjective: the space is not a " +
                                std::to_string(dimension_) + "-D real vector space of group " +
                                labeller.checker().group().name);
  description_ = "Privacy cost, w = " + std::to_string(weight);
  setCostThreshold(identityCost());
  const double magnitude = std::abs(weight);
  setCostToGoHeuristic([magnitude](const ob::State* s, const ob::Goal* goal) {
    if (!goal->hasType(ob::GOAL_REGION)) return ob::Cost(0.0);
    return ob::Cost(ob::goalRegionCostToGo(s, goal).value() / magnitude);
  });
}

ob::Cost PrivacyObjective::stateCost(const ob::State*) const { return identityCost(); }

ob::Cost PrivacyObjective::motionCost(const ob::State* s1, const ob::State* s2) const {
  ++calls_;
  const auto a = roadmap::omplValues(s1, dimension_);
  const auto b = roadmap::omplValues(s2, dimension_);
  const double length = roadmap::euclideanDistance(a, b);
  Scratch& s = scratch_.local();
  const MotionTally t = labeller_.label(a, b, length, s.labeller, s.seen);
  s.seen.clear();
  const double violation =
      measures(length, t.segments, t.violating, t.exposed_rays, labeller_.bundleRays()).violation;
  return ob::Cost(batch::privacyCost(weight_, length, violation));
}

ob::Cost PrivacyObjective::motionCostHeuristic(const ob::State* s1, const ob::State* s2) const {
  const double length = roadmap::euclideanDistance(roadmap::omplValues(s1, dimension_),
                                                   roadmap::omplValues(s2, dimension_));
  return ob::Cost(length / std::abs(weight_));
}

ob::InformedSamplerPtr PrivacyObjective::allocInformedStateSampler(
    const ob::ProblemDefinitionPtr& problem, unsigned int max_calls) const {
  if (problem->getGoal() && problem->getGoal()->hasType(ob::GOAL_SAMPLEABLE_REGION))
    return std::make_shared<ScaledPathLengthSampler>(problem, max_calls, std::abs(weight_));
  return ob::OptimizationObjective::allocInformedStateSampler(problem, max_calls);
}

}  // namespace privmap::batch
