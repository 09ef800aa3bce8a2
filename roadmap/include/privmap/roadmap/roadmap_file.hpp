#pragma once
// The roadmap file: a versioned little-endian binary that later stages can trust.
//
// Layout (format 1), every section 8-byte aligned:
//   header (96 bytes): magic "PRIVMAPR", u32 version, u32 dimension, u64 vertices, u64 edges,
//     u64 metadata bytes, 16-byte scene hash, u32 builder, u32 reserved, u64 seed,
//     u64 requested vertices, f64 resolution, u64 total file bytes
//   metadata: f64 lower[d], f64 upper[d], group name and d joint names (u32 length + bytes
//     each), zero padding
//   f64 states[vertices × d]      row-major, vertex order
//   u64 offsets[vertices + 1]     CSR
//   u32 targets[2 × edges]        ascending per vertex, zero-padded to 8 bytes
//   f64 lengths[2 × edges]        per arc, equal on both arcs of an edge
//   16-byte XXH3-128 checksum of every byte before it
// The thread count and timings are not stored: equal settings give equal bytes.

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "privmap/foundation/content_hash.hpp"
#include "privmap/roadmap/roadmap_graph.hpp"
#include "privmap/roadmap/roadmap_settings.hpp"

namespace privmap::roadmap {

inline constexpr char kRoadmapMagic[8] = {'P', 'R', 'I', 'V', 'M', 'A', 'P', 'R'};
inline constexpr std::uint32_t kRoadmapFormatVersion = 1;

/// What a roadmap was built from and how.
struct RoadmapInfo {
  std::string group;
  std::vector<std::string> joints;   ///< group variable names, one per dimension
  std::vector<double> lower, upper;  ///< the state-space bounds
  ContentHash scene_hash;            ///< scenes::validityHash of the scene and group
  BuilderKind builder = BuilderKind::Parallel;
  std::uint64_t seed = 0;
  std::uint64_t requested_vertices = 0;
  double resolution = 0.0;

  friend bool operator==(const RoadmapInfo&, const RoadmapInfo&) = default;
};

struct Roadmap {
  RoadmapInfo info;
  RoadmapGraph graph;
  /// The file's checksum: the identity later stages record (set by parseRoadmap).
  ContentHash checksum;
};

/// The file's bytes.
std::string serializeRoadmap(const RoadmapInfo& info, const RoadmapGraph& graph);

/// Parses and checks a file's bytes. Throws InputError "<label>: <field>: <problem>" for a
/// wrong magic or version, a truncated or oversized file, a checksum mismatch, inconsistent
/// counts or a malformed graph; and, since a checksum proves only that the bytes are whole,
/// for any record a writer could not have written, naming the first: a resolution that is not
/// a finite positive length, bounds that are not finite with lower <= upper, a group or joint
/// name that is empty, not UTF-8 or holds a control character, a repeated joint, a state that
/// is not finite or outside the bounds ("vertex 12: joint 'elbow' = 4 is outside ..."), or an
/// edge whose length is not positive or not its endpoints' distance (within 1e-9 relative:
/// "edge 17 (3-9): length 0.5 does not match its endpoints' distance 0.41"). One linear pass.
Roadmap parseRoadmap(std::string_view bytes, const std::string& label);

/// Throws InputError naming both files when the roadmap was not built for `group` of a scene
/// whose validity hash is `scene_hash`.
void requireRoadmapMatches(const Roadmap& roadmap, const std::string& roadmap_label,
                           const ContentHash& scene_hash, const std::string& scene_label,
                           const std::string& group);

/// Writes the roadmap file atomically; returns its size in bytes. Throws std::runtime_error
/// naming the path when it cannot be written.
std::size_t saveRoadmap(const std::filesystem::path& file, const RoadmapInfo& info,
                        const RoadmapGraph& graph);

/// Reads and checks a roadmap file (InputError for a missing, corrupt, truncated or
/// wrong-version file).
Roadmap loadRoadmap(const std::filesystem::path& file);

}  // namespace privmap::roadmap
