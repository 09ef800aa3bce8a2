#pragma once
// The OMPL geometric planners a planner study can run, by name.
//
// Each name is the planner's OMPL class name and allocates that class with OMPL's default
// parameters on a given SpaceInformation: "RRTConnect", "RRTstar", "InformedRRTstar",
// "BITstar", "AITstar", "PRM", "LazyPRMstar", "KPIECE1".

#include <ompl/base/Planner.h>

#include <string>
#include <string_view>
#include <vector>

namespace privmap::batch {

/// The known names, in the order errors list them.
const std::vector<std::string>& knownPlannerNames();

/// "RRTConnect, RRTstar, …": the known names for messages.
std::string knownPlannerList();

/// Whether `name` is a known planner (case-sensitive).
bool isKnownPlanner(std::string_view name) noexcept;

/// Throws InputError "<field>: unknown planner '<name>' (known: RRTConnect, RRTstar, …)" unless
/// isKnownPlanner(name).
void requireKnownPlanner(std::string_view name, const std::string& field);

/// The allocator of the named planner (OMPL's defaults; a planner's own name is its class
/// name). The planner has no progress properties: ompl::tools::Benchmark would read them from
/// a second thread during the solve, which BIT*'s cannot bear. Throws as requireKnownPlanner for an
/// unknown name.
ompl::base::PlannerAllocator plannerAllocator(std::string_view name, const std::string& field);

}  // namespace privmap::batch
