#pragma once
// Is the straight joint-space segment between two valid configurations collision-free?
//
// The segment of length L is cut into n = ceil(L / resolution) equal pieces and the n − 1
// interior points are checked (the endpoints are known valid), so consecutive checked states
// are at most `resolution` apart in the roadmap metric. Points are visited coarse to fine
// (n/2, then the quarters, …) so a blocked segment is usually rejected after a few checks.
// motionValid checks them kernels::kLanes at a time (ConfigurationChecker::allValid), in that
// order: the first batch is spread over the whole motion ("raked", as VAMP does), and each
// later one fills the gaps between those already checked. The verdict is the same as checking
// every point alone, since a motion is valid exactly when all its points are.
//
// Default resolution 0.05 (radians for joints, metres for the base, mixed in the Euclidean
// metric). That is 2.5 times finer than OMPL's default check spacing (1% of the space's
// extent: about 0.13 for arm_torso, 0.12 for base_head); 0.05 rad about Fetch's shoulder moves
// the gripper at most about 5.5 cm, 0.05 m of base translation moves every link 5 cm, against
// collision spheres of 4.4 to 34 cm diameter. The tests recheck edges at half the spacing.

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "privmap/roadmap/configuration_checker.hpp"

namespace privmap::roadmap {

inline constexpr double kDefaultMotionResolution = 0.05;

/// Per-thread scratch for motion checks.
struct MotionWorkspace {
  ConfigurationChecker::Workspace checker;
  ConfigurationChecker::BatchWorkspace batch;
  std::vector<double> q;
  std::vector<double> states;        ///< one batch of interior states, one after another
  std::uint64_t states_checked = 0;  ///< interior states tested so far (for reports)

  explicit MotionWorkspace(const ConfigurationChecker& c)
      : checker(c.makeWorkspace()),
        batch(c.makeBatchWorkspace()),
        q(c.group().dimension()),
        states(c.group().dimension() * kernels::kLanes) {}
};

/// Number of equal pieces a segment of this length is checked in (at least 1).
std::size_t motionSegments(double length, double resolution) noexcept;

/// True when every interior check point of a → b is valid. a and b are assumed valid.
/// states_checked grows by the points of each batch checked (all of them for a valid motion).
bool motionValid(const ConfigurationChecker& checker, MotionWorkspace& ws,
                 std::span<const double> a, std::span<const double> b, double resolution) noexcept;

/// Walks a → b in order; returns the fraction in [0, 1] of the last valid check point before
/// the first invalid one (1 when the whole segment is valid).
double lastValidFraction(const ConfigurationChecker& checker, MotionWorkspace& ws,
                         std::span<const double> a, std::span<const double> b,
                         double resolution) noexcept;

}  // namespace privmap::roadmap
