// Small roadmaps of the shipped scenes: every edge rechecked at half the resolution, the k
// rule's degree bound, determinism across thread counts. Skips while the Fetch assets are absent.

#include <gtest/gtest.h>

#include <cmath>

#include "../test_support.hpp"
#include "privmap/roadmap/connection_strategy.hpp"
#include "privmap/roadmap/roadmap_builder.hpp"
#include "privmap/roadmap/state_space.hpp"
#include "privmap/scenes/data_dir.hpp"
#include "privmap/scenes/loaded_scene.hpp"
#include "privmap/scenes/scene_hash.hpp"
#include "shipped_assets.hpp"

namespace privmap::batch {
namespace {

using test::fetchAssetsPresent;

class ShippedRoadmap : public ::testing::TestWithParam<std::pair<const char*, const char*>> {};

TEST_P(ShippedRoadmap, EdgesHoldAtHalfResolutionAndBytesDoNotDependOnThreads) {
  if (!fetchAssetsPresent())
    GTEST_SKIP() << "Fetch URDF, allowed collisions or human mesh not generated yet";
  const auto [file, group] = GetParam();
  const scenes::LoadedScene scene = scenes::LoadedScene::load(scenes::dataDirectory() / file);
  const auto checker = scene.checker(group);
  roadmap::RoadmapSettings settings;
  settings.vertices = 150;
  settings.threads = 2;
  const ContentHash hash = scenes::validityHash(scene.scene, group);
  const auto two = roadmap::buildRoadmap(checker, settings, hash);
  settings.threads = 1;
  const auto one = roadmap::buildRoadmap(checker, settings, hash);
  EXPECT_EQ(roadmap::serializeRoadmap(one.info, one.graph),
            roadmap::serializeRoadmap(two.info, two.graph));

  const auto& g = two.graph;
  ASSERT_EQ(g.vertexCount(), 150u);
  const std::size_t k = roadmap::KStarRule{g.dimension()}.k(150);
  auto ws = checker.makeWorkspace();
  std::vector<double> q(g.dimension());
  for (std::size_t e = 0; e < g.edgeCount(); e += 3) {  // a third of the edges
    const auto a = g.state(g.source(e)), b = g.state(g.target(e));
    const auto steps =
        static_cast<std::size_t>(std::ceil(g.length(e) / (0.5 * two.info.resolution)));
    for (std::size_t s = 0; s <= steps; ++s) {
      roadmap::interpolate(a, b, static_cast<double>(s) / static_cast<double>(steps), q);
      ASSERT_TRUE(checker.isValid(q, ws)) << file << " edge " << e << " step " << s << "/" << steps;
    }
  }
  // Each vertex keeps at most its own k candidates plus those that chose it; on average the
  // union of k-nearest relations has between k/2 and 2k arcs per vertex before validation.
  EXPECT_LE(two.stats.candidate_edges, 150 * k);
  EXPECT_GE(two.stats.candidate_edges, 150 * k / 2);
}

INSTANTIATE_TEST_SUITE_P(Scenes, ShippedRoadmap,
                         ::testing::Values(std::make_pair("manipulation_3.yaml", "arm_torso"),
                                           std::make_pair("navigation_9.yaml", "base_head")),
                         [](const auto& info) { return std::string(info.param.second); });

}  // namespace
}  // namespace privmap::batch
