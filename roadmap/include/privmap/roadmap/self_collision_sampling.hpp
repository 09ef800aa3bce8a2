#pragma once
// Finding the link pairs that need no self-collision test, by sampling (as MoveIt's setup
// assistant does): adjacent links always touch; pairs that collide in every sample are
// artefacts of the sphere approximation; pairs that never collide in many samples cannot.

#include <cstdint>
#include <vector>

#include "privmap/roadmap/robot_model.hpp"

namespace privmap::roadmap {

struct SelfCollisionSampling {
  std::size_t samples = 50000;
  std::uint64_t seed = 1;
  /// A pair colliding in at least this share of samples counts as always colliding.
  double always_fraction = 0.99;
};

/// Adjacent pairs, then "always" and "never" pairs, sorted by link index. Every variable is
/// drawn uniformly within its limits, except the planar base (it cannot change self-collision).
std::vector<AllowedCollision> sampleAllowedCollisions(const RobotModel& robot,
                                                      const SelfCollisionSampling& settings);

}  // namespace privmap::roadmap
