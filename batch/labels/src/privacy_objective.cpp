#include "privmap/labels/privacy_objective.hpp"

#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <stdexcept>
#include <string>

#include "privmap/labels/privacy_cost.hpp"
#include "privmap/roadmap/ompl_adapters.hpp"

namespace privmap::batch {

namespace ob = ompl::base;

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
  setCostThreshold(infiniteCost());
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

}  // namespace privmap::batch
