#include "privmap/bench/bench_search.hpp"

#include <cmath>

#include "bench_cases.hpp"
#include "privmap/foundation/stopwatch.hpp"
#include "privmap/labels/edge_labeller.hpp"
#include "privmap/labels/label_stage.hpp"
#include "privmap/labels/privacy_cost.hpp"
#include "privmap/roadmap/bidirectional_search.hpp"
#include "privmap/roadmap/graph_search.hpp"
#include "privmap/roadmap/roadmap_builder.hpp"
#include "privmap/scenes/data_dir.hpp"
#include "privmap/scenes/loaded_scene.hpp"
#include "privmap/scenes/occluders.hpp"
#include "privmap/scenes/scene_hash.hpp"
#include "privmap/sweep/sweep.hpp"

namespace privmap::batch {

namespace {

using nlohmann::json;

const std::vector<std::size_t> kDefaultVertices{4000, 16000};

/// One search kind's answers at one weight: found, cost and path per query, and its work.
struct Answers {
  std::vector<roadmap::PathResult> paths;
  double seconds = 0.0;
  std::size_t settled = 0;
};

template <class Search>
Answers answerAll(Search& search, std::span<const SweepQuery> queries, double weight,
                  const EdgeMeasures& edges, std::span<const double> costs) {
  Answers out;
  std::vector<roadmap::SearchLink> start, goal;
  const auto t = Clock::now();
  for (const SweepQuery& query : queries) {
    queryLinks(query, weight, edges, start, goal);
    if constexpr (std::is_same_v<Search, roadmap::BidirectionalSearch>) {
      const roadmap::StraightLineBound bound{query.start.q, query.goal.q, 1.0 / std::abs(weight)};
      out.paths.push_back(search.search(costs, start, goal, &bound));
    } else {
      out.paths.push_back(search.search(costs, start, goal));
    }
    out.settled += out.paths.back().settled;
  }
  out.seconds = secondsSince(t);
  return out;
}

json benchCase(const BenchCase& c, std::size_t vertices, std::size_t query_count,
               std::size_t threads) {
  const scenes::LoadedScene scene = scenes::LoadedScene::load(scenes::dataDirectory() / c.scene);
  const auto checker = scene.checker(c.group);
  roadmap::RoadmapSettings settings;
  settings.vertices = vertices;
  settings.threads = threads;
  const auto built =
      roadmap::buildRoadmap(checker, settings, scenes::validityHash(scene.scene, c.group));
  const roadmap::RoadmapGraph& graph = built.graph;
  const auto kernel = scenes::visibilityKernel(scene.scene, scene.device, {});
  const EdgeLabeller labeller(checker, kernel, settings.resolution);
  const EdgeLabels labels = labelRoadmap(graph, labeller, threads);
  const EdgeMeasures edges(graph, labels, labeller.bundleRays());
  QueryOptions options;
  options.count = query_count;
  options.threads = threads;
  const std::vector<SweepQuery> queries =
      makeQueries(graph, labeller, settings.resolution, options);

  roadmap::ShortestPathSearch dijkstra(graph);
  roadmap::BidirectionalSearch bidirectional(graph);
  std::vector<double> costs(graph.edgeCount());
  json per_weight = json::array();
  double dijkstra_total = 0.0, bidirectional_total = 0.0;
  std::size_t other_paths = 0;
  bool identical = true;
  for (const double w : paperWeights()) {
    privacyCosts(w, edges.length, edges.violation, costs);
    const Answers d = answerAll(dijkstra, queries, w, edges, costs);
    const Answers b = answerAll(bidirectional, queries, w, edges, costs);
    std::size_t differ = 0;
    for (std::size_t q = 0; q < queries.size(); ++q) {
      const roadmap::PathResult &x = d.paths[q], &y = b.paths[q];
      identical = identical && x.found == y.found && (!x.found || x.cost == y.cost);
      differ += x.found && y.found && x.vertices != y.vertices;
    }
    other_paths += differ;
    dijkstra_total += d.seconds;
    bidirectional_total += b.seconds;
    per_weight.push_back({{"weight", w},
                          {"dijkstra_seconds", d.seconds},
                          {"bidirectional_seconds", b.seconds},
                          {"speedup", d.seconds / b.seconds},
                          {"dijkstra_settled_per_query", d.settled / queries.size()},
                          {"bidirectional_settled_per_query", b.settled / queries.size()},
                          {"other_paths", differ}});
  }
  return {{"scene", c.scene},
          {"group", c.group},
          {"vertices", graph.vertexCount()},
          {"edges", graph.edgeCount()},
          {"queries", queries.size()},
          {"per_weight", std::move(per_weight)},
          {"dijkstra_seconds", dijkstra_total},
          {"bidirectional_seconds", bidirectional_total},
          {"speedup", dijkstra_total / bidirectional_total},
          {"costs_identical", identical},
          {"other_paths", other_paths}};
}

}  // namespace

json benchSearch(const BenchOptions& options) {
  std::vector<std::size_t> vertices = options.vertices;
  if (vertices.empty()) vertices = options.quick ? std::vector<std::size_t>{300} : kDefaultVertices;
  json cases = json::array();
  for (const BenchCase& c : kGroupCases)
    for (const std::size_t n : vertices)
      cases.push_back(benchCase(c, n, options.quick ? 20 : 100, options.threads));
  return {{"cases", std::move(cases)}};
}

}  // namespace privmap::batch
