#include "privmap/planners/planner_registry.hpp"

#include <ompl/geometric/planners/informedtrees/AITstar.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/prm/LazyPRMstar.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>

#include <algorithm>
#include <memory>
#include <utility>

#include "privmap/foundation/input_error.hpp"

namespace privmap::batch {

namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

/// OMPL's planner P without its progress properties. ompl::tools::Benchmark reads a planner's
/// progress properties from a second thread while the planner solves, whenever it has any, and
/// BIT*'s (its vertex and sample counts) walk the nearest-neighbour structures the solve is
/// pruning at that moment: OMPL 1.5.2 crashed within minutes of 2 s solves. Without properties
/// Benchmark starts no such thread; the logs then hold no progress data, which is optional in
/// OMPL's log format.
template <class P>
class WithoutProgressProperties : public P {
 public:
  explicit WithoutProgressProperties(const ob::SpaceInformationPtr& si) : P(si) {
    this->plannerProgressProperties_.clear();
  }
};

template <class P>
ob::PlannerAllocator allocate() {
  return [](const ob::SpaceInformationPtr& si) -> ob::PlannerPtr {
    return std::make_shared<WithoutProgressProperties<P>>(si);
  };
}

const std::vector<std::pair<std::string, ob::PlannerAllocator>>& registry() {
  static const std::vector<std::pair<std::string, ob::PlannerAllocator>> planners{
      {"RRTConnect", allocate<og::RRTConnect>()},
      {"RRTstar", allocate<og::RRTstar>()},
      {"InformedRRTstar", allocate<og::InformedRRTstar>()},
      {"BITstar", allocate<og::BITstar>()},
      {"AITstar", allocate<og::AITstar>()},
      {"PRM", allocate<og::PRM>()},
      {"LazyPRMstar", allocate<og::LazyPRMstar>()},
      {"KPIECE1", allocate<og::KPIECE1>()},
  };
  return planners;
}

}  // namespace

const std::vector<std::string>& knownPlannerNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const auto& entry : registry()) out.push_back(entry.first);
    return out;
  }();
  return names;
}

bool isKnownPlanner(std::string_view name) noexcept {
  const auto& names = knownPlannerNames();
  return std::find(names.begin(), names.end(), name) != names.end();
}

std::string knownPlannerList() {
  std::string known;
  for (const std::string& n : knownPlannerNames()) known += (known.empty() ? "" : ", ") + n;
  return known;
}

void requireKnownPlanner(std::string_view name, const std::string& field) {
  if (isKnownPlanner(name)) return;
  throw InputError(field + ": unknown planner '" + std::string(name) +
                   "' (known: " + knownPlannerList() + ")");
}

ob::PlannerAllocator plannerAllocator(std::string_view name, const std::string& field) {
  requireKnownPlanner(name, field);
  for (const auto& entry : registry())
    if (entry.first == name) return entry.second;
  return {};  // unreachable: requireKnownPlanner threw
}

}  // namespace privmap::batch
