#include "privmap/planners/path_privacy.hpp"

#include "privmap/labels/edge_labels.hpp"
#include "privmap/roadmap/state_space.hpp"

namespace privmap::batch {

PathPrivacy measurePathPrivacy(std::span<const std::vector<double>> states,
                               const EdgeLabeller& labeller, std::size_t regions,
                               EdgeLabeller::Workspace& workspace) {
  PathPrivacy out;
  out.seen.assign(regions, 0.0);
  std::vector<RegionSeen> seen;
  for (std::size_t i = 1; i < states.size(); ++i) {
    const double length = roadmap::euclideanDistance(states[i - 1], states[i]);
    seen.clear();
    const MotionTally tally = labeller.label(states[i - 1], states[i], length, workspace, seen);
    const MotionMeasures m = measures(length, tally.segments, tally.violating, tally.exposed_rays,
                                      labeller.bundleRays());
    out.length += m.length;
    out.violation += m.violation;
    out.exposure += m.exposure;
    out.segments += tally.segments;
    for (const RegionSeen& r : seen)
      if (r.region < regions) out.seen[r.region] += seenLength(length, tally.segments, r);
  }
  return out;
}

}  // namespace privmap::batch
