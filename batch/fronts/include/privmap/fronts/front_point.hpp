#pragma once
// The two objectives behind every privacy weight, and one path of a query's trade-off.
//
// With V a path's violating (seen) length and U = L − V its unseen length, the paper's costs
// are, up to a positive factor, weighted sums of (V, U): eq. 1 (w > 1) is (w²·V + U)/w and eq. 2
// (w < −1) is (V + w²·U)/|w|. Every weight therefore prefers a path that is Pareto-optimal in
// (V, U), and the paths optimal for some weight are the extreme points of the lower-left convex
// hull of the (V, U) front (docs/fronts.md).

#include <cstdint>
#include <span>
#include <vector>

#include "privmap/roadmap/roadmap_graph.hpp"
#include "privmap/sweep/sweep.hpp"

namespace privmap::batch {

/// U = L − V of a motion, never below 0 (V = k·L/n may round a hair above L when k = n, and a
/// negative cost would break every search).
inline double unseenLength(double length, double violation) noexcept {
  return length > violation ? length - violation : 0.0;
}

/// The unseen length of a query connection.
inline double unseenLength(const QueryConnection& c) noexcept {
  return unseenLength(c.measures.length, c.measures.violation);
}

/// The two objectives per roadmap edge: violation V (from the labels) and unseen length
/// U = L − V, both +inf on a blocked edge (a crowd stands on it), so no search takes it.
struct EdgeObjectives {
  std::vector<double> violation, unseen;

  EdgeObjectives(const EdgeMeasures& edges, std::span<const std::uint8_t> blocked);
};

/// One path of a query's front: the sweep's record of it (links, vertices, edges, length,
/// violation, exposure, seen length per region; `cost` unused) and its unseen length.
struct FrontPoint {
  PathRecord path;
  double unseen = 0.0;  ///< U: Σ (L − V) over its connections and edges, in path order

  double violation() const noexcept { return path.violation; }
  double length() const noexcept { return path.length; }
};

/// A found path (links and edges set in `path`) measured as a front point: the sweep's metrics
/// (measureRecord) and U summed in the same order.
FrontPoint measureFrontPoint(PathRecord path, const roadmap::RoadmapGraph& graph,
                             const EdgeMeasures& edges, const EdgeObjectives& objectives,
                             std::size_t regions, const SweepQuery& query);

/// Whether two points have the same (V, U) up to rounding (relative 1e-12): the same trade-off,
/// whichever path realises it.
bool sameObjectives(const FrontPoint& a, const FrontPoint& b) noexcept;

}  // namespace privmap::batch
