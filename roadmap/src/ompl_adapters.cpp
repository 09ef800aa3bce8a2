#include "privmap/roadmap/ompl_adapters.hpp"

#include <ompl/util/Console.h>

#include <mutex>

namespace privmap::roadmap {

namespace ob = ompl::base;

std::shared_ptr<ob::RealVectorStateSpace> makeOmplStateSpace(const GroupStateSpace& space) {
  auto s = std::make_shared<ob::RealVectorStateSpace>(static_cast<unsigned int>(space.dimension()));
  ob::RealVectorBounds bounds(static_cast<unsigned int>(space.dimension()));
  for (std::size_t i = 0; i < space.dimension(); ++i) {
    bounds.setLow(static_cast<unsigned int>(i), space.lower[i]);
    bounds.setHigh(static_cast<unsigned int>(i), space.upper[i]);
    s->setDimensionName(static_cast<unsigned int>(i), space.names[i]);
  }
  s->setBounds(bounds);
  return s;
}

OmplStateValidityChecker::OmplStateValidityChecker(ob::SpaceInformation* si,
                                                   const ConfigurationChecker& checker)
    : ob::StateValidityChecker(si),
      checker_(checker),
      workspaces_([&checker] { return checker.makeWorkspace(); }) {}

bool OmplStateValidityChecker::isValid(const ob::State* state) const {
  return checker_.isValid(omplValues(state, checker_.group().dimension()), workspaces_.local());
}

OmplMotionValidator::OmplMotionValidator(ob::SpaceInformation* si,
                                         const ConfigurationChecker& checker, double resolution)
    : ob::MotionValidator(si),
      checker_(checker),
      resolution_(resolution),
      workspaces_([&checker] { return MotionWorkspace(checker); }) {}

bool OmplMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2) const {
  const std::size_t d = checker_.group().dimension();
  const bool ok =
      motionValid(checker_, workspaces_.local(), omplValues(s1, d), omplValues(s2, d), resolution_);
  // OMPL's own statistics counters (plain integers, as its DiscreteMotionValidator keeps them).
  (ok ? valid_ : invalid_)++;
  return ok;
}

bool OmplMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2,
                                      std::pair<ob::State*, double>& last_valid) const {
  const std::size_t d = checker_.group().dimension();
  const double t = lastValidFraction(checker_, workspaces_.local(), omplValues(s1, d),
                                     omplValues(s2, d), resolution_);
  const bool ok = t >= 1.0;
  if (!ok) {
    last_valid.second = t;
    if (last_valid.first) si_->getStateSpace()->interpolate(s1, s2, t, last_valid.first);
  }
  (ok ? valid_ : invalid_)++;
  return ok;
}

std::uint64_t OmplMotionValidator::statesChecked() const {
  std::uint64_t n = 0;
  for (const auto& ws : workspaces_) n += ws.states_checked;
  return n;
}

ob::SpaceInformationPtr makeOmplSpaceInformation(const GroupStateSpace& space,
                                                 const ConfigurationChecker& checker,
                                                 double resolution) {
  auto si = std::make_shared<ob::SpaceInformation>(makeOmplStateSpace(space));
  si->setStateValidityChecker(std::make_shared<OmplStateValidityChecker>(si.get(), checker));
  si->setMotionValidator(std::make_shared<OmplMotionValidator>(si.get(), checker, resolution));
  si->setup();
  return si;
}

void quietOmplLogs() {
  static std::once_flag once;
  std::call_once(once, [] { ompl::msg::setLogLevel(ompl::msg::LOG_WARN); });
}

}  // namespace privmap::roadmap
