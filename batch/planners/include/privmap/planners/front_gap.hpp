#pragma once
// How far a planner's path is from the roadmap's privacy front for the same query.
//
// The roadmap's hull of a query (query_hull.hpp) has vertices (V_k, U_k), V ascending, with
// lengths L_k = V_k + U_k; L falls from the careful end (k = 0) to the agnostic vertex (the
// roadmap's shortest path) and rises after it. Read as a polyline — each hull edge a convex
// combination of its two paths — the least violation the hull reaches within a length ℓ is
//   V*(ℓ) = V_0                                        if ℓ ≥ L_0,
//           V_k + t·(V_{k+1} − V_k), t = (L_k − ℓ)/(L_k − L_{k+1})
//                                                      on the edge k → k+1 (k < agnostic)
//                                                      with L_k > ℓ ≥ L_{k+1},
//           V_agnostic                                 if ℓ < L_agnostic (no roadmap path is
//                                                      that short: the shortest one's V).
// The front gap of a path of length L and violation V is V − V*(L): 0 on the roadmap's
// front, > 0 when the path sees more than the roadmap needs at its length, < 0 when the
// planner found a path that beats the roadmap's front (it is not bound to the roadmap's
// edges). In units of length (the roadmap metric), in the labels' camera model.

#include "privmap/fronts/query_hull.hpp"

namespace privmap::batch {

/// V*(length) as above. Precondition: hull.solved.
double leastHullViolation(const QueryHull& hull, double length) noexcept;

/// violation − leastHullViolation(hull, length); NaN when the hull is unsolved.
double frontGap(const QueryHull& hull, double length, double violation) noexcept;

}  // namespace privmap::batch
