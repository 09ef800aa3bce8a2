#pragma once
// `privmap robot allowed-collisions`: sample a robot and write its allowed-collision list.

#include <filesystem>

#include "privmap/roadmap/self_collision_sampling.hpp"

namespace privmap::batch {

/// Samples the robot (its allowed-collision file is ignored) and writes the YAML list
/// atomically to `output`. Returns the number of pairs written.
std::size_t writeAllowedCollisions(const std::filesystem::path& robot_description,
                                   const roadmap::SelfCollisionSampling& settings,
                                   const std::filesystem::path& output);

}  // namespace privmap::batch
