#include "privmap/sweep/sweep.hpp"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <chrono>
#include <cmath>
#include <limits>

#include "privmap/foundation/thread_arena.hpp"
#include "privmap/labels/privacy_cost.hpp"
#include "privmap/roadmap/bidirectional_search.hpp"

namespace privmap::batch {

EdgeMeasures::EdgeMeasures(const roadmap::RoadmapGraph& graph, const EdgeLabels& l,
                           std::uint64_t bundle_rays)
    : length(graph.edgeCount()),
      violation(graph.edgeCount()),
      exposure(graph.edgeCount()),
      labels(&l) {
  for (std::size_t e = 0; e < graph.edgeCount(); ++e) {
    const MotionMeasures m = l.measuresOf(e, graph.length(e), bundle_rays);
    length[e] = m.length;
    violation[e] = m.violation;
    exposure[e] = m.exposure;
  }
}

double EdgeMeasures::cost(double w, std::size_t e) const noexcept {
  return targetedCost(w, others_weight, length[e], violation[e], others.empty() ? 0.0 : others[e]);
}

void EdgeMeasures::costs(double w, std::span<double> out) const noexcept {
  targetedCosts(w, others_weight, length, violation, others, out);
}

double EdgeMeasures::cost(double w, const MotionMeasures& c) const noexcept {
  return targetedCost(w, others_weight, c.length, c.violation, c.others);
}

double SweepResult::lengthRatio(std::size_t query, std::size_t weight) const noexcept {
  const PathRecord& r = at(query, weight);
  const PathRecord& a = agnostic[query];
  if (!r.solved || !a.solved || !(a.length > 0.0))
    return r.solved && a.solved ? 1.0 : std::numeric_limits<double>::quiet_NaN();
  return r.length / a.length;
}

namespace {

using Clock = std::chrono::steady_clock;

void addConnection(PathRecord& r, const QueryConnection& c) {
  r.length += c.measures.length;
  r.violation += c.measures.violation;
  r.others += c.measures.others;
  r.exposure += c.measures.exposure;
  for (const RegionSeen& s : c.regions_seen)
    r.seen[s.region] += seenLength(c.measures.length, c.segments, s);
}

/// One search and the metrics of its path.
PathRecord answer(roadmap::BidirectionalSearch& search, const roadmap::RoadmapGraph& graph,
                  const EdgeMeasures& edges, std::size_t regions, const SweepQuery& query,
                  double weight, std::span<const double> costs,
                  std::vector<roadmap::SearchLink>& start, std::vector<roadmap::SearchLink>& goal) {
  queryLinks(query, weight, edges, start, goal);

  // Steered by the straight-line bound: every weight's cost is at least L/|w|
  // (privacy_cost.hpp). Ends given as bare links, without configurations, go unsteered.
  const roadmap::StraightLineBound bound{query.start.q, query.goal.q,
                                         costPerLengthBound(weight, edges.others_weight)};
  const bool steered =
      query.start.q.size() == graph.dimension() && query.goal.q.size() == graph.dimension();
  const auto t0 = Clock::now();
  roadmap::PathResult path = search.search(costs, start, goal, steered ? &bound : nullptr);
  PathRecord r;
  r.search_seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  r.settled = path.settled;
  r.seen.assign(regions, 0.0);
  if (!path.found) return r;
  r.solved = true;
  r.cost = path.cost;
  r.vertices = std::move(path.vertices);
  r.edges = std::move(path.edges);
  r.start_link = path.start_link;
  r.goal_link = path.goal_link;
  measureRecord(r, graph, edges, regions, query);
  return r;
}

}  // namespace

void queryLinks(const SweepQuery& query, double weight, const EdgeMeasures& edges,
                std::vector<roadmap::SearchLink>& start, std::vector<roadmap::SearchLink>& goal) {
  const auto links = [&](const QueryEnd& end, std::vector<roadmap::SearchLink>& out) {
    out.clear();
    for (const QueryConnection& c : end.connections)
      out.push_back({c.vertex, edges.cost(weight, c.measures)});
  };
  links(query.start, start);
  links(query.goal, goal);
}

void measureRecord(PathRecord& r, const roadmap::RoadmapGraph& graph, const EdgeMeasures& edges,
                   std::size_t regions, const SweepQuery& query) {
  r.length = r.violation = r.others = r.exposure = 0.0;
  r.seen.assign(regions, 0.0);
  addConnection(r, query.start.connections[r.start_link]);
  for (const std::uint32_t e : r.edges) {
    r.length += edges.length[e];
    r.violation += edges.violation[e];
    if (!edges.others.empty()) r.others += edges.others[e];
    r.exposure += edges.exposure[e];
    const std::uint32_t segments = edges.labels->segments[e];
    for (const RegionSeen& s : edges.labels->regionsSeen(e))
      r.seen[s.region] += seenLength(graph.length(e), segments, s);
  }
  addConnection(r, query.goal.connections[r.goal_link]);
}

double weightedPathCost(double weight, const PathRecord& path, const EdgeMeasures& edges,
                        const SweepQuery& query) {
  double cost = edges.cost(weight, query.start.connections[path.start_link].measures);
  for (const std::uint32_t e : path.edges) cost += edges.cost(weight, e);
  return cost + edges.cost(weight, query.goal.connections[path.goal_link].measures);
}

PathMeasure measurePath(const PathRecord& path, const EdgeMeasures& edges,
                        const SweepQuery& query) {
  PathMeasure m;
  if (!path.solved) return m;
  for (const QueryConnection* c :
       {&query.start.connections[path.start_link], &query.goal.connections[path.goal_link]}) {
    m.length += c->measures.length;
    m.violation += c->measures.violation;
    m.exposure += c->measures.exposure;
  }
  for (const std::uint32_t e : path.edges) {
    m.length += edges.length[e];
    m.violation += edges.violation[e];
    m.exposure += edges.exposure[e];
  }
  return m;
}

SweepResult runSweep(const roadmap::RoadmapGraph& graph, const EdgeMeasures& edges,
                     std::size_t regions, std::span<const SweepQuery> queries,
                     std::span<const double> weights, std::size_t threads,
                     std::span<const std::uint8_t> blocked) {
  const auto start_time = Clock::now();
  SweepResult result;
  result.weights.assign(weights.begin(), weights.end());
  result.queries = queries.size();

  // The agnostic weight is the reference of the paired length ratio: searched once more
  // only when the sweep does not include it.
  std::vector<double> passes(weights.begin(), weights.end());
  std::size_t agnostic = passes.size();
  for (std::size_t w = 0; w < passes.size(); ++w)
    if (std::abs(passes[w]) == 1.0) agnostic = std::min(agnostic, w);
  if (agnostic == passes.size()) passes.push_back(1.0);

  std::vector<std::vector<double>> costs(passes.size(), std::vector<double>(graph.edgeCount()));
  for (std::size_t w = 0; w < passes.size(); ++w) {
    edges.costs(passes[w], costs[w]);
    // The search never takes an edge of infinite cost.
    for (std::size_t e = 0; e < blocked.size(); ++e)
      if (blocked[e]) costs[w][e] = std::numeric_limits<double>::infinity();
  }

  struct Scratch {
    roadmap::BidirectionalSearch search;
    std::vector<roadmap::SearchLink> start, goal;
  };
  tbb::enumerable_thread_specific<Scratch> scratch([&] {
    return Scratch{roadmap::BidirectionalSearch(graph), {}, {}};
  });
  std::vector<PathRecord> all(queries.size() * passes.size());
  runWithThreads(threads, [&] {
    tbb::parallel_for(std::size_t{0}, all.size(), [&](std::size_t i) {
      const std::size_t q = i / passes.size(), w = i % passes.size();
      Scratch& s = scratch.local();
      all[i] =
          answer(s.search, graph, edges, regions, queries[q], passes[w], costs[w], s.start, s.goal);
    });
  });

  result.records.reserve(queries.size() * weights.size());
  result.agnostic.reserve(queries.size());
  for (std::size_t q = 0; q < queries.size(); ++q) {
    result.ends_in_view.push_back(
        static_cast<std::uint8_t>(queries[q].start.in_view + queries[q].goal.in_view));
    for (std::size_t w = 0; w < weights.size(); ++w)
      result.records.push_back(all[q * passes.size() + w]);
    result.agnostic.push_back(all[q * passes.size() + agnostic]);
  }
  result.seconds = std::chrono::duration<double>(Clock::now() - start_time).count();
  return result;
}

}  // namespace privmap::batch
