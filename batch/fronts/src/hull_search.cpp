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

/// Whether p improves on the segment ab by more than rounding: then it is a new hull vertex
/// strictly between them.
bool belowSegment(const FrontPoint& p, const FrontPoint& a, const FrontPoint& b,
                  const SumWeights& s) noexcept {
  if (!(p.violation() > a.violation() && p.violation() < b.violation() && p.unseen < a.unseen &&
        p.unseen > b.unseen))
    return false;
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

/// Appends the hull vertices strictly between a and b, by V ascending.
void refine(const QueryProblem& p, const FrontPoint& a, const FrontPoint& b, HullWorkspace& ws,
            QueryHull& hull, std::vector<FrontPoint>& out) {
  const SumWeights s = tieWeights(a, b);
  std::optional<FrontPoint> mid = weightedSearch(p, s, ws, hull);
  if (!mid || !belowSegment(*mid, a, b, s)) return;
  refine(p, a, *mid, ws, hull, out);
  out.push_back(*mid);
  refine(p, *mid, b, ws, hull, out);
}

}  // namespace

QueryHull findHull(const QueryProblem& p, HullWorkspace& workspace) {
  QueryHull hull;
  if (!p.bounds.careful || !p.bounds.agent) return hull;
  const auto measure = [&](const PathRecord& end) {
    return measureFrontPoint(end, p.graph, p.edges, p.objectives, p.regions, p.query);
  };
  const FrontPoint careful = measure(*p.bounds.careful);
  FrontPoint agent = measure(*p.bounds.agent);
  std::vector<FrontPoint> points{careful};
  if (agent.violation() > careful.violation() && agent.unseen < careful.unseen) {
    refine(p, careful, agent, workspace, hull, points);
    points.push_back(std::move(agent));
  }
  setHullVertices(hull, std::move(points));
  return hull;
}

}  // namespace privmap::batch
