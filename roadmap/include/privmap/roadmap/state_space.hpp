#pragma once
// The configuration space a roadmap lives in: a box in R^d, one axis per group variable.
//
// Bounds come from the joint limits, narrowed by the scene (the workspace rectangle bounds a
// planar base's x and y). Continuous joints (and the base yaw) are bounded to [-pi, pi] and do
// NOT wrap: distance is the Euclidean norm of the joint-vector difference, the paper's path
// length, so a roadmap edge never crosses the +-pi seam.

#include <Eigen/Core>
#include <cmath>
#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "privmap/roadmap/robot_model.hpp"

namespace privmap::roadmap {

struct GroupStateSpace {
  std::string group;
  std::vector<std::string> names;  ///< group variable names, in group order
  std::vector<double> lower, upper;
  std::vector<bool> continuous;

  /// Throws InputError naming the group and variable when a bound is not finite.
  static GroupStateSpace fromGroup(const RobotModel& robot, const PlanningGroup& group);

  std::size_t dimension() const noexcept { return names.size(); }
  bool contains(std::span<const double> q) const noexcept;
};

/// The roadmap metric: the Euclidean norm of a − b (summed in index order, so the result is
/// bit-identical wherever it is computed).
inline double euclideanDistance(std::span<const double> a, std::span<const double> b) noexcept {
  double s = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const double d = a[i] - b[i];
    s += d * d;
  }
  return std::sqrt(s);
}

/// out = a + t (b − a).
inline void interpolate(std::span<const double> a, std::span<const double> b, double t,
                        std::span<double> out) noexcept {
  for (std::size_t i = 0; i < a.size(); ++i) out[i] = a[i] + t * (b[i] - a[i]);
}

}  // namespace privmap::roadmap
