#include "privmap/roadmap/state_space.hpp"

#include <sstream>

#include "privmap/foundation/input_error.hpp"

namespace privmap::roadmap {

GroupStateSpace GroupStateSpace::fromGroup(const RobotModel& robot, const PlanningGroup& group) {
  GroupStateSpace s;
  s.group = group.name;
  for (std::size_t i = 0; i < group.dimension(); ++i) {
    const Variable& v = robot.variables()[group.variables[i]];
    const double lo = group.lower[i], hi = group.upper[i];
    if (!std::isfinite(lo) || !std::isfinite(hi) || !(lo < hi)) {
      std::ostringstream msg;
      msg << robot.descriptionPath().string() << ": groups." << group.name << ": variable '"
          << v.name << "' needs finite bounds lower < upper for a roadmap, found [" << lo << ", "
          << hi << "]";
      throw InputError(msg.str());
    }
    s.names.push_back(v.name);
    s.lower.push_back(lo);
    s.upper.push_back(hi);
    s.continuous.push_back(v.continuous);
  }
  return s;
}

bool GroupStateSpace::contains(std::span<const double> q) const noexcept {
  if (q.size() != dimension()) return false;
  for (std::size_t i = 0; i < q.size(); ++i)
    if (!(q[i] >= lower[i] && q[i] <= upper[i])) return false;
  return true;
}

}  // namespace privmap::roadmap
