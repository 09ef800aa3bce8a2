#pragma once
// Crowd generation: humans placed at random with a minimum spacing, reproducible by seed; and
// the `crowd:` block that describes one (a scene's, and an experiment's crowd studies).

#include <initializer_list>
#include <span>
#include <string>
#include <vector>

#include "privmap/scenes/scene.hpp"

namespace privmap::yaml {
class YamlNode;
}

namespace privmap::scenes {

/// Reads a `crowd:` block (the scene format's, see README "Scenes"): count (required, >= 0),
/// region {x: [min, max], y: [min, max]} (required), min_spacing, seed, height (one value or
/// [min, max]), facing ('random' or a point [x, y]), privacy_radius, mesh (relative to the
/// block's file; default: the shipped human). `extra_keys` are further fields the caller
/// allows and reads itself. With `count_and_seed` false the block has neither `count` nor
/// `seed` (the caller's own fields say how many people and which seeds): both are unknown
/// fields there, and the spec keeps count 0 and seed 1. Throws InputError "<file>:<line>:
/// <field>: <problem>" for an unknown field or a bad value.
CrowdSpec readCrowdSpec(const yaml::YamlNode& node,
                        std::initializer_list<const char*> extra_keys = {},
                        bool count_and_seed = true);

/// How far a person's body reaches from their vertical axis, for keeping them out of furniture.
inline constexpr double kPersonRadius = 0.25;

/// At most how many people fit in `region` with their axes at least `min_spacing` apart: Oler's
/// bound for points in a convex region, 2A/(sqrt(3) d^2) + P/(2d) + 1 (hexagonal packing plus
/// the border). A count above it can never be placed, so it is refused before any attempt.
std::size_t crowdCapacity(const Workspace& region, double min_spacing);

/// "cannot place N people ... at most M fit (...)" when spec.count exceeds crowdCapacity, else
/// an empty string.
std::string crowdCapacityProblem(const CrowdSpec& spec);

/// Places spec.count humans in spec.region, each at least spec.min_spacing from every other
/// and from the `existing` humans, and with their body (kPersonRadius about the axis) clear of
/// the footprint of every obstacle in `avoid` (boxes as rotated rectangles, spheres and
/// cylinders as discs, meshes by their bounding rectangle). Deterministic for a seed on every
/// platform. Throws InputError (naming `source`) when the region cannot hold that many: at
/// once when the count exceeds crowdCapacity, else after at most 1000 (count + 1) attempts.
std::vector<Human> generateCrowd(const CrowdSpec& spec, const std::vector<Human>& existing,
                                 const std::string& source, std::span<const Obstacle> avoid = {});

}  // namespace privmap::scenes
