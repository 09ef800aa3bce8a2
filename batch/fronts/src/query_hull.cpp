#include "privmap/fronts/query_hull.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

namespace privmap::batch {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// The Pareto points of (V, U), V strictly ascending and U strictly descending.
std::vector<FrontPoint> nonDominated(std::vector<FrontPoint> points) {
  std::stable_sort(points.begin(), points.end(), [](const FrontPoint& a, const FrontPoint& b) {
    return a.violation() != b.violation() ? a.violation() < b.violation() : a.unseen < b.unseen;
  });
  std::vector<FrontPoint> kept;
  for (FrontPoint& p : points)
    if (kept.empty() || p.unseen < kept.back().unseen) kept.push_back(std::move(p));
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

void setHullVertices(QueryHull& hull, std::vector<FrontPoint> points) {
  std::vector<FrontPoint> chain;
  for (FrontPoint& p : nonDominated(std::move(points))) {
    while (chain.size() >= 2 && !strictlyBelow(chain[chain.size() - 2], chain.back(), p))
      chain.pop_back();
    chain.push_back(std::move(p));
  }
  hull.vertices = std::move(chain);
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
