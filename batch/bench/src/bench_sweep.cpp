#include "privmap/bench/bench_sweep.hpp"

#include <chrono>
#include <cmath>

#include "privmap/bench/ompl_privacy_baseline.hpp"
#include "privmap/foundation/stopwatch.hpp"
#include "privmap/labels/edge_labeller.hpp"
#include "privmap/labels/privacy_cost.hpp"
#include "privmap/roadmap/roadmap_builder.hpp"
#include "privmap/roadmap/sampling.hpp"
#include "privmap/scenes/data_dir.hpp"
#include "privmap/scenes/loaded_scene.hpp"
#include "privmap/scenes/occluders.hpp"
#include "privmap/scenes/scene_hash.hpp"
#include "privmap/sweep/sweep.hpp"

namespace privmap::batch {

namespace {

using nlohmann::json;

const std::vector<double>& kWeights = paperWeights();  // the paper's seven

/// Vertex-pair queries as both tools take them, drawn by seed.
std::vector<SweepQuery> vertexQueries(const roadmap::RoadmapGraph& graph, std::size_t count,
                                      const EdgeLabeller& labeller) {
  QueryOptions options;
  options.count = count;
  options.seed = 17;
  options.vertices = true;
  return makeQueries(graph, labeller, labeller.resolution(), options);
}

// The OMPL baseline against privmap over the vertex queries, for every weight of kWeights.
struct WeightComparison {
  json per_weight = json::array();
  double privmap_total = 0.0, baseline_total = 0.0, worst_difference = 0.0;
  bool costs_equal = true;
};

// Queries whose answers differ (found by one only, or costs apart by more than 1e-9 relative);
// raises `worst_difference` to the largest relative cost difference seen.
std::size_t costMismatches(const SweepResult& ours, const OmplBaselineWeight& b,
                           std::size_t queries, double& worst_difference) {
  std::size_t mismatches = 0;
  for (std::size_t q = 0; q < queries; ++q) {
    const PathRecord& r = ours.at(q, 0);
    if (r.solved != b.found[q]) {
      ++mismatches;
      continue;
    }
    if (!r.solved) continue;
    const double difference = std::abs(r.cost - b.cost[q]) / std::max(1e-300, std::abs(r.cost));
    worst_difference = std::max(worst_difference, difference);
    mismatches += difference > 1e-9;
  }
  return mismatches;
}

json weightJson(double w, double privmap_seconds, const OmplBaselineWeight& b,
                std::size_t mismatches) {
  const double baseline_seconds = b.weighting_seconds + b.loading_seconds + b.search_seconds;
  return {{"weight", w},
          {"privmap_seconds", privmap_seconds},
          {"baseline_seconds", baseline_seconds},
          {"baseline_weighting_seconds", b.weighting_seconds},
          {"baseline_loading_seconds", b.loading_seconds},
          {"baseline_search_seconds", b.search_seconds},
          {"baseline_motion_cost_calls", b.motion_cost_calls},
          {"ratio", baseline_seconds / privmap_seconds},
          {"cost_mismatches", mismatches}};
}

// privmap labels once, so each weight costs it a reweighting and searches; the baseline
// computes every edge's cost again through OMPL.
WeightComparison compareWeights(const roadmap::RoadmapGraph& g,
                                const roadmap::ConfigurationChecker& checker,
                                const EdgeLabeller& labeller, const EdgeMeasures& edges,
                                const std::vector<SweepQuery>& queries) {
  WeightComparison out;
  std::vector<OmplBaselineQuery> pairs;
  for (const auto& q : queries)
    pairs.push_back({q.start.connections[0].vertex, q.goal.connections[0].vertex});
  const std::size_t regions = labeller.kernel().regions().size();
  for (const double w : kWeights) {
    const auto t0 = Clock::now();
    const SweepResult ours = runSweep(g, edges, regions, queries, {&w, 1}, 1);
    const double privmap_seconds = secondsSince(t0);
    const auto baseline = runOmplPrivacyBaseline(g, checker, labeller, {&w, 1}, pairs);
    const OmplBaselineWeight& b = baseline.front();
    const std::size_t mismatches = costMismatches(ours, b, queries.size(), out.worst_difference);
    out.costs_equal = out.costs_equal && mismatches == 0;
    out.privmap_total += privmap_seconds;
    out.baseline_total += b.weighting_seconds + b.loading_seconds + b.search_seconds;
    out.per_weight.push_back(weightJson(w, privmap_seconds, b, mismatches));
  }
  return out;
}

// A whole sweep of random-configuration queries on `threads` threads, then on 1.
struct ThreadComparison {
  std::size_t queries = 0;
  double query_seconds = 0, search_seconds = 0;  // on `threads` threads
  double query_seconds_1 = 0, search_seconds_1 = 0;
  bool identical = false;
};

ThreadComparison compareThreads(const roadmap::RoadmapGraph& g, const EdgeLabeller& labeller,
                                const EdgeMeasures& edges, double resolution, bool quick,
                                std::size_t threads) {
  QueryOptions options;
  options.count = quick ? 20 : 100;
  options.seed = 1;
  const std::size_t regions = labeller.kernel().regions().size();
  auto whole = [&](std::size_t t, double& query_seconds, double& search_seconds) {
    options.threads = t;
    const auto t0 = Clock::now();
    const auto qs = makeQueries(g, labeller, resolution, options);
    query_seconds = secondsSince(t0);
    SweepResult r = runSweep(g, edges, regions, qs, kWeights, t);
    search_seconds = r.seconds;
    return r;
  };
  ThreadComparison c;
  c.queries = options.count;
  const SweepResult parallel = whole(threads, c.query_seconds, c.search_seconds);
  const SweepResult serial = whole(1, c.query_seconds_1, c.search_seconds_1);
  c.identical = parallel.records.size() == serial.records.size();
  for (std::size_t i = 0; c.identical && i < parallel.records.size(); ++i)
    c.identical = parallel.records[i].cost == serial.records[i].cost &&
                  parallel.records[i].vertices == serial.records[i].vertices;
  return c;
}

json threadsJson(const ThreadComparison& c, std::size_t threads) {
  return {{"queries", c.queries},
          {"weights", kWeights.size()},
          {"threads", threads},
          {"query_seconds", c.query_seconds},
          {"search_seconds", c.search_seconds},
          {"query_seconds_1_thread", c.query_seconds_1},
          {"search_seconds_1_thread", c.search_seconds_1},
          {"speedup_threads_over_1",
           (c.query_seconds_1 + c.search_seconds_1) / (c.query_seconds + c.search_seconds)},
          {"identical_results_threads_vs_1", c.identical}};
}

}  // namespace

json benchSweep(bool quick, std::size_t threads) {
  const scenes::LoadedScene scene =
      scenes::LoadedScene::load(scenes::dataDirectory() / "manipulation_3.yaml");
  const auto checker = scene.checker("arm_torso");
  roadmap::RoadmapSettings settings;
  settings.vertices = quick ? 300 : roadmap::defaultVertexCount("arm_torso");
  settings.threads = threads;
  const auto built =
      roadmap::buildRoadmap(checker, settings, scenes::validityHash(scene.scene, "arm_torso"));
  const auto& g = built.graph;
  const auto kernel = scenes::visibilityKernel(scene.scene, scene.device, {});
  const EdgeLabeller labeller(checker, kernel, settings.resolution);

  // privmap: label once, then every weight is a reweighting and searches.
  LabelStats label_stats;
  const EdgeLabels labels = labelRoadmap(g, labeller, 1, {}, &label_stats);
  const EdgeMeasures edges(g, labels, labeller.bundleRays());
  const auto queries = vertexQueries(g, quick ? 5 : 20, labeller);

  WeightComparison w = compareWeights(g, checker, labeller, edges, queries);
  const double weights = static_cast<double>(kWeights.size());
  const ThreadComparison t =
      compareThreads(g, labeller, edges, settings.resolution, quick, threads);

  return {{"scene", "manipulation_3.yaml"},
          {"group", "arm_torso"},
          {"vertices", g.vertexCount()},
          {"edges", g.edgeCount()},
          {"vertex_queries", queries.size()},
          {"labelling_once_seconds_1_thread", label_stats.seconds},
          {"per_weight", std::move(w.per_weight)},
          {"privmap_seconds_per_weight", w.privmap_total / weights},
          {"baseline_seconds_per_weight", w.baseline_total / weights},
          {"marginal_cost_ratio", w.baseline_total / w.privmap_total},
          {"costs_equal", w.costs_equal},
          {"largest_relative_cost_difference", w.worst_difference},
          {"sweep", threadsJson(t, threads)}};
}

}  // namespace privmap::batch
