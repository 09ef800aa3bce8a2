#pragma once
// Finding the link pairs that need no self-collision test, by sampling (as MoveIt's setup
// assistant does): adjacent links always touch; pairs that collide in every sample are
// artefacts of the sphere approximation; pairs that collide in the default configuration are
// parts that touch on the real robot too; pairs that never collide in many samples cannot.

#include <cstdint>
#include <vector>

#include "privmap/foundation/setting_check.hpp"
#include "privmap/roadmap/robot_model.hpp"

namespace privmap::roadmap {

struct SelfCollisionSampling {
  std::size_t samples = 50000;
  std::uint64_t seed = 1;
  /// A pair colliding in at least this share of samples counts as always colliding.
  double always_fraction = 0.99;
};

/// Samples: 10000 to 100 million. Fewer samples miss rare collisions and so exempt pairs that
/// do collide (with 0 every pair looks collision-free and is exempt).
SettingCheck checkSampleCount(double samples);

/// Adjacent, "always", "default" and "never" pairs, sorted by link index. Variables of the planning
/// groups are drawn uniformly within their limits, except the planar base (it cannot change
/// self-collision); all others stay at their defaults.
std::vector<AllowedCollision> sampleAllowedCollisions(const RobotModel& robot,
                                                      const SelfCollisionSampling& settings);

}  // namespace privmap::roadmap
