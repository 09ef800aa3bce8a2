#pragma once
// Thin OMPL adapters over the collision kernel (as OMPL's VampMotionValidator): they convert
// an ompl::base::State to a span of doubles and call the ConfigurationChecker / motionValid.
// Each thread that calls them gets its own workspace, so OMPL may call them concurrently.

#include <ompl/base/MotionValidator.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <tbb/enumerable_thread_specific.h>

#include <memory>

#include "privmap/roadmap/configuration_checker.hpp"
#include "privmap/roadmap/motion_validation.hpp"
#include "privmap/roadmap/state_space.hpp"

namespace privmap::roadmap {

/// An OMPL real-vector space with the group's bounds; its distance is the Euclidean norm.
std::shared_ptr<ompl::base::RealVectorStateSpace> makeOmplStateSpace(const GroupStateSpace& space);

/// The group values held by an OMPL state of a space made by makeOmplStateSpace.
inline std::span<const double> omplValues(const ompl::base::State* state,
                                          std::size_t dimension) noexcept {
  return {state->as<ompl::base::RealVectorStateSpace::StateType>()->values, dimension};
}

class OmplStateValidityChecker : public ompl::base::StateValidityChecker {
 public:
  /// `checker` must outlive this adapter.
  OmplStateValidityChecker(ompl::base::SpaceInformation* si, const ConfigurationChecker& checker);
  bool isValid(const ompl::base::State* state) const override;

 private:
  const ConfigurationChecker& checker_;
  mutable tbb::enumerable_thread_specific<ConfigurationChecker::Workspace> workspaces_;
};

class OmplMotionValidator : public ompl::base::MotionValidator {
 public:
  /// `checker` must outlive this adapter; `resolution` as in motionValid.
  OmplMotionValidator(ompl::base::SpaceInformation* si, const ConfigurationChecker& checker,
                      double resolution);
  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2) const override;
  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2,
                   std::pair<ompl::base::State*, double>& last_valid) const override;

  /// Interior states checked so far, over all threads.
  std::uint64_t statesChecked() const;

 private:
  const ConfigurationChecker& checker_;
  double resolution_;
  mutable tbb::enumerable_thread_specific<MotionWorkspace> workspaces_;
};

/// A set-up SpaceInformation whose validity checker and motion validator are the adapters.
ompl::base::SpaceInformationPtr makeOmplSpaceInformation(const GroupStateSpace& space,
                                                         const ConfigurationChecker& checker,
                                                         double resolution);

/// Sends OMPL's log to nowhere below warnings (once per process), so command output stays clean.
void quietOmplLogs();

}  // namespace privmap::roadmap
