#include "privmap/fronts/trade_offs.hpp"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <algorithm>

#include "privmap/foundation/stopwatch.hpp"
#include "privmap/foundation/thread_arena.hpp"
#include "privmap/fronts/bi_objective_search.hpp"
#include "privmap/fronts/hull_search.hpp"

namespace privmap::batch {

namespace {

struct Workspace {
  explicit Workspace(const roadmap::RoadmapGraph& graph)
      : bounds_search(graph), hull_search(graph), front_search(graph) {}
  GoalBoundsWorkspace bounds_search;
  HullWorkspace hull_search;
  BiObjectiveSearch front_search;
  GoalBounds bounds;
};

/// The full front's paths that are no hull vertex (the hull's own are its vertices).
std::vector<FrontPoint> offHull(const QueryProblem& p, std::vector<PathRecord> paths,
                                const QueryHull& hull) {
  std::vector<FrontPoint> out;
  for (PathRecord& path : paths) {
    FrontPoint point =
        measureFrontPoint(std::move(path), p.graph, p.edges, p.objectives, p.regions, p.query);
    const bool on_hull =
        std::any_of(hull.vertices.begin(), hull.vertices.end(),
                    [&](const FrontPoint& vertex) { return sameObjectives(vertex, point); });
    if (!on_hull) out.push_back(std::move(point));
  }
  return out;
}

/// The bounds, the hull and (with `full`) the front of one query.
QueryTradeOff answer(const roadmap::RoadmapGraph& graph, const EdgeMeasures& edges,
                     const EdgeObjectives& objectives, std::size_t regions, const SweepQuery& query,
                     bool full, Workspace& ws) {
  QueryTradeOff t;
  const auto t0 = Clock::now();
  computeGoalBounds(objectives, query, ws.bounds_search, ws.bounds);
  const QueryProblem p{graph, edges, objectives, regions, query, ws.bounds};
  t.hull = findHull(p, ws.hull_search);
  t.hull_seconds = secondsSince(t0);
  if (full && t.hull.solved) {
    const auto t1 = Clock::now();
    BiObjectiveSearch::Stats stats;
    t.unsupported = offHull(
        p, ws.front_search.search(p.objectives, p.query, p.bounds, t.hull.vertices, stats), t.hull);
    t.front_labels = stats.expanded;
    t.front_seconds = secondsSince(t1);
  }
  return t;
}

}  // namespace

std::vector<double> perSolvedQuery(const TradeOffResult& result,
                                   std::size_t (*count)(const QueryTradeOff&)) {
  std::vector<double> out;
  for (const QueryTradeOff& t : result.queries)
    if (t.hull.solved) out.push_back(static_cast<double>(count(t)));
  return out;
}

TradeOffResult computeTradeOffs(const roadmap::RoadmapGraph& graph, const EdgeMeasures& edges,
                                std::size_t regions, std::span<const SweepQuery> queries,
                                const TradeOffSettings& settings,
                                std::span<const std::uint8_t> blocked, const Progress& progress) {
  const auto start = Clock::now();
  const EdgeObjectives objectives(edges, blocked);
  TradeOffResult result;
  result.full = settings.full;
  result.queries.resize(queries.size());
  for (const SweepQuery& q : queries)
    result.ends_in_view.push_back(static_cast<std::uint8_t>(q.start.in_view + q.goal.in_view));

  tbb::enumerable_thread_specific<Workspace> workspaces([&] { return Workspace(graph); });
  progress.start("fronts", queries.size());
  runWithThreads(settings.threads, [&] {
    tbb::parallel_for(std::size_t{0}, queries.size(), [&](std::size_t q) {
      progress.throwIfCancelled();
      result.queries[q] =
          answer(graph, edges, objectives, regions, queries[q], settings.full, workspaces.local());
      progress.step();
    });
  });
  progress.finish();
  result.seconds = secondsSince(start);
  return result;
}

}  // namespace privmap::batch
