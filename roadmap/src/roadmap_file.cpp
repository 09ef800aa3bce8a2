#include "privmap/roadmap/roadmap_file.hpp"

#include <array>
#include <cstring>
#include <span>
#include <stdexcept>

#include "privmap/roadmap/input_error.hpp"

namespace privmap::roadmap {

namespace {

constexpr std::size_t kHeaderBytes = 96;
constexpr std::size_t kChecksumBytes = 16;

std::size_t padded8(std::size_t n) { return (n + 7) & ~std::size_t{7}; }

class Writer {
 public:
  template <class T>
  void put(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    out_.append(reinterpret_cast<const char*>(&v), sizeof(T));
  }
  template <class T>
  void putArray(std::span<const T> v) {
    out_.append(reinterpret_cast<const char*>(v.data()), v.size_bytes());
  }
  void putString(const std::string& s) {
    put(static_cast<std::uint32_t>(s.size()));
    out_.append(s);
  }
  void pad8() { out_.append(padded8(out_.size()) - out_.size(), '\0'); }
  std::string& bytes() { return out_; }

 private:
  std::string out_;
};

class Reader {
 public:
  Reader(std::string_view bytes, const std::string& label) : bytes_(bytes), label_(label) {}

  [[noreturn]] void fail(const std::string& field, const std::string& problem) const {
    throw InputError(label_ + ": " + field + ": " + problem);
  }
  void need(std::size_t n, const char* field) const {
    if (pos_ + n > limit_) fail(field, "runs past the end of its section (the file is corrupt)");
  }
  template <class T>
  T get(const char* field) {
    need(sizeof(T), field);
    T v;
    std::memcpy(&v, bytes_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return v;
  }
  template <class T>
  std::vector<T> getArray(std::size_t count, const char* field) {
    if (count > (limit_ - pos_) / sizeof(T))
      fail(field, "runs past the end of its section (the file is corrupt)");
    std::vector<T> v(count);
    std::memcpy(v.data(), bytes_.data() + pos_, count * sizeof(T));
    pos_ += count * sizeof(T);
    return v;
  }
  std::string getString(const char* field) {
    const auto n = get<std::uint32_t>(field);
    need(n, field);
    std::string s(bytes_.substr(pos_, n));
    pos_ += n;
    return s;
  }
  void seek(std::size_t pos) { pos_ = pos; }
  void limit(std::size_t end) { limit_ = end; }
  std::size_t pos() const { return pos_; }

 private:
  std::string_view bytes_;
  const std::string& label_;
  std::size_t pos_ = 0;
  std::size_t limit_ = std::string_view::npos;
};

std::string sizeText(std::uint64_t n) { return std::to_string(n) + " bytes"; }

}  // namespace

std::string serializeRoadmap(const RoadmapInfo& info, const RoadmapGraph& graph) {
  const std::size_t d = graph.dimension();
  if (info.joints.size() != d || info.lower.size() != d || info.upper.size() != d)
    throw std::invalid_argument(
        "serializeRoadmap: the info's joints and bounds do not match the graph's dimension");

  Writer meta;
  meta.putArray(std::span<const double>(info.lower));
  meta.putArray(std::span<const double>(info.upper));
  meta.putString(info.group);
  for (const auto& j : info.joints) meta.putString(j);
  meta.pad8();

  const std::size_t n = graph.vertexCount(), arcs = graph.arcCount();
  const std::uint64_t total = kHeaderBytes + meta.bytes().size() + n * d * 8 + (n + 1) * 8 +
                              padded8(arcs * 4) + arcs * 8 + kChecksumBytes;
  Writer w;
  w.bytes().reserve(total);
  w.bytes().append(kRoadmapMagic, sizeof kRoadmapMagic);
  w.put(kRoadmapFormatVersion);
  w.put(static_cast<std::uint32_t>(d));
  w.put(static_cast<std::uint64_t>(n));
  w.put(static_cast<std::uint64_t>(graph.edgeCount()));
  w.put(static_cast<std::uint64_t>(meta.bytes().size()));
  const auto hash = info.scene_hash.bytes();
  w.bytes().append(reinterpret_cast<const char*>(hash.data()), hash.size());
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
  const auto checksum = hashBytes(w.bytes()).bytes();
  w.bytes().append(reinterpret_cast<const char*>(checksum.data()), checksum.size());
  return std::move(w.bytes());
}

Roadmap parseRoadmap(std::string_view bytes, const std::string& label) {
  Reader r(bytes, label);
  if (bytes.size() < sizeof kRoadmapMagic ||
      std::memcmp(bytes.data(), kRoadmapMagic, sizeof kRoadmapMagic) != 0)
    r.fail("magic", "not a privmap roadmap file (it does not start with \"PRIVMAPR\")");
  if (bytes.size() < kHeaderBytes)
    r.fail("header", "truncated: the file has " + sizeText(bytes.size()) +
                         ", the header alone needs " + sizeText(kHeaderBytes));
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
  std::array<std::uint8_t, 16> hash{};
  for (auto& b : hash) b = r.get<std::uint8_t>("scene hash");
  const auto builder = r.get<std::uint32_t>("builder");
  r.get<std::uint32_t>("reserved");
  RoadmapInfo info;
  info.scene_hash = ContentHash::fromBytes(hash);
  info.seed = r.get<std::uint64_t>("seed");
  info.requested_vertices = r.get<std::uint64_t>("requested vertices");
  info.resolution = r.get<double>("resolution");
  const auto total = r.get<std::uint64_t>("file size");

  if (bytes.size() < total)
    r.fail("size", "truncated: the header says " + sizeText(total) + ", the file has " +
                       sizeText(bytes.size()));
  if (bytes.size() > total)
    r.fail("size", "the header says " + sizeText(total) + ", the file has " +
                       sizeText(bytes.size()) + " (trailing bytes: the file is corrupt)");
  const auto stored = ContentHash::fromBytes(std::span<const std::uint8_t, 16>(
      reinterpret_cast<const std::uint8_t*>(bytes.data() + total - kChecksumBytes), 16));
  const ContentHash computed = hashBytes(bytes.substr(0, total - kChecksumBytes));
  if (stored != computed)
    r.fail("checksum", "mismatch: the file is corrupt (stored " + stored.hex() + ", computed " +
                           computed.hex() + ")");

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

}  // namespace privmap::roadmap
