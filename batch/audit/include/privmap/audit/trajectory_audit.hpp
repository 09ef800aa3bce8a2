#pragma once
// `privmap audit` as library calls: what the camera saw along trajectories and, with a
// labelled roadmap of the same scene and group, where each trajectory sits on its query's
// privacy trade-off (docs/audit.md).
//
// With a roadmap, a trajectory's first and last waypoints become a query, joined to the
// roadmap as a sweep joins its random ends (connectQueries), and the query's whole front is
// computed (hull and BOA*, trade_offs.hpp). The trajectory is measured with the labels' own
// cameras, camera model and resolution, so a trajectory along roadmap edges has its path's
// (V, U). Per person, the labels and the query are focused on that region alone and the
// query's hull computed again, so the audit can say whom a trajectory seems to seek.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "privmap/audit/implied_weights.hpp"
#include "privmap/audit/trajectory.hpp"
#include "privmap/audit/trajectory_labels.hpp"
#include "privmap/foundation/progress.hpp"
#include "privmap/labels/edge_labeller.hpp"
#include "privmap/labels/edge_labels.hpp"
#include "privmap/roadmap/roadmap_graph.hpp"

namespace privmap::batch {

struct AuditSettings {
  double epsilon = 0.05;    ///< "near optimal": within a factor 1 + epsilon (>= 0)
  std::size_t threads = 0;  ///< 0: all cores
};

/// A trajectory against the roadmap's paths for the same start and goal, when only one person
/// counts: the labels and the query focused on that region (label_focus.hpp), its hull, and
/// the trajectory's (V_r, U_r) placed on it.
struct PersonFit {
  double seen_length = 0.0;    ///< V_r (as the fronts sum it)
  double seen_fraction = 0.0;  ///< V_r / L
  WeightFit fit;
};

/// The person a trajectory seems to seek (docs/audit.md): among the people whose own fit is
/// privacy-violating with a best-fit weight w < −1 and whom the all-people fit does not explain
/// as well (it is not privacy-violating, or its gap is larger, or its weight weaker), the one of
/// the smallest gap, then the most negative best-fit weight, then the longest seen length, then
/// the first. Gaps within 1e-9 tie. None when nobody qualifies.
std::optional<std::size_t> suspectedTarget(const WeightFit& everyone,
                                           const std::vector<PersonFit>& people);

/// A trajectory against the roadmap's paths for the same start and goal.
struct RoadmapComparison {
  bool solved = false;  ///< both ends joined the roadmap and a roadmap path joins them
  std::size_t hull_vertices = 0, front_paths = 0;
  double agnostic_length = 0.0, agnostic_violation = 0.0;  ///< the shortest roadmap path
  double length_ratio = 0.0;  ///< the trajectory's length / agnostic_length
  /// The least violation of a roadmap path no longer than the trajectory, and the trajectory's
  /// violation above it (negative: it leaks less than any such roadmap path). Unset when every
  /// roadmap path is longer than the trajectory.
  std::optional<double> least_violation, excess_violation;
  WeightFit fit;  ///< meaningful when solved
  /// Per region (person), the fit when only that person counts (docs/audit.md): in region order
  /// when solved and the labels keep sightings (format 2), else empty.
  std::vector<PersonFit> people;
  /// The person the trajectory seems to seek (suspectedTarget), or none.
  std::optional<std::size_t> target;
};

struct TrajectoryAudit {
  std::string name;
  std::size_t waypoints = 0;
  TrajectoryValidity validity;
  TrajectoryLabels labels;
  std::optional<RoadmapComparison> roadmap;  ///< set when audited against a roadmap
};

/// Audits trajectories without a roadmap (labels and validity only), in parallel; the result
/// is in input order and the same for any thread count. Preconditions: each trajectory has at
/// least 2 waypoints of the labeller's group, and times empty or one per waypoint.
/// `motion_resolution`: the motion-check resolution of the validity check.
std::vector<TrajectoryAudit> auditTrajectories(const EdgeLabeller& labeller,
                                               double motion_resolution,
                                               const std::vector<Trajectory>& trajectories,
                                               const AuditSettings& settings,
                                               const Progress& progress = {});

/// A labelled roadmap to audit against: its graph, labels (of `labeller`'s cameras, camera
/// model and resolution) and motion-check resolution.
struct AuditRoadmap {
  const roadmap::RoadmapGraph& graph;
  const EdgeLabels& labels;
  double motion_resolution = 0.0;
};

/// The same, and each trajectory compared with the roadmap's paths for its start and goal: with
/// everyone counted and, when the labels keep sightings, with each person alone.
std::vector<TrajectoryAudit> auditTrajectories(const EdgeLabeller& labeller,
                                               const AuditRoadmap& roadmap,
                                               const std::vector<Trajectory>& trajectories,
                                               const AuditSettings& settings,
                                               const Progress& progress = {});

/// One line for logs: "NAME: 6 waypoints, length 10.252, violation fraction 0.8491" and, with a
/// roadmap, "; privacy-violating (optimal for w in [-1e+06, -2.41], within 5% of the best for w
/// in [-1e+06, -2.25]; best fit w = -2.41, 0.00% above the best there), length x2.000 the
/// shortest, 0.000 more violation than the least-violating roadmap path no longer than it" and,
/// with a suspected target, "; seems to target alice (w = -5.2 on alice alone)". `regions`
/// names the people (a target is named by index without them).
std::string describeAudit(const TrajectoryAudit& audit,
                          const std::vector<std::string>& regions = {});

}  // namespace privmap::batch
