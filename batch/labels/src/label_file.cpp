#include "privmap/labels/label_file.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>

#include "privmap/foundation/atomic_file.hpp"
#include "privmap/foundation/binary_io.hpp"
#include "privmap/foundation/input_error.hpp"
#include "privmap/foundation/text_format.hpp"
#include "privmap/foundation/utf8_text.hpp"
#include "privmap/labels/label_focus.hpp"
#include "privmap/roadmap/motion_validation.hpp"

namespace privmap::batch {

namespace {

constexpr std::size_t kHeaderBytes = 128, kHeaderBytesV1 = 112;
constexpr std::uint32_t kModelRays = 0, kModelAnalytic = 1;
constexpr std::uint32_t kFlagBlockedMask = 1;

std::uint64_t maskBytes(std::uint64_t edges) { return padded8((edges + 7) / 8); }

// The header's counts and flags as read; LabelInfo takes the rest.
struct LabelHeader {
  std::uint32_t version = 0, model = 0, occlusion = 0, flags = 0;
  std::uint64_t rays = 0, edges = 0, regions = 0, entries = 0, meta_bytes = 0, total = 0;
  std::uint64_t cameras = 1, words = 0;
  bool masked() const { return (flags & kFlagBlockedMask) != 0; }
  std::size_t headerBytes() const { return version == 1 ? kHeaderBytesV1 : kHeaderBytes; }
  /// Bytes of the sections format 2 adds after the mask.
  std::uint64_t cameraSectionBytes() const {
    if (version == 1) return 0;
    return (cameras > 1 ? edges * cameras * 8 : 0) + (edges + 1) * 8 + padded8(words * 4);
  }
};

// The version, then every header field in file order, then the size and checksum.
LabelHeader readHeader(BinaryReader& r, LabelFile& out) {
  r.requireMagic(std::string_view(kLabelMagic, sizeof kLabelMagic), kHeaderBytesV1, "label");
  r.seek(sizeof kLabelMagic);
  LabelHeader h;
  h.version = r.get<std::uint32_t>("version");
  if (h.version != kLabelFormatVersion && h.version != 1)
    r.fail("version", "this privmap reads label formats 1 and " +
                          std::to_string(kLabelFormatVersion) + ", the file has format " +
                          std::to_string(h.version) + " (relabel with privmap label)");
  if (h.version != 1) r.requireMagic({kLabelMagic, sizeof kLabelMagic}, kHeaderBytes, "label");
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
  if (h.version != 1) {
    h.cameras = r.get<std::uint64_t>("camera count");
    h.words = r.get<std::uint64_t>("sighting words");
  }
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
  if (h.cameras == 0 || h.cameras > kMaxLabelCameras)
    r.fail("camera count", "must be 1 to " + std::to_string(kMaxLabelCameras) + ", found " +
                               std::to_string(h.cameras));
  const bool plausible = h.meta_bytes <= h.total && h.edges <= h.total / 24 &&
                         h.entries <= h.total / 8 && h.regions <= h.meta_bytes / 4 &&
                         h.words <= h.total / 4;
  if (h.flags & ~kFlagBlockedMask) r.fail("flags", "unknown flags " + std::to_string(h.flags));
  const std::uint64_t expected =
      plausible
          ? h.headerBytes() + h.meta_bytes + h.edges * 16 + (h.edges + 1) * 8 + h.entries * 8 +
                (h.masked() ? maskBytes(h.edges) : 0) + h.cameraSectionBytes() + kChecksumBytes
          : 0;
  if (!plausible || expected != h.total || h.meta_bytes % 8 != 0)
    r.fail("counts", "the edge, region and metadata counts do not add up to the file size");
}

// The region names (metadata), then the arrays and the blocked mask, each in its section.
void readSections(BinaryReader& r, const LabelHeader& h, LabelFile& out) {
  r.limit(h.headerBytes() + h.meta_bytes);
  for (std::uint64_t i = 0; i < h.regions; ++i)
    out.info.regions.push_back(r.getString("region names"));
  if (h.version != 1) {
    out.info.cameras.clear();
    for (std::uint64_t i = 0; i < h.cameras; ++i)
      out.info.cameras.push_back(r.getString("camera names"));
  }
  r.limit(h.total - kChecksumBytes);
  r.seek(h.headerBytes() + h.meta_bytes);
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
  l.cameras = static_cast<std::uint32_t>(h.cameras);
  if (h.version == 1) {
    l.sightings_known = false;
    l.sighting_offsets.assign(h.edges + 1, 0);
    return;
  }
  if (h.cameras > 1)
    l.camera_exposed_rays = r.getArray<std::uint64_t>(h.edges * h.cameras, "camera exposed rays");
  l.sighting_offsets = r.getArray<std::uint64_t>(h.edges + 1, "sighting offsets");
  l.sighting_words = r.getArray<std::uint32_t>(h.words, "sighting words");
}

// Region and camera names become `seen:<name>` columns and JSON keys: fine names, each once.
void checkNames(const BinaryReader& r, const std::vector<std::string>& list, const char* field,
                const char* what) {
  std::set<std::string> names;
  for (std::size_t i = 0; i < list.size(); ++i) {
    if (const std::string problem = nameProblem(list[i]); !problem.empty())
      r.fail(field, std::string(what) + " " + std::to_string(i) + ": the name " + problem);
    if (!names.insert(list[i]).second) r.fail(field, "'" + list[i] + "' appears twice");
  }
}

// At most each camera's N rays per violating segment see someone (none without rays).
bool exposureInRange(const LabelHeader& h, const EdgeLabels& l, std::uint64_t e) {
  const std::uint64_t exposed = l.exposed_rays[e];
  if (h.rays == 0) return exposed == 0;
  const std::uint64_t per_segment = h.rays * h.cameras;
  return exposed / per_segment + (exposed % per_segment != 0) <= l.violating[e];
}

// One edge's label: segment counts, offsets, mask, and its region entries (sorted, in range).
void checkEdge(const BinaryReader& r, const LabelHeader& h, const EdgeLabels& l, std::uint64_t e) {
  if (l.violating[e] > l.segments[e] || l.segments[e] == 0)
    r.fail("violating", "edge " + std::to_string(e) + " has more violating segments than segments");
  if (!exposureInRange(h, l, e))
    r.fail("exposed rays", "edge " + std::to_string(e) + ": " + std::to_string(l.exposed_rays[e]) +
                               " exposed rays exceed " + std::to_string(h.rays * h.cameras) +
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

// One edge's sightings: well-formed runs in canonical order, adding up to its violating
// segments, its per-region counts and (per camera) its exposed rays.
void checkSightings(const BinaryReader& r, const LabelHeader& h, const EdgeLabels& l,
                    std::uint64_t e, std::vector<std::uint32_t>& region_segments) {
  const auto fail = [&](const std::string& what) {
    r.fail("sighting words", "edge " + std::to_string(e) + ": " + what);
  };
  if (l.sighting_offsets[e + 1] < l.sighting_offsets[e])
    r.fail("sighting offsets", "decrease at edge " + std::to_string(e));
  const std::span<const std::uint32_t> words = l.sightings(e);
  std::uint64_t segments = 0, region_total = 0;
  std::span<const std::uint32_t> previous;
  for (std::size_t i = 0; i < words.size();) {
    if (words.size() - i < 2 || words[i + 1] == 0 || words[i + 1] > words.size() - i - 2 ||
        words[i] == 0)
      fail("a run is cut short, empty or of no segment");
    const auto pairs = words.subspan(i + 2, words[i + 1]);
    if (i > 0 &&
        !std::lexicographical_compare(previous.begin(), previous.end(), pairs.begin(), pairs.end()))
      fail("runs are not in ascending order");
    for (std::size_t p = 0; p < pairs.size(); ++p) {
      if (pairs[p] >= h.regions * h.cameras || (p > 0 && pairs[p] <= pairs[p - 1]))
        fail("a pair is out of range or out of order");
      if (p == 0 || pairs[p] / h.cameras != pairs[p - 1] / h.cameras) {
        region_segments[pairs[p] / h.cameras] += words[i];
        region_total += words[i];
      }
    }
    segments += words[i];
    previous = pairs;
    i += 2 + words[i + 1];
  }
  if (segments != l.violating[e]) fail("the runs do not add up to the violating segments");
  // Every listed region matches and the totals agree, so no run sees an unlisted region.
  std::uint64_t listed = 0;
  bool match = true;
  for (const RegionSeen& s : l.regionsSeen(e)) {
    match = match && region_segments[s.region] == s.segments;
    listed += s.segments;
    region_segments[s.region] = 0;
  }
  if (!match || listed != region_total) fail("the runs do not add up to the region entries");
  if (h.cameras > 1) {
    std::uint64_t exposed = 0;
    for (std::uint64_t c = 0; c < h.cameras; ++c) exposed += l.cameraExposedRays(c, e);
    if (exposed != l.exposed_rays[e])
      r.fail("camera exposed rays",
             "edge " + std::to_string(e) + ": the cameras' rays do not add up to its exposed rays");
  }
}

void checkLabels(const BinaryReader& r, const LabelHeader& h, const EdgeLabels& l) {
  if (l.region_offsets.front() != 0 || l.region_offsets.back() != h.entries)
    r.fail("region offsets", "do not span the region entries");
  if (l.sightings_known &&
      (l.sighting_offsets.front() != 0 || l.sighting_offsets.back() != h.words))
    r.fail("sighting offsets", "do not span the sighting words");
  std::vector<std::uint32_t> region_segments(h.regions, 0);
  for (std::uint64_t e = 0; e < h.edges; ++e) {
    checkEdge(r, h, l, e);
    if (l.sightings_known) checkSightings(r, h, l, e, region_segments);
  }
}

}  // namespace

std::string serializeLabels(const LabelInfo& info, const EdgeLabels& labels) {
  const std::size_t edges = labels.edgeCount();
  BinaryWriter meta;
  for (const auto& name : info.regions) meta.putString(name);
  for (const auto& name : info.cameras) meta.putString(name);
  meta.pad8();
  if (info.cameras.size() != labels.cameras || !labels.sightings_known ||
      labels.sighting_offsets.size() != edges + 1 ||
      labels.camera_exposed_rays.size() != (labels.cameras > 1 ? edges * labels.cameras : 0))
    throw std::invalid_argument(
        "serializeLabels: the camera names, per-camera rays or sightings do not fit the labels");
  const std::uint64_t words = labels.sighting_words.size();
  const std::uint64_t entries = labels.region_seen.size();
  const bool masked = !labels.blocked.empty();
  if (masked && labels.blocked.size() != edges)
    throw std::invalid_argument(
        "serializeLabels: the blocked mask does not have one flag per edge");
  const std::uint64_t total = kHeaderBytes + meta.bytes().size() + edges * 16 + (edges + 1) * 8 +
                              entries * 8 + (masked ? maskBytes(edges) : 0) +
                              (labels.cameras > 1 ? edges * labels.cameras * 8 : 0) +
                              (edges + 1) * 8 + padded8(words * 4) + kChecksumBytes;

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
  w.put(static_cast<std::uint64_t>(labels.cameras));
  w.put(words);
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
  if (labels.cameras > 1) w.putArray(labels.camera_exposed_rays);
  w.putArray(labels.sighting_offsets);
  w.putArray(labels.sighting_words);
  w.pad8();
  w.putChecksum();
  return std::move(w.bytes());
}

LabelFile parseLabels(std::string_view bytes, const std::string& label) {
  BinaryReader r(bytes, label);
  LabelFile out;
  const LabelHeader h = readHeader(r, out);
  checkHeader(r, h, out.info);
  readSections(r, h, out);
  checkNames(r, out.info.regions, "region names", "region");
  checkNames(r, out.info.cameras, "camera names", "camera");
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

void requireSightings(const LabelFile& labels, const std::string& labels_label,
                      const std::string& why) {
  if (!labels.labels.sightings_known)
    throw InputError(labels_label +
                     ": sightings: label format 1 keeps no per-camera sightings, "
                     "which " +
                     why + " needs; relabel with privmap label");
}

LabelFile focusLabelFile(const LabelFile& labels, const std::string& labels_label,
                         const LabelFocus& focus) {
  LabelFile out;
  out.info = labels.info;
  out.checksum = labels.checksum;
  try {
    out.labels = focusLabels(labels.labels, labels.info.regions.size(), focus);
  } catch (const std::invalid_argument& e) {
    throw InputError(labels_label + ": focus: " + e.what());
  }
  if (!focus.cameras.empty()) {
    out.info.cameras.clear();
    for (const std::uint32_t c : focus.cameras) out.info.cameras.push_back(labels.info.cameras[c]);
  }
  return out;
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
