// The batch validity checks on the shipped Fetch scenes (both groups, people as meshes): the
// scalar verdicts for every state and motion, and the same roadmap bytes as the scalar checker
// builds, on every instruction set this CPU has.
#include <gtest/gtest.h>

#include <cstring>

#include "../roadmap/lane_cross_check.hpp"
#include "../test_support.hpp"
#include "privmap/roadmap/roadmap_builder.hpp"
#include "privmap/roadmap/roadmap_file.hpp"
#include "privmap/scenes/loaded_scene.hpp"
#include "privmap/scenes/scene_hash.hpp"

namespace privmap::scenes {
namespace {

struct ShippedCase {
  const char* scene;
  const char* group;
};

class ShippedLanes : public ::testing::TestWithParam<ShippedCase> {
 protected:
  static const LoadedScene& scene(const char* file) {
    static std::map<std::string, std::unique_ptr<LoadedScene>> cache;
    auto& s = cache[file];
    if (!s) s = std::make_unique<LoadedScene>(LoadedScene::load(test::shippedScene(file)));
    return *s;
  }
};

TEST_P(ShippedLanes, BatchesGiveTheScalarVerdictOfEveryState) {
  const auto checker = scene(GetParam().scene).checker(GetParam().group);
  test::expectBatchVerdictsMatch(checker, test::randomStates(checker, 6000, 11));
  test::expectBatchVerdictsMatch(checker, test::boundaryStates(checker, 100, 12));
}

TEST_P(ShippedLanes, MotionsGiveTheScalarVerdict) {
  const auto checker = scene(GetParam().scene).checker(GetParam().group);
  const std::size_t valid = test::expectMotionVerdictsMatch(checker, 600, 13, 0.05);
  EXPECT_GT(valid, 0u);
  EXPECT_LT(valid, 600u);
}

TEST_P(ShippedLanes, RoadmapBytesAreTheScalarCheckersBytes) {
  const test::LaneIsaGuard guard;
  const LoadedScene& s = scene(GetParam().scene);
  const auto checker = s.checker(GetParam().group);
  roadmap::RoadmapSettings settings;
  settings.vertices = 250;
  settings.seed = 5;
  settings.threads = 2;
  std::vector<std::string> bytes;
  for (const kernels::LaneIsa isa : test::laneIsas()) {
    kernels::setLaneIsa(isa);
    const auto r =
        roadmap::buildRoadmap(checker, settings, validityHash(s.scene, GetParam().group));
    bytes.push_back(roadmap::serializeRoadmap(r.info, r.graph));
  }
  for (std::size_t i = 1; i < bytes.size(); ++i)
    EXPECT_TRUE(bytes[i] == bytes[0]) << kernels::laneIsaName(test::laneIsas()[i]);
}

INSTANTIATE_TEST_SUITE_P(Fetch, ShippedLanes,
                         ::testing::Values(ShippedCase{"manipulation_3.yaml", "arm_torso"},
                                           ShippedCase{"navigation_9.yaml", "base_head"}),
                         [](const auto& info) { return std::string(info.param.group); });

}  // namespace
}  // namespace privmap::scenes

namespace privmap::scenes {
namespace {

// The camera chain's lanes give the camera pose the full forward kinematics gives, bit for bit,
// so labels computed through them are the same bits.
TEST_P(ShippedLanes, CameraLanesGiveTheFullFkCameraBitForBit) {
  const test::LaneIsaGuard guard;
  const auto checker = scene(GetParam().scene).checker(GetParam().group);
  const std::size_t d = checker.group().dimension();
  const auto states = test::randomStates(checker, 400, 21);
  auto ws = checker.makeWorkspace();
  for (const kernels::LaneIsa isa : test::laneIsas()) {
    kernels::setLaneIsa(isa);
    auto lanes = checker.cameraLanes().makeWorkspace();
    std::vector<double> q(d * kernels::kLanes);
    for (std::size_t s = 0; s + kernels::kLanes <= states.size() / d; s += kernels::kLanes) {
      for (std::size_t k = 0; k < kernels::kLanes; ++k)
        for (std::size_t i = 0; i < d; ++i) q[i * kernels::kLanes + k] = states[(s + k) * d + i];
      checker.cameraLanes().compute(q.data(), lanes);
      for (std::size_t k = 0; k < kernels::kLanes; ++k) {
        checker.toFull({states.data() + (s + k) * d, d}, ws.full);
        kernels::forwardKinematics(checker.robot().tree(), ws.full.data(), ws.link_poses.data());
        const auto link = checker.group().camera.link;
        const Eigen::Isometry3d lane = kernels::LaneKinematics::pose(lanes, link, k);
        ASSERT_EQ(std::memcmp(lane.matrix().data(), ws.link_poses[link].matrix().data(),
                              16 * sizeof(double)),
                  0)
            << kernels::laneIsaName(isa) << " state " << s + k;
      }
    }
  }
}

}  // namespace
}  // namespace privmap::scenes
