#include "privmap/fronts/query_hull.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

namespace privmap::batch {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// The indices of the Pareto points of (V, U), V strictly ascending and U strictly descending
/// (of equal points the first).
std::vector<std::size_t> nonDominated(const std::vector<FrontPoint>& points) {
  std::vector<std::size_t> order(points.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t i, std::size_t j) {
    const FrontPoint &a = points[i], &b = points[j];
    return a.violation() != b.violation() ? a.violation() < b.violation() : a.unseen < b.unseen;
  });
  std::vector<std::size_t> kept;
  for (const std::size_t i : order)
    if (kept.empty() || points[i].unseen < points[kept.back()].unseen) kept.push_back(i);
  return kept;
}

/// Whether b lies strictly below the segment from a to c (a left turn a → b → c in (V, U)).
bool strictlyBelow(const FrontPoint& a, const FrontPoint& b, const FrontPoint& c) noexcept {
  const double cross = (b.violation() - a.violation()) * (c.unseen - a.unseen) -
                       (b.unseen - a.unseen) * (c.violation() - a.violation());
  return cross > 0.0;
}

/// |w| where vertices k and k+1 tie, on the preserving side (√λ_k) and the violating side
/// (1/√λ_k), from the differences themselves so that neither side is a reciprocal of the other.
double preservingBreak(const std::vector<FrontPoint>& v, std::size_t k) {
  return std::sqrt((v[k].unseen - v[k + 1].unseen) / (v[k + 1].violation() - v[k].violation()));
}
double violatingBreak(const std::vector<FrontPoint>& v, std::size_t k) {
  return std::sqrt((v[k + 1].violation() - v[k].violation()) / (v[k].unseen - v[k + 1].unseen));
}

void setIntervals(QueryHull& hull) {
  const std::vector<FrontPoint>& v = hull.vertices;
  const std::size_t n = v.size();
  // The agnostic vertex: the first k with λ_k ≤ 1, i.e. the shortest path, the less violating
  // of two equally short ones.
  std::size_t a = 0;
  while (a + 1 < n && v[a].unseen - v[a + 1].unseen > v[a + 1].violation() - v[a].violation()) ++a;
  hull.agnostic = a;
  hull.preserving.assign(n, WeightInterval{});
  hull.violating.assign(n, WeightInterval{});
  for (std::size_t j = 0; j <= a; ++j)
    hull.preserving[j] = {j == a ? 1.0 : preservingBreak(v, j),
                          j == 0 ? kInf : preservingBreak(v, j - 1)};
  for (std::size_t j = a; j < n; ++j)
    hull.violating[j] = {j == a ? 1.0 : violatingBreak(v, j - 1),
                         j + 1 == n ? kInf : violatingBreak(v, j)};
}

}  // namespace

std::vector<std::size_t> lowerHullOrder(const std::vector<FrontPoint>& points) {
  std::vector<std::size_t> chain;
  for (const std::size_t i : nonDominated(points)) {
    while (chain.size() >= 2 &&
           !strictlyBelow(points[chain[chain.size() - 2]], points[chain.back()], points[i]))
      chain.pop_back();
    chain.push_back(i);
  }
  return chain;
}

void setHullVertices(QueryHull& hull, std::vector<FrontPoint> points) {
  hull.vertices.clear();
  for (const std::size_t i : lowerHullOrder(points)) hull.vertices.push_back(std::move(points[i]));
  hull.solved = !hull.vertices.empty();
  if (hull.solved) setIntervals(hull);
}

std::size_t lookupWeight(const QueryHull& hull, double w) noexcept {
  assert(hull.solved && std::abs(w) >= 1.0);
  const double m = std::abs(w);
  std::size_t j = hull.agnostic;
  if (w > 0.0) {
    while (j > 0 && m > hull.preserving[j].to) --j;
  } else {
    while (j + 1 < hull.vertices.size() && m > hull.violating[j].to) ++j;
  }
  return j;
}

}  // namespace privmap::batch
