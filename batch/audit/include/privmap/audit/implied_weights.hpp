#pragma once
// Which privacy weights a path is consistent with, on one query: the inverse of the hull.
//
// Every weight ranks a query's paths by λ·V + U, with λ = w² for w ≥ 1 and λ = 1/w² for
// w ≤ −1 (front_point.hpp). The best a roadmap path achieves at λ is g(λ) = min over the
// query's hull vertices of λ·V_k + U_k, a concave piecewise-linear function. A path with
// objectives (V, U) costs f(λ) = λ·V + U there; it is within a factor 1 + ε of the best at λ
// iff f(λ) ≤ (1 + ε)·g(λ). As f − (1 + ε)·g is convex, those λ form one interval, which maps
// to at most one interval of weights on each side of the axis. Weights are taken up to
// kMaxPrivacyWeight in magnitude, where every ranking has settled.
//
// A path may also beat every roadmap path (a planner's path need not follow the roadmap); it is
// then "optimal" wherever f ≤ g. Comparisons allow a relative rounding of 1e-9, so a roadmap
// path is optimal at the weights its hull vertex is optimal at.

#include <span>
#include <string_view>

#include "privmap/fronts/front_point.hpp"
#include "privmap/fronts/query_hull.hpp"

namespace privmap::batch {

/// What a path's weights say of its planner.
enum class AuditVerdict {
  preserving,  ///< within ε of the best only for weights w > 1
  agnostic,    ///< within ε of the best at |w| = 1 (the shortest path's trade-off)
  violating,   ///< within ε of the best only for weights w < −1: a double agent
  no_weight,   ///< within ε of the best for no weight of the family
};
std::string_view verdictName(AuditVerdict verdict) noexcept;  ///< "privacy-preserving", …

struct WeightFit {
  double epsilon = 0.0;
  /// |w| intervals (closed; empty when none) where the path costs at most the best roadmap
  /// path: w ≥ 1 and w ≤ −1 (in |w|).
  WeightInterval optimal_preserving, optimal_violating;
  /// The same, within a factor 1 + epsilon of the best.
  WeightInterval near_preserving, near_violating;
  /// The weight where the path's cost comes closest to the best (the one nearest |w| = 1 among
  /// ties), and its relative gap there: cost / best − 1 (negative: it beats every roadmap path).
  double best_weight = 1.0;
  double best_gap = 0.0;
  double agnostic_gap = 0.0;  ///< the gap at |w| = 1: its length over the shortest path's − 1
  AuditVerdict verdict = AuditVerdict::no_weight;
};

/// The fit of a path with violation V and unseen length U against a query's hull (vertices by
/// V ascending, as QueryHull holds them; at least one). Precondition: epsilon >= 0.
WeightFit fitWeights(std::span<const FrontPoint> hull, double violation, double unseen,
                     double epsilon);

}  // namespace privmap::batch
