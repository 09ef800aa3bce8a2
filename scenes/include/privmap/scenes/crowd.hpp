#pragma once
// Crowd generation: humans placed at random with a minimum spacing, reproducible by seed.

#include <vector>

#include "privmap/scenes/scene.hpp"

namespace privmap::scenes {

/// Places spec.count humans in spec.region, each at least spec.min_spacing from every other
/// and from the `existing` humans. Deterministic for a seed on every platform.
/// Throws InputError (naming `source`) when the region cannot hold that many.
std::vector<Human> generateCrowd(const CrowdSpec& spec, const std::vector<Human>& existing,
                                 const std::string& source);

}  // namespace privmap::scenes
