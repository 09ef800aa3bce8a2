#pragma once
// What the camera sees along each roadmap edge, as exact counts (docs/architecture.md).
//
// An edge of length L is cut into n = ceil(L / resolution) equal segments and visibility is
// evaluated at each segment's midpoint. The label keeps counts, not lengths: the number of
// violating segments k (V = k·L/n), per region the number of segments that see it, and the sum
// over segments of the bundle rays that see some region (exposure integral = L/n · sum / N).
// Counts are exact and compact (integers, sparse per region); the lengths follow from them
// and the roadmap's edge length through one function, so every stage derives the same doubles.
//
// With several cameras (docs/cameras.md) a segment violates when any camera sees any region;
// the per-region counts are of segments where some camera sees the region, and the exposed
// rays are summed over cameras. What each camera saw is kept as sightings: per edge, how many
// segments saw each distinct set of (region, camera) pairs, a pair coded as
// region · cameras + camera. Any camera subset or any group of people follows from them
// exactly (label_focus.hpp), with no ray traced again.

#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace privmap::batch {

/// The most cameras one labelling may carry (a bounded input: each costs a ray bundle per
/// segment).
inline constexpr std::size_t kMaxLabelCameras = 8;

/// A region seen by some segments of a motion.
struct RegionSeen {
  std::uint32_t region = 0;    ///< index into the scene's regions
  std::uint32_t segments = 0;  ///< segments whose midpoint sees it
  friend bool operator==(const RegionSeen&, const RegionSeen&) = default;
};

/// The label of one straight motion, without its per-region part.
struct MotionTally {
  std::uint32_t segments = 0;      ///< n
  std::uint32_t violating = 0;     ///< segments whose midpoint sees some region
  std::uint64_t exposed_rays = 0;  ///< Σ over segments and cameras of rays that see some region
  // Work done, for reports (not part of the label).
  std::uint64_t rays_traced = 0;      ///< rays handed to Embree
  std::uint32_t segments_traced = 0;  ///< segments that handed Embree at least one ray
  std::array<std::uint64_t, kMaxLabelCameras> camera_exposed_rays{};  ///< exposed, per camera
};

/// Lengths of one motion, from its counts (the only place they are computed).
struct MotionMeasures {
  double length = 0.0;     ///< L
  double violation = 0.0;  ///< V = violating · L / n
  double exposure = 0.0;  ///< ∫ exposure ds = exposed_rays / N · L / n (0 for the analytic model)
  double others = 0.0;    ///< targeted sweeps: the length seeing someone but no target
};

/// `bundle_rays`: N of the rays model, 0 for the analytic model (which has no exposure).
inline MotionMeasures measures(double length, std::uint32_t segments, std::uint32_t violating,
                               std::uint64_t exposed_rays, std::uint64_t bundle_rays) noexcept {
  const double piece = segments ? length / static_cast<double>(segments) : 0.0;
  MotionMeasures m;
  m.length = length;
  m.violation = piece * static_cast<double>(violating);
  m.exposure = bundle_rays
                   ? piece * static_cast<double>(exposed_rays) / static_cast<double>(bundle_rays)
                   : 0.0;
  return m;
}

/// Seen length of a region along a motion.
inline double seenLength(double length, std::uint32_t segments, const RegionSeen& r) noexcept {
  return segments ? length / static_cast<double>(segments) * static_cast<double>(r.segments) : 0.0;
}

/// The sightings of one motion, a flat run list: for each distinct non-empty set of (region,
/// camera) pairs seen at some midpoints, [segments, size, pair_1 < ... < pair_size], the runs in
/// ascending lexicographic order of their pairs (so equal sightings give equal words).
struct SightingRun {
  std::uint32_t segments = 0;
  std::span<const std::uint32_t> pairs;
};

/// Calls visit(SightingRun) for each run of a motion's words.
template <class Visit>
void forEachSighting(std::span<const std::uint32_t> words, Visit&& visit) {
  for (std::size_t i = 0; i + 1 < words.size(); i += 2 + words[i + 1])
    visit(SightingRun{words[i], words.subspan(i + 2, words[i + 1])});
}

/// The labels of every edge of a roadmap, in its canonical edge order: per-edge arrays and the
/// per-region part in CSR form (edge e's regions are region_seen[offsets[e] .. offsets[e+1]),
/// ascending by region), and the sightings in CSR form the same way.
struct EdgeLabels {
  std::vector<std::uint32_t> segments;
  std::vector<std::uint32_t> violating;
  std::vector<std::uint64_t> exposed_rays;
  std::vector<std::uint64_t> region_offsets{0};
  std::vector<RegionSeen> region_seen;
  /// Edges no path may take (a crowd stands on them), one flag per edge; empty: none. Blocked
  /// edges carry the label of a motion that sees nobody.
  std::vector<std::uint8_t> blocked;
  /// The cameras the labels were computed with (each at least 1, at most kMaxLabelCameras).
  std::uint32_t cameras = 1;
  /// With several cameras, exposed rays per camera: camera c's for edge e at [e · cameras + c].
  std::vector<std::uint64_t> camera_exposed_rays;
  /// False for labels read from a format-1 file, which kept no sightings.
  bool sightings_known = true;
  std::vector<std::uint64_t> sighting_offsets{0};
  std::vector<std::uint32_t> sighting_words;

  std::size_t edgeCount() const noexcept { return segments.size(); }
  std::span<const RegionSeen> regionsSeen(std::size_t e) const noexcept {
    return {region_seen.data() + region_offsets[e], region_offsets[e + 1] - region_offsets[e]};
  }
  /// Edge e's sighting words (empty when unknown or when nothing is seen).
  std::span<const std::uint32_t> sightings(std::size_t e) const noexcept {
    if (!sightings_known) return {};
    return {sighting_words.data() + sighting_offsets[e],
            sighting_offsets[e + 1] - sighting_offsets[e]};
  }
  /// Camera c's exposed rays along edge e.
  std::uint64_t cameraExposedRays(std::size_t c, std::size_t e) const noexcept {
    return cameras == 1 ? exposed_rays[e] : camera_exposed_rays[e * cameras + c];
  }
  MotionMeasures measuresOf(std::size_t e, double length,
                            std::uint64_t bundle_rays) const noexcept {
    return measures(length, segments[e], violating[e], exposed_rays[e], bundle_rays);
  }

  /// Appends one edge's label (edges must be appended in order); `sightings`: its words. An
  /// edge that violates without sightings (labels made by hand) leaves the sightings unknown.
  void append(const MotionTally& tally, std::span<const RegionSeen> regions,
              std::span<const std::uint32_t> sightings = {});

  friend bool operator==(const EdgeLabels&, const EdgeLabels&) = default;
};

}  // namespace privmap::batch
