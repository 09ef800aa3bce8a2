#pragma once
// A path as a viewer plays it: the robot's link poses along the path and who the camera sees
// when. The path is cut into segments exactly as edges are labelled (each straight piece of
// length L into ceil(L / resolution) equal segments, visibility at each segment's midpoint,
// by the same EdgeLabeller), so the violating length a track shows is the labels' V.
//
// Time is arc length: a track takes one second per unit of joint-space distance (radians or
// metres), so its duration is the path's length.

#include <Eigen/Geometry>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "privmap/labels/edge_labeller.hpp"

namespace privmap::view {

/// A path to show: configurations of the group in order (start, roadmap vertices, goal).
struct ViewPath {
  std::string id;  ///< what the viewer and the glTF animation call it: "query 3, w = -5"
  std::size_t query = 0;
  double weight = 1.0;
  std::vector<std::vector<double>> waypoints;
};

struct PathTrack {
  std::string id;
  std::size_t query = 0;
  double weight = 1.0;
  std::size_t links = 0;
  /// Key times (arc length along the path): 0, the end of every segment.
  std::vector<double> times;
  /// World pose of every link at every key, key-major: link_poses[k · links + l].
  std::vector<Eigen::Isometry3d> link_poses;
  /// Per segment (key k to k + 1): the regions the camera sees at its midpoint, ascending.
  std::vector<std::vector<std::uint32_t>> seen;
  double length = 0.0;     ///< Σ segment lengths
  double violation = 0.0;  ///< Σ lengths of segments whose midpoint sees some region

  double duration() const noexcept { return times.empty() ? 0.0 : times.back(); }
  double violationFraction() const noexcept { return length > 0.0 ? violation / length : 0.0; }
  const Eigen::Isometry3d& pose(std::size_t key, std::size_t link) const {
    return link_poses[key * links + link];
  }
};

/// Samples `path` with the labeller's group, camera and resolution. Throws InputError when a
/// waypoint has the wrong number of values or the path has fewer than one waypoint.
PathTrack trackPath(const batch::EdgeLabeller& labeller, const ViewPath& path);

/// Per region, the time intervals [begin, end) during which the camera sees it (adjacent
/// segments merged): "who is in view when".
std::vector<std::vector<std::pair<double, double>>> seenIntervals(const PathTrack& track,
                                                                  std::size_t regions);

}  // namespace privmap::view
