#include "privmap/planners/planner_study_settings.hpp"

#include <algorithm>
#include <cmath>

#include "privmap/foundation/input_error.hpp"
#include "privmap/foundation/text_format.hpp"
#include "privmap/labels/privacy_cost.hpp"
#include "privmap/planners/planner_registry.hpp"

namespace privmap::batch {

namespace {

void requirePlanners(const std::vector<std::string>& names, const std::string& field) {
  for (std::size_t i = 0; i < names.size(); ++i) {
    requireKnownPlanner(names[i], field);
    if (std::find(names.begin(), names.begin() + i, names[i]) != names.begin() + i)
      throw InputError(field + ": planner '" + names[i] + "' is listed twice");
  }
}

void requirePositive(double value, const std::string& field) {
  if (!(std::isfinite(value) && value > 0.0))
    throw InputError(field + ": must be a finite number greater than 0, found " +
                     numberText(value));
}

}  // namespace

void requireValidPlannerStudySettings(const PlannerStudySettings& s) {
  requirePlanners(s.agnostic_planners, "agnostic_planners");
  requirePlanners(s.privacy_planners, "privacy_planners");
  if (s.agnostic_planners.empty() && s.privacy_planners.empty())
    throw InputError("agnostic_planners: no planner to run (both planner lists are empty)");
  if (!s.privacy_planners.empty() && s.weights.empty())
    throw InputError("weights: privacy planners need at least one privacy weight");
  for (std::size_t i = 0; i < s.weights.size(); ++i) {
    requireValidPrivacyWeight(s.weights[i], "weights");
    if (std::find(s.weights.begin(), s.weights.begin() + i, s.weights[i]) != s.weights.begin() + i)
      throw InputError("weights: weight " + numberText(s.weights[i]) + " is listed twice");
  }
  requirePositive(s.time_budget, "time_budget");
  requirePositive(s.memory_limit, "memory_limit");
  if (s.queries == 0) throw InputError("queries: must be at least 1, found 0");
  if (s.runs == 0) throw InputError("runs: must be at least 1, found 0");
}

std::size_t plannerStudySolves(const PlannerStudySettings& s) noexcept {
  return s.runs * s.queries *
         (s.agnostic_planners.size() + s.privacy_planners.size() * s.weights.size());
}

}  // namespace privmap::batch
