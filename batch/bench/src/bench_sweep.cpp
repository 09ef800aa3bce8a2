#include "privmap/bench/bench_sweep.hpp"

#include <chrono>
#include <cmath>

#include "privmap/labels/edge_labeller.hpp"
#include "privmap/scenes/loaded_scene.hpp"
#include "privmap/bench/ompl_privacy_baseline.hpp"
#include "privmap/foundation/stopwatch.hpp"
#include "privmap/sweep/sweep.hpp"
#include "privmap/roadmap/roadmap_builder.hpp"
#include "privmap/roadmap/sampling.hpp"
#include "privmap/scenes/data_dir.hpp"
#include "privmap/scenes/occluders.hpp"
#include "privmap/scenes/scene_hash.hpp"

namespace privmap::batch {

namespace {

using nlohmann::json;

constexpr double kWeights[] = {1, 2, 5, 10, -2, -5, -10};


/// Vertex-pair queries as both tools take them, drawn by seed.
std::vector<SweepQuery> vertexQueries(const roadmap::RoadmapGraph& graph, std::size_t count,
                                      const EdgeLabeller& labeller) {
  QueryOptions options;
  options.count = count;
  options.seed = 17;
  options.vertices = true;
  return makeQueries(graph, labeller, labeller.resolution(), options);
}

}  // namespace

json benchSweep(bool quick, std::size_t threads) {
  const scenes::LoadedScene scene = scenes::LoadedScene::load(scenes::dataDirectory() / "manipulation_3.yaml");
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

  json per_weight = json::array();
  double privmap_total = 0.0, baseline_total = 0.0, worst_difference = 0.0;
  bool costs_equal = true;
  std::vector<OmplBaselineQuery> pairs;
  for (const auto& q : queries)
    pairs.push_back({q.start.connections[0].vertex, q.goal.connections[0].vertex});
  for (const double w : kWeights) {
    const auto t0 = Clock::now();
    const SweepResult ours = runSweep(g, edges, kernel.regions().size(), queries, {&w, 1}, 1);
    const double privmap_seconds = secondsSince(t0);
    const auto baseline = runOmplPrivacyBaseline(g, checker, labeller, {&w, 1}, pairs);
    const OmplBaselineWeight& b = baseline.front();
    std::size_t mismatches = 0;
    for (std::size_t q = 0; q < queries.size(); ++q) {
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
    costs_equal = costs_equal && mismatches == 0;
    const double baseline_seconds = b.weighting_seconds + b.loading_seconds + b.search_seconds;
    privmap_total += privmap_seconds;
    baseline_total += baseline_seconds;
    per_weight.push_back({{"weight", w},
                          {"privmap_seconds", privmap_seconds},
                          {"baseline_seconds", baseline_seconds},
                          {"baseline_weighting_seconds", b.weighting_seconds},
                          {"baseline_loading_seconds", b.loading_seconds},
                          {"baseline_search_seconds", b.search_seconds},
                          {"baseline_motion_cost_calls", b.motion_cost_calls},
                          {"ratio", baseline_seconds / privmap_seconds},
                          {"cost_mismatches", mismatches}});
  }
  const double weights = static_cast<double>(std::size(kWeights));

  // A whole sweep of random-configuration queries, on `threads` threads and on 1.
  QueryOptions options;
  options.count = quick ? 20 : 100;
  options.seed = 1;
  auto whole = [&](std::size_t t, double& query_seconds, double& search_seconds) {
    options.threads = t;
    const auto t0 = Clock::now();
    const auto qs = makeQueries(g, labeller, settings.resolution, options);
    query_seconds = secondsSince(t0);
    SweepResult r = runSweep(g, edges, kernel.regions().size(), qs, kWeights, t);
    search_seconds = r.seconds;
    return r;
  };
  double q_parallel = 0, s_parallel = 0, q_serial = 0, s_serial = 0;
  const SweepResult parallel = whole(threads, q_parallel, s_parallel);
  const SweepResult serial = whole(1, q_serial, s_serial);
  bool identical = parallel.records.size() == serial.records.size();
  for (std::size_t i = 0; identical && i < parallel.records.size(); ++i)
    identical = parallel.records[i].cost == serial.records[i].cost &&
                parallel.records[i].vertices == serial.records[i].vertices;

  return {{"scene", "manipulation_3.yaml"},
          {"group", "arm_torso"},
          {"vertices", g.vertexCount()},
          {"edges", g.edgeCount()},
          {"vertex_queries", queries.size()},
          {"labelling_once_seconds_1_thread", label_stats.seconds},
          {"per_weight", std::move(per_weight)},
          {"privmap_seconds_per_weight", privmap_total / weights},
          {"baseline_seconds_per_weight", baseline_total / weights},
          {"marginal_cost_ratio", baseline_total / privmap_total},
          {"costs_equal", costs_equal},
          {"largest_relative_cost_difference", worst_difference},
          {"sweep",
           {{"queries", options.count},
            {"weights", std::size(kWeights)},
            {"threads", threads},
            {"query_seconds", q_parallel},
            {"search_seconds", s_parallel},
            {"query_seconds_1_thread", q_serial},
            {"search_seconds_1_thread", s_serial},
            {"speedup_threads_over_1", (q_serial + s_serial) / (q_parallel + s_parallel)},
            {"identical_results_threads_vs_1", identical}}}};
}

}  // namespace privmap::batch
