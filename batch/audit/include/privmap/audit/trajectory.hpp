#pragma once
// A trajectory to audit: waypoints of one planning group, joined by straight motions in joint
// space (the roadmap's motions), optionally timed.

#include <string>
#include <vector>

namespace privmap::batch {

struct Trajectory {
  std::string name;                            ///< for tables and messages (e.g. its file)
  std::vector<std::vector<double>> waypoints;  ///< group values, in the group's joint order
  /// Time of each waypoint (non-decreasing), or empty: untimed. Within a motion, time runs
  /// linearly with the distance travelled.
  std::vector<double> times;
};

}  // namespace privmap::batch
