#include "privmap/roadmap/roadmap_file.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <span>
#include <stdexcept>

#include "privmap/foundation/atomic_file.hpp"
#include "privmap/foundation/binary_io.hpp"
#include "privmap/foundation/text_format.hpp"
#include "privmap/foundation/utf8_text.hpp"
#include "privmap/roadmap/state_space.hpp"

namespace privmap::roadmap {

namespace {

constexpr std::size_t kHeaderBytes = 96;

// A stored length is euclideanDistance of its endpoints, bit for bit; the tolerance only
// forgives another machine's rounding, never a forged or stale length.
constexpr double kLengthRelativeTolerance = 1e-9, kLengthAbsoluteTolerance = 1e-12;

// The checks below run once the checksum holds: they catch a file forged with a valid
// checksum (or written by a bug), so each names the first bad record.

/// The group's name and joint names are fine names, the joints distinct; the resolution and
/// the bounds are finite, and every lower bound at most its upper.
void checkInfo(const BinaryReader& r, const RoadmapInfo& info) {
  if (!std::isfinite(info.resolution) || !(info.resolution > 0.0))
    r.fail("resolution",
           "must be a finite length greater than 0, found " + numberText(info.resolution));
  if (const std::string problem = nameProblem(info.group); !problem.empty())
    r.fail("group", "the group name " + problem);
  std::set<std::string> joints;
  for (std::size_t j = 0; j < info.joints.size(); ++j) {
    const std::string& name = info.joints[j];
    if (const std::string problem = nameProblem(name); !problem.empty())
      r.fail("joint names", "joint " + std::to_string(j) + ": the name " + problem);
    if (!joints.insert(name).second) r.fail("joint names", "'" + name + "' appears twice");
    const double lo = info.lower[j], hi = info.upper[j];
    if (!std::isfinite(lo) || !std::isfinite(hi) || !(lo <= hi))
      r.fail("bounds", "joint '" + name + "': [" + numberText(lo) + ", " + numberText(hi) +
                           "] are not finite bounds with lower <= upper");
  }
}

/// Every state finite and within the file's bounds.
void checkStates(const BinaryReader& r, const RoadmapInfo& info, const RoadmapGraph& graph) {
  for (std::size_t v = 0; v < graph.vertexCount(); ++v) {
    const std::span<const double> q = graph.state(v);
    for (std::size_t j = 0; j < q.size(); ++j) {
      if (q[j] >= info.lower[j] && q[j] <= info.upper[j]) continue;
      r.fail(
          "vertex " + std::to_string(v),
          "joint '" + info.joints[j] + "' = " + numberText(q[j]) +
              (std::isfinite(q[j]) ? " is outside the file's bounds [" + numberText(info.lower[j]) +
                                         ", " + numberText(info.upper[j]) + "]"
                                   : " is not finite"));
    }
  }
}

/// Every edge has a positive length equal to its endpoints' distance.
void checkEdgeLengths(const BinaryReader& r, const RoadmapGraph& graph) {
  for (std::size_t e = 0; e < graph.edgeCount(); ++e) {
    const std::uint32_t a = graph.source(e), b = graph.target(e);
    const double length = graph.length(e);
    const double distance = euclideanDistance(graph.state(a), graph.state(b));
    const double slack =
        kLengthRelativeTolerance * std::max(length, distance) + kLengthAbsoluteTolerance;
    if (length > 0.0 && std::abs(length - distance) <= slack) continue;
    const std::string edge =
        "edge " + std::to_string(e) + " (" + std::to_string(a) + "-" + std::to_string(b) + ")";
    if (!(length > 0.0)) r.fail(edge, "length " + numberText(length) + " is not positive");
    r.fail(edge, "length " + numberText(length) + " does not match its endpoints' distance " +
                     numberText(distance));
  }
}

}  // namespace

std::string serializeRoadmap(const RoadmapInfo& info, const RoadmapGraph& graph) {
  const std::size_t d = graph.dimension();
  if (info.joints.size() != d || info.lower.size() != d || info.upper.size() != d)
    throw std::invalid_argument(
        "serializeRoadmap: the info's joints and bounds do not match the graph's dimension");

  BinaryWriter meta;
  meta.putArray(std::span<const double>(info.lower));
  meta.putArray(std::span<const double>(info.upper));
  meta.putString(info.group);
  for (const auto& j : info.joints) meta.putString(j);
  meta.pad8();

  const std::size_t n = graph.vertexCount(), arcs = graph.arcCount();
  const std::uint64_t total = kHeaderBytes + meta.bytes().size() + n * d * 8 + (n + 1) * 8 +
                              padded8(arcs * 4) + arcs * 8 + kChecksumBytes;
  BinaryWriter w;
  w.bytes().reserve(total);
  w.bytes().append(kRoadmapMagic, sizeof kRoadmapMagic);
  w.put(kRoadmapFormatVersion);
  w.put(static_cast<std::uint32_t>(d));
  w.put(static_cast<std::uint64_t>(n));
  w.put(static_cast<std::uint64_t>(graph.edgeCount()));
  w.put(static_cast<std::uint64_t>(meta.bytes().size()));
  w.putHash(info.scene_hash);
  w.put(static_cast<std::uint32_t>(info.builder));
  w.put(std::uint32_t{0});
  w.put(info.seed);
  w.put(info.requested_vertices);
  w.put(info.resolution);
  w.put(total);
  w.bytes() += meta.bytes();
  w.putArray(graph.states());
  w.putArray(graph.offsets());
  w.putArray(graph.targets());
  w.pad8();
  w.putArray(graph.lengths());
  w.putChecksum();
  return std::move(w.bytes());
}

Roadmap parseRoadmap(std::string_view bytes, const std::string& label) {
  BinaryReader r(bytes, label);
  r.requireMagic(std::string_view(kRoadmapMagic, sizeof kRoadmapMagic), kHeaderBytes, "roadmap");
  r.seek(sizeof kRoadmapMagic);
  const auto version = r.get<std::uint32_t>("version");
  if (version != kRoadmapFormatVersion)
    r.fail("version", "this privmap reads roadmap format " + std::to_string(kRoadmapFormatVersion) +
                          ", the file has format " + std::to_string(version) +
                          " (rebuild it with privmap roadmap)");
  const auto dimension = r.get<std::uint32_t>("dimension");
  const auto n = r.get<std::uint64_t>("vertex count");
  const auto edges = r.get<std::uint64_t>("edge count");
  const auto meta_bytes = r.get<std::uint64_t>("metadata size");
  const ContentHash scene_hash = r.getHash("scene hash");
  const auto builder = r.get<std::uint32_t>("builder");
  r.get<std::uint32_t>("reserved");
  RoadmapInfo info;
  info.scene_hash = scene_hash;
  info.seed = r.get<std::uint64_t>("seed");
  info.requested_vertices = r.get<std::uint64_t>("requested vertices");
  info.resolution = r.get<double>("resolution");
  const auto total = r.get<std::uint64_t>("file size");

  const ContentHash stored = r.requireSizeAndChecksum(total);

  // The checksum holds, so the counts are what the writer wrote; still check they are coherent.
  if (dimension == 0) r.fail("dimension", "must be at least 1");
  if (builder > static_cast<std::uint32_t>(BuilderKind::Ompl))
    r.fail("builder", "unknown builder id " + std::to_string(builder));
  info.builder = static_cast<BuilderKind>(builder);
  // Bounds first, so the sum below cannot overflow.
  const bool plausible =
      meta_bytes <= total && n <= total / (8ULL * dimension) && edges <= total / 24;
  const std::uint64_t expected = plausible ? kHeaderBytes + meta_bytes + n * dimension * 8 +
                                                 (n + 1) * 8 + edges * 24 + kChecksumBytes
                                           : 0;
  if (!plausible || expected != total || meta_bytes % 8 != 0)
    r.fail("counts", "the vertex, edge and metadata counts do not add up to the file size");

  r.limit(kHeaderBytes + meta_bytes);
  info.lower = r.getArray<double>(dimension, "lower bounds");
  info.upper = r.getArray<double>(dimension, "upper bounds");
  info.group = r.getString("group");
  for (std::uint32_t j = 0; j < dimension; ++j) info.joints.push_back(r.getString("joint names"));

  r.limit(total - kChecksumBytes);
  r.seek(kHeaderBytes + meta_bytes);
  auto states = r.getArray<double>(n * dimension, "states");
  auto offsets = r.getArray<std::uint64_t>(n + 1, "offsets");
  auto targets = r.getArray<std::uint32_t>(2 * edges, "targets");
  r.seek(padded8(r.pos()));
  auto lengths = r.getArray<double>(2 * edges, "lengths");

  Roadmap out;
  out.info = std::move(info);
  out.checksum = stored;
  try {
    out.graph = RoadmapGraph::fromCsr(dimension, std::move(states), std::move(offsets),
                                      std::move(targets), std::move(lengths));
  } catch (const std::invalid_argument& e) {
    r.fail("adjacency", e.what());
  }
  if (out.graph.edgeCount() != edges) r.fail("edge count", "does not match the adjacency");
  checkInfo(r, out.info);
  checkStates(r, out.info, out.graph);
  checkEdgeLengths(r, out.graph);
  return out;
}

void requireRoadmapMatches(const Roadmap& roadmap, const std::string& roadmap_label,
                           const ContentHash& scene_hash, const std::string& scene_label,
                           const std::string& group) {
  if (roadmap.info.group != group)
    throw InputError(roadmap_label + ": group: the roadmap was built for group '" +
                     roadmap.info.group + "', but group '" + group + "' of " + scene_label +
                     " was asked for");
  if (roadmap.info.scene_hash != scene_hash)
    throw InputError(roadmap_label + ": scene hash: the roadmap was built for a different scene (" +
                     roadmap.info.scene_hash.hex() + ") than " + scene_label + " (" +
                     scene_hash.hex() + "); rebuild it with privmap roadmap");
}

std::size_t saveRoadmap(const std::filesystem::path& file, const RoadmapInfo& info,
                        const RoadmapGraph& graph) {
  const std::string bytes = serializeRoadmap(info, graph);
  writeFileAtomically(file, bytes);
  return bytes.size();
}

Roadmap loadRoadmap(const std::filesystem::path& file) {
  return parseRoadmap(readWholeFile(file, "roadmap"), file.string());
}

}  // namespace privmap::roadmap
