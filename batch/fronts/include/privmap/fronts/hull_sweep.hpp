#pragma once
// A weight sweep answered from the hulls alone: every (query, weight) by a lookup, no search.
//
// Each answer is the hull vertex optimal at the weight, measured as the sweep measures paths
// and costed as the search costs them, so the rows equal runSweep's wherever the search finds
// the same path; they can differ only where two paths tie at the weight, which happens at a
// breakpoint (the lookup then takes the vertex nearer the agnostic weight; the search, the
// path its heap order meets first).

#include <cstddef>
#include <span>
#include <vector>

#include "privmap/fronts/query_hull.hpp"

namespace privmap::batch {

struct HullSweep {
  SweepResult result;              ///< as runSweep's, with no search time
  std::size_t at_breakpoints = 0;  ///< (query, weight) pairs whose |w| is a hull breakpoint
};

/// `hulls[q]` is the hull of `queries[q]`; weights valid (|w| ≥ 1); `regions` as runSweep's.
HullSweep sweepFromHulls(std::span<const QueryHull> hulls, std::span<const SweepQuery> queries,
                         const EdgeMeasures& edges, std::size_t regions,
                         std::span<const double> weights);

}  // namespace privmap::batch
