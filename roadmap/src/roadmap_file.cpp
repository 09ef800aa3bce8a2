#include "privmap/roadmap/roadmap_file.hpp"

#include <span>
#include <stdexcept>

#include "privmap/foundation/atomic_file.hpp"
#include "privmap/foundation/binary_io.hpp"

namespace privmap::roadmap {

namespace {

constexpr std::size_t kHeaderBytes = 96;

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
