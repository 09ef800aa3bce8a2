#include "privmap/fronts/hull_sweep.hpp"

#include <cmath>

namespace privmap::batch {

namespace {

/// The hull's answer at w, with the cost the search would report for that path.
PathRecord lookupRecord(const QueryHull& hull, const SweepQuery& query, const EdgeMeasures& edges,
                        std::size_t regions, double w) {
  if (!hull.solved) {
    PathRecord unsolved;
    unsolved.seen.assign(regions, 0.0);
    return unsolved;
  }
  PathRecord r = hull.vertices[lookupWeight(hull, w)].path;
  r.cost = weightedPathCost(w, r, edges, query);
  return r;
}

/// Whether |w| is where two of the hull's vertices tie on w's side.
bool atBreakpoint(const QueryHull& hull, double w) noexcept {
  const std::vector<WeightInterval>& side = w > 0.0 ? hull.preserving : hull.violating;
  for (const WeightInterval& interval : side)
    if (!interval.empty() && std::isfinite(interval.to) && std::abs(w) == interval.to) return true;
  return false;
}

}  // namespace

HullSweep sweepFromHulls(std::span<const QueryHull> hulls, std::span<const SweepQuery> queries,
                         const EdgeMeasures& edges, std::size_t regions,
                         std::span<const double> weights) {
  HullSweep out;
  SweepResult& r = out.result;
  r.weights.assign(weights.begin(), weights.end());
  r.queries = queries.size();
  for (std::size_t q = 0; q < queries.size(); ++q) {
    r.ends_in_view.push_back(
        static_cast<std::uint8_t>(queries[q].start.in_view + queries[q].goal.in_view));
    for (const double w : weights) {
      r.records.push_back(lookupRecord(hulls[q], queries[q], edges, regions, w));
      out.at_breakpoints += hulls[q].solved && atBreakpoint(hulls[q], w);
    }
    r.agnostic.push_back(lookupRecord(hulls[q], queries[q], edges, regions, 1.0));
  }
  return out;
}

}  // namespace privmap::batch
