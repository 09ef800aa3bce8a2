// The sweep's searches on small roadmaps of the shipped scenes: bidirectional and steered by the
// straight-line bound, they find Dijkstra's costs bit for bit and its paths but at exact ties,
// for the paper's weights and random ones, with ends drawn as a sweep draws them. Skips while
// the Fetch assets are absent.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "privmap/labels/privacy_cost.hpp"
#include "privmap/roadmap/graph_search.hpp"
#include "privmap/sweep/sweep_stage.hpp"
#include "shipped_assets.hpp"
#include "shipped_labelled.hpp"

namespace privmap::batch {
namespace {

class ShippedSweep : public ::testing::TestWithParam<std::pair<const char*, const char*>> {};

TEST_P(ShippedSweep, SearchesFindDijkstrasCostsBitForBit) {
  if (!test::fetchAssetsPresent())
    GTEST_SKIP() << "Fetch URDF, allowed collisions or human mesh not generated yet";
  const auto [file, group] = GetParam();
  const scenes::LoadedScene scene = scenes::LoadedScene::load(scenes::dataDirectory() / file);
  const test::LabelledRoadmap l = test::labelledRoadmap(scene, group, 400);
  std::vector<double> weights = paperWeights();
  std::mt19937_64 rng(23);
  std::uniform_real_distribution<double> exponent(0.0, 4.0);
  for (int i = 0; i < 20; ++i)
    weights.push_back((i % 2 ? -1.0 : 1.0) * std::pow(10.0, exponent(rng)));
  SweepSettings settings;
  settings.weights = weights;
  settings.queries = 40;
  settings.threads = 2;
  const SweepRun run = runSweepStage(scene, l.roadmap, l.labels, settings);

  const roadmap::RoadmapGraph& graph = l.roadmap.graph;
  const EdgeMeasures edges(graph, l.labels.labels, l.labels.info.bundleRays());
  roadmap::ShortestPathSearch dijkstra(graph);
  std::vector<double> costs(graph.edgeCount());
  std::vector<roadmap::SearchLink> start, goal;
  std::size_t compared = 0, other_paths = 0;
  for (std::size_t w = 0; w < weights.size(); ++w) {
    privacyCosts(weights[w], edges.length, edges.violation, costs);
    for (std::size_t q = 0; q < run.queries.size(); ++q) {
      SCOPED_TRACE("w=" + std::to_string(weights[w]) + " query " + std::to_string(q));
      queryLinks(run.queries[q], weights[w], edges, start, goal);
      const roadmap::PathResult expected = dijkstra.search(costs, start, goal);
      const PathRecord& found = run.result.at(q, w);
      ASSERT_EQ(found.solved, expected.found);
      if (!found.solved) continue;
      EXPECT_EQ(found.cost, expected.cost);
      other_paths += found.vertices != expected.vertices;
      ++compared;
    }
  }
  EXPECT_GT(compared, 20 * weights.size());
  EXPECT_LE(other_paths, compared / 100) << "different paths only at exact ties";
}

INSTANTIATE_TEST_SUITE_P(Scenes, ShippedSweep,
                         ::testing::Values(std::make_pair("manipulation_3.yaml", "arm_torso"),
                                           std::make_pair("navigation_9.yaml", "base_head")),
                         [](const auto& info) { return std::string(info.param.second); });

}  // namespace
}  // namespace privmap::batch
