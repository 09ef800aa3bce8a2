#include "privmap/labels/label_file.hpp"

#include <cmath>
#include <set>
#include <stdexcept>

#include "privmap/foundation/atomic_file.hpp"
#include "privmap/foundation/binary_io.hpp"
#include "privmap/foundation/input_error.hpp"
#include "privmap/foundation/text_format.hpp"
#include "privmap/foundation/utf8_text.hpp"
#include "privmap/roadmap/motion_validation.hpp"

namespace privmap::batch {

namespace {

constexpr std::size_t kHeaderBytes = 112;
constexpr std::uint32_t kModelRays = 0, kModelAnalytic = 1;
constexpr std::uint32_t kFlagBlockedMask = 1;

std::uint64_t maskBytes(std::uint64_t edges) { return padded8((edges + 7) / 8); }

// The header's counts and flags as read; LabelInfo takes the rest.
struct LabelHeader {
  std::uint32_t model = 0, occlusion = 0, flags = 0;
  std::uint64_t rays = 0, edges = 0, regions = 0, entries = 0, meta_bytes = 0, total = 0;
  bool masked() const { return (flags & kFlagBlockedMask) != 0; }
};

// The version, then every header field in file order, then the size and checksum.
LabelHeader readHeader(BinaryReader& r, LabelFile& out) {
  r.requireMagic(std::string_view(kLabelMagic, sizeof kLabelMagic), kHeaderBytes, "label");
  r.seek(sizeof kLabelMagic);
  const auto version = r.get<std::uint32_t>("version");
  if (version != kLabelFormatVersion)
    r.fail("version", "this privmap reads label format " + std::to_string(kLabelFormatVersion) +
                          ", the file has format " + std::to_string(version) +
                          " (relabel with privmap label)");
  LabelHeader h;
  LabelInfo& info = out.info;
  h.model = r.get<std::uint32_t>("model");
  h.occlusion = r.get<std::uint32_t>("occlusion");
  h.flags = r.get<std::uint32_t>("flags");
  h.rays = r.get<std::uint64_t>("rays");
  info.resolution = r.get<double>("resolution");
  h.edges = r.get<std::uint64_t>("edge count");
  h.regions = r.get<std::uint64_t>("region count");
  h.entries = r.get<std::uint64_t>("region entries");
  h.meta_bytes = r.get<std::uint64_t>("metadata size");
  info.roadmap_checksum = r.getHash("roadmap checksum");
  info.visibility_hash = r.getHash("visibility hash");
  h.total = r.get<std::uint64_t>("file size");
  out.checksum = r.requireSizeAndChecksum(h.total);
  return h;
}

// The checksum holds; the checks below catch a writer bug, not corruption.
void checkHeader(const BinaryReader& r, const LabelHeader& h, LabelInfo& info) {
  if (h.model > kModelAnalytic) r.fail("model", "unknown model id " + std::to_string(h.model));
  if (h.occlusion > 1 || (h.occlusion == 1 && h.model != kModelRays))
    r.fail("occlusion", "flag " + std::to_string(h.occlusion) + " is not 0 or 1 (1 only with " +
                            "the rays model)");
  if (h.model == kModelAnalytic && h.rays != 0)
    r.fail("rays", "the analytic model has no rays, found " + std::to_string(h.rays));
  info.visibility.model =
      h.model == kModelRays ? kernels::VisibilityModel::Rays : kernels::VisibilityModel::Analytic;
  info.visibility.occlusion = h.occlusion != 0;
  info.visibility.rays = h.rays ? h.rays : kernels::kDefaultRayCount;
  if (h.model == kModelRays && h.rays == 0) r.fail("rays", "the rays model needs at least 1 ray");
  if (!(std::isfinite(info.resolution) && info.resolution > 0.0))
    r.fail("resolution",
           "must be a finite length greater than 0, found " + numberText(info.resolution));
  // Bounds first, so that the expected size below cannot overflow.
  const bool plausible = h.meta_bytes <= h.total && h.edges <= h.total / 24 &&
                         h.entries <= h.total / 8 && h.regions <= h.meta_bytes / 4;
  if (h.flags & ~kFlagBlockedMask) r.fail("flags", "unknown flags " + std::to_string(h.flags));
  const std::uint64_t expected =
      plausible ? kHeaderBytes + h.meta_bytes + h.edges * 16 + (h.edges + 1) * 8 + h.entries * 8 +
                      (h.masked() ? maskBytes(h.edges) : 0) + kChecksumBytes
                : 0;
  if (!plausible || expected != h.total || h.meta_bytes % 8 != 0)
    r.fail("counts", "the edge, region and metadata counts do not add up to the file size");
}

// The region names (metadata), then the arrays and the blocked mask, each in its section.
void readSections(BinaryReader& r, const LabelHeader& h, LabelFile& out) {
  r.limit(kHeaderBytes + h.meta_bytes);
  for (std::uint64_t i = 0; i < h.regions; ++i)
    out.info.regions.push_back(r.getString("region names"));
  r.limit(h.total - kChecksumBytes);
  r.seek(kHeaderBytes + h.meta_bytes);
  EdgeLabels& l = out.labels;
  l.segments = r.getArray<std::uint32_t>(h.edges, "segments");
  l.violating = r.getArray<std::uint32_t>(h.edges, "violating");
  l.exposed_rays = r.getArray<std::uint64_t>(h.edges, "exposed rays");
  l.region_offsets = r.getArray<std::uint64_t>(h.edges + 1, "region offsets");
  l.region_seen = r.getArray<RegionSeen>(h.entries, "region entries");
  if (h.masked()) {
    const auto bits = r.getArray<std::uint8_t>(maskBytes(h.edges), "blocked mask");
    l.blocked.resize(h.edges);
    for (std::uint64_t e = 0; e < h.edges; ++e) l.blocked[e] = (bits[e / 8] >> (e % 8)) & 1u;
  }
}

// Region names become `seen:<name>` columns and JSON keys: fine names, each once.
void checkRegionNames(const BinaryReader& r, const LabelInfo& info) {
  std::set<std::string> names;
  for (std::size_t i = 0; i < info.regions.size(); ++i) {
    if (const std::string problem = nameProblem(info.regions[i]); !problem.empty())
      r.fail("region names", "region " + std::to_string(i) + ": the name " + problem);
    if (!names.insert(info.regions[i]).second)
      r.fail("region names", "'" + info.regions[i] + "' appears twice");
  }
}

// At most the bundle's N rays per violating segment see someone (none without rays).
bool exposureInRange(const LabelHeader& h, const EdgeLabels& l, std::uint64_t e) {
  const std::uint64_t exposed = l.exposed_rays[e];
  if (h.rays == 0) return exposed == 0;
  return exposed / h.rays + (exposed % h.rays != 0) <= l.violating[e];
}

// One edge's label: segment counts, offsets, mask, and its region entries (sorted, in range).
void checkEdge(const BinaryReader& r, const LabelHeader& h, const EdgeLabels& l, std::uint64_t e) {
  if (l.violating[e] > l.segments[e] || l.segments[e] == 0)
    r.fail("violating", "edge " + std::to_string(e) + " has more violating segments than segments");
  if (!exposureInRange(h, l, e))
    r.fail("exposed rays", "edge " + std::to_string(e) + ": " + std::to_string(l.exposed_rays[e]) +
                               " exposed rays exceed " + std::to_string(h.rays) +
                               " per violating segment (" + std::to_string(l.violating[e]) + ")");
  if (l.region_offsets[e + 1] < l.region_offsets[e])
    r.fail("region offsets", "decrease at edge " + std::to_string(e));
  if (h.masked() && l.blocked[e] &&
      (l.violating[e] != 0 || l.region_offsets[e + 1] != l.region_offsets[e]))
    r.fail("blocked mask", "blocked edge " + std::to_string(e) + " has a label that sees someone");
  std::uint64_t previous = 0;
  for (std::uint64_t i = l.region_offsets[e]; i < l.region_offsets[e + 1]; ++i) {
    const RegionSeen& s = l.region_seen[i];
    if (s.region >= h.regions || (i > l.region_offsets[e] && s.region <= previous) ||
        s.segments == 0 || s.segments > l.violating[e])
      r.fail("region entries", "edge " + std::to_string(e) + " has an inconsistent region entry");
    previous = s.region;
  }
}

void checkLabels(const BinaryReader& r, const LabelHeader& h, const EdgeLabels& l) {
  if (l.region_offsets.front() != 0 || l.region_offsets.back() != h.entries)
    r.fail("region offsets", "do not span the region entries");
  for (std::uint64_t e = 0; e < h.edges; ++e) checkEdge(r, h, l, e);
}

}  // namespace

std::string serializeLabels(const LabelInfo& info, const EdgeLabels& labels) {
  const std::size_t edges = labels.edgeCount();
  BinaryWriter meta;
  for (const auto& name : info.regions) meta.putString(name);
  meta.pad8();
  const std::uint64_t entries = labels.region_seen.size();
  const bool masked = !labels.blocked.empty();
  if (masked && labels.blocked.size() != edges)
    throw std::invalid_argument(
        "serializeLabels: the blocked mask does not have one flag per edge");
  const std::uint64_t total = kHeaderBytes + meta.bytes().size() + edges * 16 + (edges + 1) * 8 +
                              entries * 8 + (masked ? maskBytes(edges) : 0) + kChecksumBytes;

  const bool rays = info.visibility.model == kernels::VisibilityModel::Rays;
  BinaryWriter w;
  w.bytes().reserve(total);
  w.bytes().append(kLabelMagic, sizeof kLabelMagic);
  w.put(kLabelFormatVersion);
  w.put(rays ? kModelRays : kModelAnalytic);
  w.put(static_cast<std::uint32_t>(rays && info.visibility.occlusion));
  w.put(masked ? kFlagBlockedMask : std::uint32_t{0});
  w.put(static_cast<std::uint64_t>(rays ? info.visibility.rays : 0));
  w.put(info.resolution);
  w.put(static_cast<std::uint64_t>(edges));
  w.put(static_cast<std::uint64_t>(info.regions.size()));
  w.put(entries);
  w.put(static_cast<std::uint64_t>(meta.bytes().size()));
  w.putHash(info.roadmap_checksum);
  w.putHash(info.visibility_hash);
  w.put(total);
  w.bytes() += meta.bytes();
  w.putArray(labels.segments);
  w.putArray(labels.violating);
  w.putArray(labels.exposed_rays);
  w.putArray(labels.region_offsets);
  w.putArray(labels.region_seen);
  if (masked) {
    std::vector<std::uint8_t> bits(maskBytes(edges), 0);
    for (std::size_t e = 0; e < edges; ++e)
      if (labels.blocked[e]) bits[e / 8] |= static_cast<std::uint8_t>(1u << (e % 8));
    w.putArray(bits);
  }
  w.putChecksum();
  return std::move(w.bytes());
}

LabelFile parseLabels(std::string_view bytes, const std::string& label) {
  BinaryReader r(bytes, label);
  LabelFile out;
  const LabelHeader h = readHeader(r, out);
  checkHeader(r, h, out.info);
  readSections(r, h, out);
  checkRegionNames(r, out.info);
  checkLabels(r, h, out.labels);
  return out;
}

std::size_t saveLabels(const std::filesystem::path& file, const LabelInfo& info,
                       const EdgeLabels& labels) {
  const std::string bytes = serializeLabels(info, labels);
  writeFileAtomically(file, bytes);
  return bytes.size();
}

LabelFile loadLabels(const std::filesystem::path& file) {
  return parseLabels(readWholeFile(file, "label"), file.string());
}

void requireLabelsForRoadmap(const LabelFile& labels, const std::string& labels_label,
                             const roadmap::Roadmap& roadmap, const std::string& roadmap_label) {
  if (labels.info.roadmap_checksum != roadmap.checksum)
    throw InputError(labels_label + ": roadmap checksum: the labels were computed for another " +
                     "roadmap (" + labels.info.roadmap_checksum.hex() + ") than " + roadmap_label +
                     " (" + roadmap.checksum.hex() + "); relabel with privmap label");
  const auto& g = roadmap.graph;
  if (labels.labels.edgeCount() != g.edgeCount())
    throw InputError(labels_label + ": edge count: " + std::to_string(labels.labels.edgeCount()) +
                     " labels for the " + std::to_string(g.edgeCount()) + " edges of " +
                     roadmap_label);
  for (std::size_t e = 0; e < g.edgeCount(); ++e)
    if (labels.labels.segments[e] != roadmap::motionSegments(g.length(e), labels.info.resolution))
      throw InputError(labels_label + ": segments: edge " + std::to_string(e) +
                       " does not have the segments its length in " + roadmap_label +
                       " gives at the file's resolution");
}

void requireLabelsForScene(const LabelFile& labels, const std::string& labels_label,
                           const ContentHash& visibility_hash, const std::string& scene_label) {
  if (labels.info.visibility_hash != visibility_hash)
    throw InputError(labels_label + ": visibility hash: the labels were computed for other " +
                     "privacy regions, camera or occluders (" + labels.info.visibility_hash.hex() +
                     ") than " + scene_label + " has (" + visibility_hash.hex() +
                     "); relabel with privmap label");
}

}  // namespace privmap::batch
