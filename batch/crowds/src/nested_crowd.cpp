#include "privmap/crowds/nested_crowd.hpp"

#include <algorithm>
#include <cassert>
#include <stdexcept>

namespace privmap::batch {

std::vector<std::uint8_t> edgesNearNewPeople(const EdgeEnvelopes& envelopes,
                                             const scenes::Scene& crowd,
                                             std::span<const scenes::Human> new_people) {
  double largest_radius = 0.0;
  for (const scenes::PrivacyRegion& r : crowd.regions)
    largest_radius = std::max(largest_radius, r.radius);
  const double range = crowd.camera.range, hiding_reach = range + 2.0 * largest_radius;
  struct Reach {
    Eigen::Vector3d head;
    double head_reach;
    Eigen::AlignedBox3d body;
  };
  std::vector<Reach> reaches;
  for (const scenes::Human& h : new_people)
    reaches.push_back({h.headCenter(), range + h.privacy_radius, personBox(h)});

  std::vector<std::uint8_t> near(envelopes.edge_camera.size(), 0);
  for (std::size_t e = 0; e < near.size(); ++e) {
    const Eigen::AlignedBox3d& camera = envelopes.edge_camera[e];
    for (const Reach& r : reaches)
      if (camera.squaredExteriorDistance(r.head) <= r.head_reach * r.head_reach ||
          camera.squaredExteriorDistance(r.body) <= hiding_reach * hiding_reach) {
        near[e] = 1;
        break;
      }
  }
  return near;
}

EdgeLabels spliceLabels(const EdgeLabels& fresh, const EdgeLabels& previous,
                        std::span<const std::uint8_t> take_fresh,
                        std::span<const std::uint32_t> region_map) {
  if (fresh.cameras != 1 || previous.cameras != 1)
    throw std::logic_error("nested crowd: crowds are labelled through the group's camera alone");
  EdgeLabels out;
  std::vector<RegionSeen> renumbered;
  std::vector<std::uint32_t> words;
  for (std::size_t e = 0; e < fresh.edgeCount(); ++e) {
    const EdgeLabels& from = take_fresh[e] ? fresh : previous;
    const MotionTally tally{from.segments[e], from.violating[e], from.exposed_rays[e]};
    if (take_fresh[e]) {
      out.append(tally, fresh.regionsSeen(e), fresh.sightings(e));
      continue;
    }
    renumbered.clear();
    for (const RegionSeen& r : previous.regionsSeen(e))
      renumbered.push_back({region_map[r.region], r.segments});
    assert(std::is_sorted(renumbered.begin(), renumbered.end(),
                          [](const auto& a, const auto& b) { return a.region < b.region; }));
    // One camera: a pair is its region. The map keeps the order of regions, so each run's
    // pairs stay ascending and the runs' order holds.
    words.assign(previous.sightings(e).begin(), previous.sightings(e).end());
    for (std::size_t i = 0; i + 1 < words.size(); i += 2 + words[i + 1])
      for (std::size_t p = i + 2; p < i + 2 + words[i + 1]; ++p) words[p] = region_map[words[p]];
    out.append(tally, renumbered, words);
  }
  return out;
}

std::vector<std::uint32_t> regionMap(std::span<const std::string> previous,
                                     std::span<const std::string> current) {
  std::vector<std::uint32_t> map;
  for (const std::string& name : previous) {
    const auto it = std::find(current.begin(), current.end(), name);
    if (it == current.end())
      throw std::logic_error("nested crowd: region '" + name + "' is not in the larger crowd");
    map.push_back(static_cast<std::uint32_t>(it - current.begin()));
  }
  return map;
}

}  // namespace privmap::batch
