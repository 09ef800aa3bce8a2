#include "privmap/audit/trajectory_labels.hpp"

#include <algorithm>

#include "privmap/fronts/front_point.hpp"
#include "privmap/kernels/embree_device.hpp"
#include "privmap/roadmap/motion_validation.hpp"

namespace privmap::batch {

namespace {

/// Extends region r's last view interval when this segment continues it, else opens one.
void addSeen(RegionExposure& region, double from, double to, double piece,
             std::optional<double> from_time, std::optional<double> to_time) {
  if (region.intervals.empty() || region.intervals.back().to != from)
    region.intervals.push_back({from, from, from_time, from_time, 0.0});
  ViewInterval& v = region.intervals.back();
  v.to = to;
  v.to_time = to_time;
  v.length += piece;
  region.seen_length += piece;
  if (from_time) *region.seen_time += *to_time - *from_time;
}

}  // namespace

TrajectoryLabels labelTrajectory(const EdgeLabeller& labeller, const Trajectory& trajectory) {
  const auto& wp = trajectory.waypoints;
  const bool timed = !trajectory.times.empty();
  TrajectoryLabels out;
  const std::size_t region_count = labeller.kernel().regions().size();
  out.regions.resize(region_count);
  out.cameras.resize(labeller.cameras().size(), {0.0, std::vector<double>(region_count, 0.0)});
  // Per motion: the segments each region is seen in, and the segments each camera sees anyone.
  std::vector<std::uint32_t> region_segments(region_count), camera_violating(out.cameras.size());
  if (timed) {
    out.duration = trajectory.times.back() - trajectory.times.front();
    out.violating_time = 0.0;
    for (RegionExposure& r : out.regions) r.seen_time = 0.0;
  }
  EdgeLabeller::Workspace ws = labeller.makeWorkspace();
  for (std::size_t m = 0; m + 1 < wp.size(); ++m) {
    const double length = roadmap::euclideanDistance(wp[m], wp[m + 1]);
    MotionTally tally;
    double t0 = 0.0, dt = 0.0;
    if (timed) {
      t0 = trajectory.times[m];
      dt = trajectory.times[m + 1] - t0;
    }
    const auto n = static_cast<double>(roadmap::motionSegments(length, labeller.resolution()));
    const auto time_at = [&](double f) -> std::optional<double> {
      if (!timed) return std::nullopt;
      return t0 + f * dt;
    };
    std::fill(region_segments.begin(), region_segments.end(), 0u);
    std::fill(camera_violating.begin(), camera_violating.end(), 0u);
    tally.segments = labeller.visitMidpoints(
        wp[m], wp[m + 1], length, ws, [&](std::uint32_t i, const SegmentSight& sight) {
          if (sight.seen.empty()) return;
          ++tally.violating;
          const double piece = length / n;
          // Summed as an audit with this camera alone sums them, so the numbers are its own.
          for (std::size_t c = 0; c < sight.visibility.size(); ++c) {
            if (sight.visibility[c].seen.empty()) continue;
            ++camera_violating[c];
            for (const std::uint32_t r : sight.visibility[c].seen) out.cameras[c].seen[r] += piece;
          }
          for (const std::uint32_t r : sight.seen) ++region_segments[r];
          for (const kernels::PoseVisibility& pose : sight.visibility)
            tally.exposed_rays += pose.rays_exposed;
          const double f0 = static_cast<double>(i) / n, f1 = static_cast<double>(i + 1) / n;
          for (const std::uint32_t r : sight.seen)
            addSeen(out.regions[r], static_cast<double>(m) + f0, static_cast<double>(m) + f1, piece,
                    time_at(f0), time_at(f1));
          if (timed) *out.violating_time += dt / n;
        });
    const MotionMeasures mm = measures(length, tally.segments, tally.violating, tally.exposed_rays,
                                       labeller.bundleRays());
    out.length += mm.length;
    out.violation += mm.violation;
    out.unseen += unseenLength(mm.length, mm.violation);
    out.exposure += mm.exposure;
    out.segments += tally.segments;
    for (std::size_t c = 0; c < out.cameras.size(); ++c)
      out.cameras[c].violation +=
          measures(length, tally.segments, camera_violating[c], 0, 0).violation;
    for (std::size_t r = 0; r < region_count; ++r) {
      const double v = measures(length, tally.segments, region_segments[r], 0, 0).violation;
      out.regions[r].focus_violation += v;
      out.regions[r].focus_unseen += unseenLength(mm.length, v);
    }
  }
  labeller.throwIfEmbreeError();
  return out;
}

TrajectoryValidity checkTrajectory(const roadmap::ConfigurationChecker& checker,
                                   const Trajectory& trajectory, double resolution) {
  TrajectoryValidity v;
  auto ws = checker.makeWorkspace();
  roadmap::MotionWorkspace motion(checker);
  const auto& wp = trajectory.waypoints;
  for (std::size_t i = 0; i < wp.size(); ++i) {
    if (!checker.isValid(wp[i], ws)) {
      v.invalid_waypoint = i;
      break;
    }
  }
  for (std::size_t m = 0; m + 1 < wp.size(); ++m) {
    if (v.invalid_waypoint && m + 1 > *v.invalid_waypoint) break;
    if (!roadmap::motionValid(checker, motion, wp[m], wp[m + 1], resolution)) {
      v.invalid_motion = m;
      break;
    }
  }
  v.valid = !v.invalid_waypoint && !v.invalid_motion;
  return v;
}

}  // namespace privmap::batch
