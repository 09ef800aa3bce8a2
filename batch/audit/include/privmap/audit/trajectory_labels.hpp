#pragma once
// Dense labels of a trajectory: every motion between consecutive waypoints is labelled as a
// roadmap edge is (EdgeLabeller: segments of at most the labeller's resolution, visibility at
// each segment's midpoint), so a trajectory that follows roadmap edges gets their labels. With
// several cameras a segment violates when any camera sees anyone, and each camera's own view
// is kept too.
//
// Positions along the trajectory are given in waypoint units: s = m + f is the point a
// fraction f (of its length) into motion m, from waypoint m to waypoint m + 1.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "privmap/audit/trajectory.hpp"
#include "privmap/labels/edge_labeller.hpp"

namespace privmap::batch {

/// A stretch of the trajectory during which one region is in view: [from, to] in waypoint
/// units, and in time when the trajectory is timed.
struct ViewInterval {
  double from = 0.0, to = 0.0;
  std::optional<double> from_time, to_time;
  double length = 0.0;  ///< joint-space length of the stretch
};

/// What the cameras saw of one region along the trajectory.
struct RegionExposure {
  double seen_length = 0.0;
  std::optional<double> seen_time;      ///< set for timed trajectories
  std::vector<ViewInterval> intervals;  ///< in trajectory order, disjoint
  /// The trajectory's (V, U) when only this region counts, summed per motion from its counts as
  /// the fronts sum a focused roadmap path's (V = k·L/n): what the per-person fit compares.
  double focus_violation = 0.0, focus_unseen = 0.0;
};

/// What one of the labeller's cameras saw on its own: the same numbers an audit with that
/// camera alone gives, bit for bit.
struct CameraExposure {
  double violation = 0.0;    ///< the length during which this camera sees some region
  std::vector<double> seen;  ///< per region, the length during which this camera sees it
};

/// Whether the trajectory is a valid motion of its group (bounds, obstacles, self-collision at
/// the roadmap's motion-check resolution). The camera's view is measured either way.
struct TrajectoryValidity {
  bool valid = true;
  /// The first invalid waypoint, or the first motion (from that waypoint) that collides.
  std::optional<std::size_t> invalid_waypoint, invalid_motion;
};

struct TrajectoryLabels {
  double length = 0.0;             ///< L: Σ over motions of the roadmap metric
  double violation = 0.0;          ///< V: Σ over motions of their violating length
  double unseen = 0.0;             ///< U: Σ over motions of L − V (summed as the fronts sum it)
  double exposure = 0.0;           ///< Σ exposure integral (rays model; 0 for the analytic one)
  std::optional<double> duration;  ///< last time − first time, for timed trajectories
  std::optional<double> violating_time;  ///< time during which some region is in view
  std::vector<RegionExposure> regions;   ///< per region of the labeller's kernel
  std::vector<CameraExposure> cameras;   ///< per camera of the labeller, in its order
  std::uint64_t segments = 0;            ///< midpoints evaluated
  double violationFraction() const noexcept { return length > 0.0 ? violation / length : 0.0; }
};

/// Labels the trajectory (at least 2 waypoints of the labeller's group; times empty or one per
/// waypoint). Serial: one trajectory is one thread's work.
TrajectoryLabels labelTrajectory(const EdgeLabeller& labeller, const Trajectory& trajectory);

/// Checks every waypoint and every motion of the trajectory at `resolution`.
TrajectoryValidity checkTrajectory(const roadmap::ConfigurationChecker& checker,
                                   const Trajectory& trajectory, double resolution);

}  // namespace privmap::batch
