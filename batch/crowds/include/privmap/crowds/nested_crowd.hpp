#pragma once
// Nested crowds: the crowd of n + k people of a seed is the crowd of n with k more, because
// scenes::generateCrowd places people one after another from the seed's draws (each draw's
// fate depends only on those placed before it). So a study that grows its crowd reuses the
// smaller crowd's work, exactly:
//   - the mask: a robot state blocked among n people stays blocked among n + k, and a state
//     the k new people block meets one of their boxes, so only edges near them are checked;
//   - the labels: a segment's verdicts change only where a new privacy region is within the
//     camera's reach, or where a new body is near enough to hide a ray (every ray ends within
//     range + the largest region's diameter of the camera); everywhere else the smaller crowd's
//     labels are the larger crowd's, bit for bit, with the free regions renumbered.
// nested_crowd_test.cpp checks both against the larger crowd computed from scratch.

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "privmap/crowds/crowd_instance.hpp"

namespace privmap::batch {

/// What an instance leaves for the next, larger crowd of its seed.
struct CrowdLayer {
  std::size_t size = 0;  ///< people in the crowd
  std::uint64_t seed = 0;
  std::vector<std::string> regions;  ///< the instance's privacy regions, in label order
  CrowdMask mask;
  CrowdLabels labels;
};

/// Edges whose labels `new_people` can change, in the crowd scene `crowd` (which holds them):
/// some camera apex along the edge within range + radius of one of their privacy regions, or
/// within range + twice the largest region radius of one of their bodies' boxes.
std::vector<std::uint8_t> edgesNearNewPeople(const EdgeEnvelopes& envelopes,
                                             const scenes::Scene& crowd,
                                             std::span<const scenes::Human> new_people);

/// The labels of `fresh` on the edges `take_fresh` marks and of `previous` on the others, the
/// latter's region indices renumbered by `region_map` (previous index → index in `fresh`'s
/// regions; increasing, so each edge's regions stay in ascending order).
EdgeLabels spliceLabels(const EdgeLabels& fresh, const EdgeLabels& previous,
                        std::span<const std::uint8_t> take_fresh,
                        std::span<const std::uint32_t> region_map);

/// previous's region index → the same region's index among `current` (matched by name, which
/// scenes keep unique). Throws std::logic_error if a previous region is missing.
std::vector<std::uint32_t> regionMap(std::span<const std::string> previous,
                                     std::span<const std::string> current);

}  // namespace privmap::batch
