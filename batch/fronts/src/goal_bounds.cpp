#include "privmap/fronts/goal_bounds.hpp"

namespace privmap::batch {

namespace {

using Pair = roadmap::CostPair;

/// A query connection's objectives, (V, U) or (U, V).
Pair linkCost(const QueryConnection& c, bool unseen_first) noexcept {
  const double v = c.measures.violation, u = unseenLength(c);
  return unseen_first ? Pair{u, v} : Pair{v, u};
}

/// The start connection whose cost plus the search's cost from its vertex is least (the first
/// of equal ones); none when no connection reaches the goal.
std::optional<std::uint32_t> bestEntry(const SweepQuery& query, bool unseen_first,
                                       const GoalBoundsWorkspace& ws) {
  std::optional<std::uint32_t> best;
  Pair best_cost = roadmap::infiniteCost<Pair>();
  for (std::size_t i = 0; i < query.start.connections.size(); ++i) {
    const QueryConnection& c = query.start.connections[i];
    const Pair rest = ws.search.distance(c.vertex);
    if (!(rest < roadmap::infiniteCost<Pair>())) continue;
    const Pair total = linkCost(c, unseen_first) + rest;
    if (total < best_cost) {
      best = static_cast<std::uint32_t>(i);
      best_cost = total;
    }
  }
  return best;
}

/// One search back from the goal: the bound of its first objective at every vertex into
/// `first`, and the query's lexicographic end.
std::optional<PathRecord> searchBack(const EdgeObjectives& objectives, const SweepQuery& query,
                                     bool unseen_first, GoalBoundsWorkspace& ws,
                                     std::vector<double>& first, std::size_t& settled) {
  ws.links.clear();
  for (const QueryConnection& c : query.goal.connections)
    ws.links.push_back({c.vertex, linkCost(c, unseen_first)});
  const std::vector<double>& a = unseen_first ? objectives.unseen : objectives.violation;
  const std::vector<double>& b = unseen_first ? objectives.violation : objectives.unseen;
  settled += ws.search.searchAll([&](std::uint32_t e) { return Pair{a[e], b[e]}; }, ws.links);

  const std::size_t n = ws.search.graph().vertexCount();
  first.resize(n);
  for (std::size_t v = 0; v < n; ++v)
    first[v] = ws.search.distance(static_cast<std::uint32_t>(v)).first;

  const std::optional<std::uint32_t> entry = bestEntry(query, unseen_first, ws);
  if (!entry) return std::nullopt;
  PathRecord end;
  end.start_link = *entry;
  end.goal_link =
      ws.search.pathToSource(query.start.connections[*entry].vertex, end.vertices, end.edges);
  return end;
}

}  // namespace

void computeGoalBounds(const EdgeObjectives& objectives, const SweepQuery& query,
                       GoalBoundsWorkspace& workspace, GoalBounds& out) {
  out.settled = 0;
  out.careful = searchBack(objectives, query, false, workspace, out.violation, out.settled);
  out.agent = searchBack(objectives, query, true, workspace, out.unseen, out.settled);
}

}  // namespace privmap::batch
