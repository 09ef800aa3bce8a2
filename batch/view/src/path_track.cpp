#include "privmap/view/path_track.hpp"

#include "privmap/foundation/input_error.hpp"
#include "privmap/roadmap/motion_validation.hpp"
#include "privmap/roadmap/state_space.hpp"
#include "privmap/view/view_scene.hpp"

namespace privmap::view {

PathTrack trackPath(const batch::EdgeLabeller& labeller, const ViewPath& path) {
  const roadmap::ConfigurationChecker& checker = labeller.checker();
  const std::size_t dim = checker.group().dimension();
  if (path.waypoints.empty()) throw InputError("path " + path.id + ": no configurations");
  for (std::size_t i = 0; i < path.waypoints.size(); ++i)
    if (path.waypoints[i].size() != dim)
      throw InputError("path " + path.id + ": configuration " + std::to_string(i) + " has " +
                       std::to_string(path.waypoints[i].size()) + " values, group '" +
                       checker.group().name + "' has " + std::to_string(dim) + " joints");
  PathTrack t;
  t.id = path.id;
  t.query = path.query;
  t.weight = path.weight;
  t.links = checker.robot().tree().linkCount();
  const auto addKey = [&](std::span<const double> q, double time) {
    const std::vector<Eigen::Isometry3d> poses = linkPoses(checker, q);
    t.link_poses.insert(t.link_poses.end(), poses.begin(), poses.end());
    t.times.push_back(time);
  };
  addKey(path.waypoints.front(), 0.0);
  batch::EdgeLabeller::Workspace ws = labeller.makeWorkspace();
  std::vector<double> q(dim);
  for (std::size_t i = 0; i + 1 < path.waypoints.size(); ++i) {
    const std::vector<double>& a = path.waypoints[i];
    const std::vector<double>& b = path.waypoints[i + 1];
    const double length = roadmap::euclideanDistance(a, b);
    if (length == 0.0) continue;
    const double start = t.length;
    const std::uint32_t n = labeller.visitMidpoints(
        a, b, length, ws, [&](std::uint32_t, const batch::SegmentSight& sight) {
          t.seen.emplace_back(sight.seen.begin(), sight.seen.end());
        });
    const double step = length / n;
    for (std::uint32_t s = 1; s <= n; ++s) {
      roadmap::interpolate(a, b, static_cast<double>(s) / n, q);
      addKey(q, start + step * s);
      if (!t.seen[t.seen.size() - n + s - 1].empty()) t.violation += step;
    }
    t.length = start + length;
  }
  return t;
}

std::vector<std::vector<std::pair<double, double>>> seenIntervals(const PathTrack& track,
                                                                  std::size_t regions) {
  std::vector<std::vector<std::pair<double, double>>> intervals(regions);
  for (std::size_t s = 0; s < track.seen.size(); ++s)
    for (const std::uint32_t r : track.seen[s]) {
      auto& list = intervals.at(r);
      if (!list.empty() && list.back().second == track.times[s])
        list.back().second = track.times[s + 1];
      else
        list.emplace_back(track.times[s], track.times[s + 1]);
    }
  return intervals;
}

}  // namespace privmap::view
