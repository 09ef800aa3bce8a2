#include "privmap/bench/bench_front.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <random>

#include "privmap/bench/label_setting_baseline.hpp"
#include "privmap/foundation/statistics.hpp"
#include "privmap/foundation/stopwatch.hpp"
#include "privmap/fronts/bi_objective_search.hpp"
#include "privmap/fronts/hull_search.hpp"
#include "privmap/fronts/trade_offs.hpp"
#include "privmap/labels/privacy_cost.hpp"
#include "privmap/roadmap/roadmap_builder.hpp"
#include "privmap/scenes/data_dir.hpp"
#include "privmap/scenes/loaded_scene.hpp"
#include "privmap/scenes/occluders.hpp"
#include "privmap/scenes/scene_hash.hpp"

namespace privmap::batch {

namespace {

using nlohmann::json;

struct FrontCase {
  const char* scene;
  const char* group;
  std::size_t vertices;        ///< 0: the group's default
  std::size_t quick_vertices;  ///< with --quick
};
constexpr FrontCase kFrontCases[] = {{"manipulation_3.yaml", "arm_torso", 0, 200},
                                     {"navigation_9.yaml", "base_head", 0, 200},
                                     {"manipulation_3.yaml", "arm_torso", 16000, 600}};

/// A labelled roadmap and its queries, as the sweep and front stages see them.
struct Prepared {
  roadmap::RoadmapGraph graph;
  EdgeLabels labels;
  std::size_t regions = 0;
  std::uint64_t bundle_rays = 0;
  std::vector<SweepQuery> queries;
  double build_seconds = 0.0, label_seconds = 0.0;
};

Prepared prepare(const FrontCase& c, bool quick, std::size_t threads) {
  const scenes::LoadedScene scene = scenes::LoadedScene::load(scenes::dataDirectory() / c.scene);
  const auto checker = scene.checker(c.group);
  roadmap::RoadmapSettings settings;
  settings.vertices =
      quick ? c.quick_vertices : (c.vertices ? c.vertices : roadmap::defaultVertexCount(c.group));
  settings.threads = threads;
  Prepared p;
  auto t0 = Clock::now();
  p.graph =
      roadmap::buildRoadmap(checker, settings, scenes::validityHash(scene.scene, c.group)).graph;
  p.build_seconds = secondsSince(t0);
  const auto kernel = scenes::visibilityKernel(scene.scene, scene.device, {});
  const EdgeLabeller labeller(checker, kernel, settings.resolution);
  t0 = Clock::now();
  p.labels = labelRoadmap(p.graph, labeller, threads, {});
  p.label_seconds = secondsSince(t0);
  p.regions = kernel.regions().size();
  p.bundle_rays = labeller.bundleRays();
  QueryOptions q;
  q.count = quick ? 10 : 100;
  q.threads = threads;
  p.queries = makeQueries(p.graph, labeller, settings.resolution, q);
  return p;
}

/// `count` weights log-spaced over |w| in [1, 1000] on each side.
std::vector<double> denseWeights(std::size_t count) {
  std::vector<double> w;
  const std::size_t side = count / 2;
  for (std::size_t i = 0; i < side; ++i) {
    const double m = std::pow(1000.0, static_cast<double>(i) / static_cast<double>(side - 1));
    w.push_back(m);
    w.push_back(-m);
  }
  return w;
}

/// How the searched answers compare with the hull's lookups.
struct Agreement {
  std::size_t answers = 0, same_path = 0, ties = 0, disagreements = 0;
  double largest_difference = 0.0;  ///< relative cost, over all answers

  void add(const SweepResult& searched, const TradeOffResult& hulls,
           std::span<const SweepQuery> queries, const EdgeMeasures& edges) {
    for (std::size_t q = 0; q < searched.queries; ++q)
      for (std::size_t w = 0; w < searched.weights.size(); ++w) {
        const PathRecord& d = searched.at(q, w);
        const QueryHull& hull = hulls.queries[q].hull;
        if (!d.solved || !hull.solved) {
          disagreements += d.solved != hull.solved;
          continue;
        }
        ++answers;
        const double weight = searched.weights[w];
        const PathRecord& l = hull.vertices[lookupWeight(hull, weight)].path;
        const double diff =
            std::abs(weightedPathCost(weight, l, edges, queries[q]) - d.cost) / d.cost;
        largest_difference = std::max(largest_difference, diff);
        if (l.vertices == d.vertices && l.start_link == d.start_link && l.goal_link == d.goal_link)
          ++same_path;
        else
          ++(diff <= 1e-12 ? ties : disagreements);
      }
  }
  json toJson() const {
    return {{"answers", answers},
            {"same_path", same_path},
            {"ties", ties},
            {"disagreements", disagreements},
            {"largest_relative_cost_difference", largest_difference}};
  }
};

/// Runs the weights in chunks (cost arrays for 1,000 weights of a large roadmap would take
/// gigabytes); each chunk also searches the agnostic weight once, for its length ratios.
double sweepInChunks(const Prepared& p, const EdgeMeasures& edges,
                     std::span<const SweepQuery> queries, const std::vector<double>& weights,
                     std::size_t threads, const TradeOffResult& hulls, Agreement& agreement) {
  double seconds = 0.0;
  for (std::size_t begin = 0; begin < weights.size(); begin += 100) {
    const std::span<const double> chunk(weights.data() + begin,
                                        std::min<std::size_t>(100, weights.size() - begin));
    const auto t0 = Clock::now();
    const SweepResult r = runSweep(p.graph, edges, p.regions, queries, chunk, threads);
    seconds += secondsSince(t0);
    agreement.add(r, hulls, queries, edges);
  }
  return seconds;
}

/// The least of `runs` timings of f(): short measurements on a shared machine, kept from the
/// moments another process took the core.
template <class F>
double bestOf(int runs, F&& f) {
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i < runs; ++i) {
    const auto t0 = Clock::now();
    f();
    best = std::min(best, secondsSince(t0));
  }
  return best;
}

json hullVersusSweeps(const Prepared& p, const EdgeMeasures& edges, bool quick,
                      std::size_t threads) {
  const std::span<const SweepQuery> all(p.queries);
  const std::span<const SweepQuery> dense =
      all.first(std::min<std::size_t>(all.size(), quick ? 3 : 20));
  // The short measurements (hulls, the 7-weight sweep) are the best of three.
  TradeOffResult hull_all, hull_dense;
  const double hull_all_seconds = bestOf(3, [&] {
    hull_all = computeTradeOffs(p.graph, edges, p.regions, all, {false, threads});
  });
  const double hull_dense_seconds = bestOf(3, [&] {
    hull_dense = computeTradeOffs(p.graph, edges, p.regions, dense, {false, threads});
  });
  Agreement dense_agreement, paper_agreement, random_agreement;
  const double dense_seconds =
      sweepInChunks(p, edges, dense, denseWeights(1000), threads, hull_dense, dense_agreement);
  double paper_seconds = std::numeric_limits<double>::infinity();
  for (int run = 0; run < 3; ++run) {
    Agreement a;
    paper_seconds =
        std::min(paper_seconds, sweepInChunks(p, edges, all, paperWeights(), threads, hull_all, a));
    if (run == 0) paper_agreement = a;
  }
  std::mt19937_64 rng(2024);
  std::uniform_real_distribution<double> exponent(0.0, 3.0);
  std::vector<double> random;
  for (int i = 0; i < 200; ++i)
    random.push_back((rng() % 2 ? -1.0 : 1.0) * std::pow(10.0, exponent(rng)));
  sweepInChunks(p, edges, dense, random, threads, hull_dense, random_agreement);

  const double nd = static_cast<double>(dense.size()), na = static_cast<double>(all.size());
  const double hull_dense_per_query = hull_dense_seconds / nd;
  return {{"queries", all.size()},
          {"dense_queries", dense.size()},
          {"hull_seconds_per_query", hull_all_seconds / na},
          {"dense_sweep",
           {{"weights", 1000},
            {"seconds_per_query", dense_seconds / nd},
            {"hull_seconds_per_query", hull_dense_per_query},
            {"speedup", dense_seconds / nd / hull_dense_per_query},
            {"answers", dense_agreement.toJson()}}},
          {"paper_sweep",
           {{"weights", paperWeights().size()},
            {"seconds_per_query", paper_seconds / na},
            {"hull_over_sweep", hull_all_seconds / paper_seconds},
            {"answers", paper_agreement.toJson()}}},
          {"random_weights",
           {{"weights_per_query", random.size()}, {"answers", random_agreement.toJson()}}},
          {"hull_vertices", toJson(describe(perSolvedQuery(hull_all, [](const QueryTradeOff& t) {
             return t.hull.vertices.size();
           })))}};
}

using Front = std::vector<std::pair<double, double>>;

/// Whether two fronts have the same points, up to rounding (a hull vertex may be another path
/// of the same cost vector, summed in another order).
bool sameFront(const Front& a, const Front& b) {
  const auto close = [](double x, double y) {
    return std::abs(x - y) <= 1e-12 * std::max({std::abs(x), std::abs(y), 1e-300});
  };
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!close(a[i].first, b[i].first) || !close(a[i].second, b[i].second)) return false;
  return true;
}

constexpr LabelSetting kBaselines[] = {LabelSetting::Plain, LabelSetting::GoalPruned,
                                       LabelSetting::Guided};

/// One query's full front as the stage computes it (bounds, hull, then BOA* started from the
/// hull) and by each baseline, timed on this thread; `seconds`: bounds and hull, BOA*, then
/// the baselines. False when a baseline's front differs.
bool compareFront(const Prepared& p, const EdgeMeasures& edges, const EdgeObjectives& o,
                  const SweepQuery& query, std::array<double, 5>& seconds) {
  GoalBoundsWorkspace ws(p.graph);
  HullWorkspace hull_ws(p.graph);
  BiObjectiveSearch boa(p.graph);
  GoalBounds bounds;
  QueryHull hull;
  std::vector<PathRecord> paths;
  seconds[0] += bestOf(3, [&] {
    computeGoalBounds(o, query, ws, bounds);
    hull = findHull({p.graph, edges, o, p.regions, query, bounds}, hull_ws);
  });
  BiObjectiveSearch::Stats stats;
  seconds[1] += bestOf(3, [&] { paths = boa.search(o, query, bounds, hull.vertices, stats); });
  Front found;
  for (const FrontPoint& v : hull.vertices) found.push_back({v.violation(), v.unseen});
  for (const PathRecord& path : paths) {
    const FrontPoint point = measureFrontPoint(path, p.graph, edges, o, p.regions, query);
    found.push_back({point.violation(), point.unseen});
  }
  std::sort(found.begin(), found.end());
  bool equal = true;
  for (std::size_t b = 0; b < std::size(kBaselines); ++b) {
    LabelSettingStats baseline_stats;
    Front front;
    seconds[2 + b] += bestOf(1, [&] {
      front = labelSettingFront(p.graph, o, query, kBaselines[b], bounds, hull.vertices,
                                baseline_stats);
    });
    equal = equal && sameFront(found, front);
  }
  return equal;
}

json fullFronts(const Prepared& p, const EdgeMeasures& edges, bool quick, std::size_t threads) {
  const TradeOffResult full =
      computeTradeOffs(p.graph, edges, p.regions, p.queries, {true, threads});
  double front_seconds = 0.0;
  for (const QueryTradeOff& t : full.queries) front_seconds += t.front_seconds;
  const EdgeObjectives o(edges, {});
  const std::size_t compared = std::min<std::size_t>(p.queries.size(), quick ? 2 : 10);
  std::array<double, 5> s{};  // bounds and hull, BOA*, plain, goal-pruned, guided
  bool equal = true;
  for (std::size_t q = 0; q < compared; ++q)
    equal = compareFront(p, edges, o, p.queries[q], s) && equal;
  const double n = static_cast<double>(p.queries.size()), m = static_cast<double>(compared);
  const double ours = s[0] + s[1];
  return {{"seconds_per_query_1_thread", front_seconds / n},
          {"stage_seconds_per_query", full.seconds / n},
          {"front_points", toJson(describe(perSolvedQuery(
                               full, [](const QueryTradeOff& t) { return t.frontSize(); })))},
          {"baseline",
           {{"queries", compared},
            {"bounds_and_hull_seconds_per_query", s[0] / m},
            {"boa_seconds_per_query", s[1] / m},
            {"label_setting_seconds_per_query", s[2] / m},
            {"speedup", s[2] / ours},
            {"goal_pruned_label_setting_seconds_per_query", s[3] / m},
            {"speedup_over_goal_pruned", s[3] / ours},
            {"namoa_seconds_per_query", s[4] / m},
            {"speedup_over_namoa", s[4] / s[1]},
            {"fronts_equal", equal}}}};
}

json benchCase(const FrontCase& c, bool quick, std::size_t threads) {
  const Prepared p = prepare(c, quick, threads);
  const EdgeMeasures edges(p.graph, p.labels, p.bundle_rays);
  return {{"scene", c.scene},
          {"group", c.group},
          {"vertices", p.graph.vertexCount()},
          {"edges", p.graph.edgeCount()},
          {"threads", threads},
          {"roadmap_seconds", p.build_seconds},
          {"label_seconds", p.label_seconds},
          {"hull", hullVersusSweeps(p, edges, quick, threads)},
          {"full_front", fullFronts(p, edges, quick, threads)}};
}

}  // namespace

json benchFront(bool quick, std::size_t threads) {
  json cases = json::array();
  for (const FrontCase& c : kFrontCases) cases.push_back(benchCase(c, quick, threads));
  return {{"cases", std::move(cases)}};
}

}  // namespace privmap::batch
