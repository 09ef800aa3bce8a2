#pragma once
// How a roadmap is built: one aggregate whose members carry their defaults, so that
// RoadmapSettings{} is a complete request and a caller sets only the fields it changes.

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "privmap/foundation/setting_check.hpp"
#include "privmap/roadmap/motion_validation.hpp"

namespace privmap::roadmap {

enum class BuilderKind : std::uint8_t {
  Parallel = 0,  ///< batch PRM*: TBB-parallel sampling and edge checks, deterministic by seed
  Ompl = 1,      ///< ompl::geometric::PRMstar grown to N milestones (serial; the reference)
};

std::string_view builderName(BuilderKind kind) noexcept;  ///< "parallel", "ompl"
/// Throws InputError "<field>: unknown builder '…' (expected parallel or ompl)".
BuilderKind parseBuilder(std::string_view name, std::string_view field = "--builder");

struct RoadmapSettings {
  std::size_t vertices = 0;  ///< milestones; 0 = defaultVertexCount(group)
  std::uint64_t seed = 1;
  BuilderKind builder = BuilderKind::Parallel;
  std::size_t threads = 0;  ///< 0 = every hardware thread; never changes the result
  double resolution = kDefaultMotionResolution;  ///< motion-check spacing, roadmap metric
  bool allow_large = false;  ///< lift the default vertex limit (checkVertexCount)
};

/// Vertices: 2 to 200000 by default (about 4 million edges and a few minutes on 2 cores; the
/// largest roadmap the benchmarks build has 64000), at most 4294967295 with allow_large (the
/// roadmap file's vertex ids are 32-bit).
SettingCheck checkVertexCount(double vertices, bool allow_large);

/// Vertices for a group when none are asked for. In the shipped scenes 100 random valid
/// start/goal pairs all connect from about 300 (arm_torso) and 200 (base_head) vertices on;
/// the defaults keep a wide margin and give shorter paths, at a few seconds of build time
/// on 2 cores (numbers in the README): arm_torso 4000, base_head 2000, any other group 1000.
std::size_t defaultVertexCount(std::string_view group) noexcept;

}  // namespace privmap::roadmap
