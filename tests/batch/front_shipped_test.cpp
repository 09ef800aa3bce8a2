// Trade-off fronts on small roadmaps of the shipped scenes: at 200 random weights per query
// the hull lookups cost what the sweep's search finds (Dijkstra's costs: sweep_shipped_test),
// and with the full front the hull is part of it.
// Skips while the Fetch assets are absent.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "privmap/fronts/front_stage.hpp"
#include "shipped_assets.hpp"
#include "shipped_labelled.hpp"

namespace privmap::batch {
namespace {

class ShippedFronts : public ::testing::TestWithParam<std::pair<const char*, const char*>> {};

TEST_P(ShippedFronts, LookupsCostWhatDijkstraFindsAtRandomWeights) {
  if (!test::fetchAssetsPresent())
    GTEST_SKIP() << "Fetch URDF, allowed collisions or human mesh not generated yet";
  const auto [file, group] = GetParam();
  const scenes::LoadedScene scene = scenes::LoadedScene::load(scenes::dataDirectory() / file);
  const test::LabelledRoadmap l = test::labelledRoadmap(scene, group, 300);
  FrontSettings settings;
  settings.queries = 12;
  settings.full = true;
  settings.threads = 2;
  const FrontRun run = runFrontStage(scene, l.roadmap, l.labels, settings);

  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> exponent(0.0, 3.0);
  std::vector<double> weights;
  for (int i = 0; i < 200; ++i)
    weights.push_back((i % 2 ? -1.0 : 1.0) * std::pow(10.0, exponent(rng)));
  const EdgeMeasures edges(l.roadmap.graph, l.labels.labels, l.labels.info.bundleRays());
  const std::size_t regions = l.labels.info.regions.size();
  const SweepResult dijkstra = runSweep(l.roadmap.graph, edges, regions, run.queries, weights, 2);
  double largest = 0.0;
  std::size_t other_paths = 0, compared = 0;
  for (std::size_t q = 0; q < run.queries.size(); ++q) {
    const QueryHull& hull = run.result.queries[q].hull;
    for (std::size_t w = 0; w < weights.size(); ++w) {
      const PathRecord& d = dijkstra.at(q, w);
      ASSERT_EQ(d.solved, hull.solved);
      if (!d.solved) continue;
      const PathRecord& lookup = hull.vertices[lookupWeight(hull, weights[w])].path;
      largest = std::max(
          largest,
          std::abs(weightedPathCost(weights[w], lookup, edges, run.queries[q]) - d.cost) / d.cost);
      other_paths += lookup.vertices != d.vertices;
      ++compared;
    }
    EXPECT_GE(run.result.queries[q].frontSize(), hull.vertices.size());
  }
  RecordProperty("largest_relative_cost_difference", std::to_string(largest));
  EXPECT_LE(largest, 1e-12);
  EXPECT_LE(other_paths, compared / 100) << "different paths only at ties";
  EXPECT_GT(compared, 2000u);
}

INSTANTIATE_TEST_SUITE_P(Scenes, ShippedFronts,
                         ::testing::Values(std::make_pair("manipulation_3.yaml", "arm_torso"),
                                           std::make_pair("navigation_9.yaml", "base_head")),
                         [](const auto& info) { return std::string(info.param.second); });

}  // namespace
}  // namespace privmap::batch
