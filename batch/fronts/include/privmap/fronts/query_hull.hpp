#pragma once
// A query's hull: the paths optimal for some privacy weight, and where each one is optimal.
//
// The vertices are the extreme points of the lower-left convex hull of the query's (V, U)
// front, by V ascending: the careful end (optimal as w → +∞) first, the double agent's end
// (optimal as w → −∞) last. Between vertices k and k+1 the weighted sums λ·V + U tie at
// λ_k = (U_k − U_{k+1}) / (V_{k+1} − V_k), decreasing in k. A weight w > 1 minimises
// λ = w², a weight w < −1 minimises λ = 1/w², |w| = 1 minimises L (λ = 1); so each vertex is
// optimal on one interval of w on each side of the axis, possibly empty.
//
// Ties, deterministically: a weight exactly at a breakpoint gets the vertex nearer the
// agnostic weight (in |w|, the intervals are (from, to], the agnostic vertex's [1, to]); at
// |w| = 1 two vertices of equal length tie and the one with less violation wins. Several
// paths with the same (V, U) are one vertex, realised by the path the search found first.

#include <cstddef>
#include <vector>

#include "privmap/fronts/front_point.hpp"

namespace privmap::batch {

/// Where a hull vertex is optimal on one side of the axis, in |w|: (from, to], or [1, to]
/// for the agnostic vertex; `to` may be +inf. Empty when the vertex is never optimal there.
struct WeightInterval {
  double from = 0.0, to = -1.0;
  bool empty() const noexcept { return !(from <= to); }
};

struct QueryHull {
  bool solved = false;
  std::vector<FrontPoint> vertices;        ///< V ascending (U descending)
  std::vector<WeightInterval> preserving;  ///< per vertex: w ≥ 1
  std::vector<WeightInterval> violating;   ///< per vertex: w ≤ −1, in |w|
  std::size_t agnostic = 0;                ///< the vertex optimal at |w| = 1
  std::size_t searches = 0;  ///< weighted-sum searches it took (after the two of the bounds)
  std::size_t settled = 0;   ///< vertices they settled (work, for reports)

  const FrontPoint& agnosticPoint() const { return vertices[agnostic]; }
};

/// The indices of the extreme points of the lower-left convex hull of `points` (any order), by
/// V ascending: dominated points, repeats (all but the first) and points on or above a hull
/// edge are left out.
std::vector<std::size_t> lowerHullOrder(const std::vector<FrontPoint>& points);

/// Keeps the extreme points of the lower-left convex hull of `points` (any order): drops
/// dominated points, repeats and points on or above a hull edge, and sorts by V. Then sets the
/// hull's intervals, agnostic vertex and solved flag (false when `points` is empty).
void setHullVertices(QueryHull& hull, std::vector<FrontPoint> points);

/// The index of the vertex optimal at weight w (|w| ≥ 1), by the intervals and their tie rule.
/// Precondition: hull.solved.
std::size_t lookupWeight(const QueryHull& hull, double w) noexcept;

}  // namespace privmap::batch
