#include "privmap/labels/label_focus.hpp"

#include <algorithm>
#include <stdexcept>

#include "privmap/foundation/input_error.hpp"

namespace privmap::batch {

namespace {

/// Camera c's index in the focus (its position among the chosen cameras), or -1.
std::int32_t focusCamera(const LabelFocus& focus, std::uint32_t c) {
  if (focus.cameras.empty()) return static_cast<std::int32_t>(c);
  const auto it = std::lower_bound(focus.cameras.begin(), focus.cameras.end(), c);
  return it != focus.cameras.end() && *it == c
             ? static_cast<std::int32_t>(it - focus.cameras.begin())
             : -1;
}

bool lexicographicLess(std::span<const std::uint32_t> a, std::span<const std::uint32_t> b) {
  return std::lexicographical_compare(a.begin(), a.end(), b.begin(), b.end());
}

}  // namespace

void checkFocus(const LabelFocus& focus, std::uint32_t cameras, std::size_t region_count) {
  for (std::size_t i = 0; i < focus.cameras.size(); ++i) {
    if (focus.cameras[i] >= cameras)
      throw std::invalid_argument("camera " + std::to_string(focus.cameras[i]) +
                                  " is not among the labels' " + std::to_string(cameras));
    if (i > 0 && focus.cameras[i] <= focus.cameras[i - 1])
      throw std::invalid_argument("the focus's cameras must be ascending and distinct");
  }
  if (!focus.regions.empty()) {
    if (focus.regions.size() != region_count)
      throw std::invalid_argument("the region mask has " + std::to_string(focus.regions.size()) +
                                  " flags for " + std::to_string(region_count) + " regions");
    if (std::none_of(focus.regions.begin(), focus.regions.end(), [](auto f) { return f != 0; }))
      throw std::invalid_argument("the focus chooses no region");
  }
}

MotionTally focusMotion(const MotionLabelView& motion, std::uint32_t cameras,
                        std::size_t region_count, const LabelFocus& focus,
                        std::vector<RegionSeen>& regions, std::vector<std::uint32_t>& sightings,
                        FocusScratch& s) {
  const auto chosen =
      static_cast<std::uint32_t>(focus.cameras.empty() ? cameras : focus.cameras.size());
  MotionTally out;
  out.segments = motion.tally.segments;
  const bool all_regions = focus.regions.empty();
  if (all_regions) {
    for (std::uint32_t c = 0; c < cameras; ++c)
      if (const std::int32_t k = focusCamera(focus, c); k >= 0) {
        const std::uint64_t rays =
            cameras == 1 ? motion.tally.exposed_rays : motion.tally.camera_exposed_rays[c];
        out.camera_exposed_rays[static_cast<std::size_t>(k)] = rays;
        out.exposed_rays += rays;
      }
  }

  // Each run's pairs through the focus, recoded for the chosen cameras (the order of pairs is
  // kept: region-major, and the chosen cameras keep their order).
  s.words.clear();
  s.starts.clear();
  forEachSighting(motion.sightings, [&](const SightingRun& run) {
    const auto start = static_cast<std::uint32_t>(s.words.size());
    s.words.push_back(run.segments);
    s.words.push_back(0);
    for (const std::uint32_t pair : run.pairs) {
      const std::uint32_t region = pair / cameras;
      const std::int32_t k = focusCamera(focus, pair % cameras);
      if (k < 0 || (!all_regions && !focus.regions[region])) continue;
      s.words.push_back(region * chosen + static_cast<std::uint32_t>(k));
      ++s.words[start + 1];
    }
    if (s.words[start + 1] == 0)
      s.words.resize(start);  // this run saw nothing the focus keeps
    else
      s.starts.push_back(start);
  });
  const auto pairsAt = [&](std::uint32_t start) {
    return std::span<const std::uint32_t>(s.words).subspan(start + 2, s.words[start + 1]);
  };
  std::sort(s.starts.begin(), s.starts.end(), [&](std::uint32_t a, std::uint32_t b) {
    return lexicographicLess(pairsAt(a), pairsAt(b));
  });

  s.region_segments.resize(region_count, 0);
  for (std::size_t i = 0; i < s.starts.size();) {
    // Runs the focus made equal merge into one.
    const auto pairs = pairsAt(s.starts[i]);
    std::uint32_t segments = 0;
    for (; i < s.starts.size() && std::ranges::equal(pairsAt(s.starts[i]), pairs); ++i)
      segments += s.words[s.starts[i]];
    sightings.push_back(segments);
    sightings.push_back(static_cast<std::uint32_t>(pairs.size()));
    sightings.insert(sightings.end(), pairs.begin(), pairs.end());
    out.violating += segments;
    for (std::size_t p = 0; p < pairs.size(); ++p) {
      const std::uint32_t region = pairs[p] / chosen;
      if (p > 0 && pairs[p - 1] / chosen == region) continue;  // a region once per run
      if (s.region_segments[region] == 0) s.touched.push_back(region);
      s.region_segments[region] += segments;
    }
  }
  std::sort(s.touched.begin(), s.touched.end());
  for (const std::uint32_t r : s.touched) {
    regions.push_back({r, s.region_segments[r]});
    s.region_segments[r] = 0;
  }
  s.touched.clear();
  return out;
}

EdgeLabels focusLabels(const EdgeLabels& labels, std::size_t region_count,
                       const LabelFocus& focus) {
  checkFocus(focus, labels.cameras, region_count);
  if (focus.whole()) return labels;
  if (!labels.sightings_known)
    throw std::invalid_argument(
        "these labels keep no sightings (label format 1): relabel to choose cameras or people");
  EdgeLabels out;
  out.cameras =
      static_cast<std::uint32_t>(focus.cameras.empty() ? labels.cameras : focus.cameras.size());
  out.blocked = labels.blocked;
  FocusScratch scratch;
  std::vector<RegionSeen> regions;
  std::vector<std::uint32_t> words;
  for (std::size_t e = 0; e < labels.edgeCount(); ++e) {
    MotionTally tally{labels.segments[e], labels.violating[e], labels.exposed_rays[e]};
    for (std::uint32_t c = 0; c < labels.cameras && labels.cameras > 1; ++c)
      tally.camera_exposed_rays[c] = labels.cameraExposedRays(c, e);
    regions.clear();
    words.clear();
    const MotionTally t = focusMotion({tally, labels.regionsSeen(e), labels.sightings(e)},
                                      labels.cameras, region_count, focus, regions, words, scratch);
    out.append(t, regions, words);
  }
  return out;
}

LabelFocus regionFocus(std::span<const std::string> names, std::span<const std::string> regions,
                       const std::string& field) {
  LabelFocus focus;
  focus.regions.assign(regions.size(), 0);
  for (const std::string& name : names) {
    const auto it = std::find(regions.begin(), regions.end(), name);
    if (it == regions.end()) {
      std::string known;
      for (const std::string& r : regions) known += (known.empty() ? "" : ", ") + r;
      throw InputError(field + ": unknown region '" + name + "' (the scene has: " + known + ")");
    }
    std::uint8_t& flag = focus.regions[static_cast<std::size_t>(it - regions.begin())];
    if (flag) throw InputError(field + ": '" + name + "' is named twice");
    flag = 1;
  }
  return focus;
}

}  // namespace privmap::batch
