#include "privmap/fronts/hull_search.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

namespace privmap::batch {

namespace {

/// The objectives' weights α·V + β·U, the smaller of the two being 1.
struct SumWeights {
  double violation = 1.0, unseen = 1.0;

  double of(double v, double u) const noexcept { return violation * v + unseen * u; }
};

/// The weights under which a and b (a.V < b.V, a.U > b.U) cost the same.
SumWeights tieWeights(const FrontPoint& a, const FrontPoint& b) noexcept {
  const double du = a.unseen - b.unseen, dv = b.violation() - a.violation();
  return du >= dv ? SumWeights{du / dv, 1.0} : SumWeights{1.0, dv / du};
}

/// Whether p costs less than a (and b, which costs the same) by more than rounding.
bool beatsSegment(const FrontPoint& p, const FrontPoint& a, const SumWeights& s) noexcept {
  const double gain =
      s.violation * (a.violation() - p.violation()) + s.unseen * (a.unseen - p.unseen);
  const double scale = s.of(a.violation() + p.violation(), a.unseen + p.unseen);
  return gain > 1e-12 * scale;
}

double linkCost(const SumWeights& s, const QueryConnection& c) noexcept {
  return s.of(c.measures.violation, unseenLength(c));
}

/// The path minimising the weighted sum, by A* on the bounds.
std::optional<FrontPoint> weightedSearch(const QueryProblem& p, const SumWeights& s,
                                         HullWorkspace& ws, QueryHull& hull) {
  ws.start.clear();
  ws.goal.clear();
  for (const QueryConnection& c : p.query.start.connections)
    ws.start.push_back({c.vertex, linkCost(s, c)});
  for (const QueryConnection& c : p.query.goal.connections)
    ws.goal.push_back({c.vertex, linkCost(s, c)});
  const std::vector<double>&v = p.objectives.violation, &u = p.objectives.unseen;
  const std::vector<double>&hv = p.bounds.violation, &hu = p.bounds.unseen;
  roadmap::PathResult found =
      ws.search.search([&](std::uint32_t e) { return s.of(v[e], u[e]); }, ws.start, ws.goal,
                       [&](std::uint32_t vertex) { return s.of(hv[vertex], hu[vertex]); });
  ++hull.searches;
  hull.settled += found.settled;
  if (!found.found) return std::nullopt;
  PathRecord path;
  path.start_link = found.start_link;
  path.goal_link = found.goal_link;
  path.vertices = std::move(found.vertices);
  path.edges = std::move(found.edges);
  return measureFrontPoint(std::move(path), p.graph, p.edges, p.objectives, p.regions, p.query);
}

/// The first edge of the current hull of `points` not yet confirmed, as point indices.
std::optional<std::pair<std::size_t, std::size_t>> openEdge(
    const std::vector<FrontPoint>& points,
    const std::vector<std::pair<std::size_t, std::size_t>>& confirmed) {
  const std::vector<std::size_t> chain = lowerHullOrder(points);
  for (std::size_t k = 0; k + 1 < chain.size(); ++k) {
    const std::pair edge{chain[k], chain[k + 1]};
    if (std::find(confirmed.begin(), confirmed.end(), edge) == confirmed.end()) return edge;
  }
  return std::nullopt;
}

/// The dichotomic scheme over the hull of the points found so far: each search either finds a
/// point beating an edge (kept; the hull is recomputed) or confirms the edge. Recomputing the
/// hull, rather than trusting the order of the ends, keeps it right when sums in another
/// order misjudged a tie (two paths whose U is equal but for rounding).
void refine(const QueryProblem& p, std::vector<FrontPoint>& points, HullWorkspace& ws,
            QueryHull& hull) {
  // Every search adds a distinct point or confirms an edge, so the loop ends; the cap only
  // guards against a pathological input (it is far above any hull seen).
  constexpr std::size_t kSearchLimit = 100000;
  std::vector<std::pair<std::size_t, std::size_t>> confirmed;
  while (hull.searches < kSearchLimit) {
    const auto edge = openEdge(points, confirmed);
    if (!edge) break;
    const FrontPoint &a = points[edge->first], &b = points[edge->second];
    const SumWeights s = tieWeights(a, b);
    std::optional<FrontPoint> mid = weightedSearch(p, s, ws, hull);
    const bool known = mid && std::any_of(points.begin(), points.end(), [&](const FrontPoint& q) {
                         return sameObjectives(q, *mid);
                       });
    if (mid && !known && beatsSegment(*mid, a, s))
      points.push_back(std::move(*mid));
    else
      confirmed.push_back(*edge);
  }
}

}  // namespace

QueryHull findHull(const QueryProblem& p, HullWorkspace& workspace) {
  QueryHull hull;
  if (!p.bounds.careful || !p.bounds.agent) return hull;
  const auto measure = [&](const PathRecord& end) {
    return measureFrontPoint(end, p.graph, p.edges, p.objectives, p.regions, p.query);
  };
  std::vector<FrontPoint> points{measure(*p.bounds.careful), measure(*p.bounds.agent)};
  refine(p, points, workspace, hull);
  setHullVertices(hull, std::move(points));
  return hull;
}

}  // namespace privmap::batch
