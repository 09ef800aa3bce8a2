// The paper's three case-study scenes: they load, have the documented people, and the Fetch
// collides where a robot would and is free where it should be.

#include <gtest/gtest.h>

#include <map>

#include "../test_support.hpp"
#include "privmap/roadmap/configuration_checker.hpp"
#include "privmap/scenes/scene.hpp"
#include "privmap/scenes/world_builder.hpp"

namespace privmap::scenes {
namespace {

using Kind = roadmap::Contact::Kind;

struct Loaded {
  Scene scene;
  SceneWorld world;
  std::unique_ptr<roadmap::ConfigurationChecker> checker;

  explicit Loaded(const std::string& file, const std::string& group)
      : scene(loadScene(test::shippedScene(file))),
        world(buildWorld(scene, std::make_shared<const kernels::EmbreeDevice>())),
        checker(std::make_unique<roadmap::ConfigurationChecker>(
            scene.robot, scene.group(group), world.world, scene.fixed_configuration)) {}

  /// Group values: the fixed configuration's, with the named joints overridden.
  std::vector<double> config(const std::map<std::string, double>& values) const {
    const auto& g = checker->group();
    std::vector<double> q(g.dimension());
    for (std::size_t i = 0; i < g.dimension(); ++i) {
      const auto& name = scene.robot->variables()[g.variables[i]].name;
      q[i] = values.count(name) ? values.at(name) : scene.fixed_configuration[g.variables[i]];
    }
    return q;
  }
  roadmap::Contact check(const std::map<std::string, double>& values) const {
    auto ws = checker->makeWorkspace();
    return checker->check(config(values), ws);
  }
  std::string why(const roadmap::Contact& c) const {
    return roadmap::describeContact(c, *checker,
                                    [this](const auto& h) { return world.describe(h); });
  }
};

TEST(ShippedScenes, LoadWithTheirPrivacyRegions) {
  const std::map<std::string, std::size_t> regions = {
      {"manipulation_1.yaml", 1}, {"manipulation_3.yaml", 3}, {"navigation_9.yaml", 9}};
  for (const auto& [file, n] : regions) {
    const Scene s = loadScene(test::shippedScene(file));
    EXPECT_EQ(s.regions.size(), n) << file;
    EXPECT_EQ(s.humans.size(), n) << file;
    for (const auto& r : s.regions) EXPECT_DOUBLE_EQ(r.radius, 0.4);
  }
}

const std::map<std::string, double> kTucked = {
    {"shoulder_pan_joint", 1.32}, {"shoulder_lift_joint", 1.40}, {"upperarm_roll_joint", -0.2},
    {"elbow_flex_joint", 1.72},   {"forearm_roll_joint", 0.0},   {"wrist_flex_joint", 1.66},
    {"wrist_roll_joint", 0.0}};

TEST(ShippedScenes, ArmOverTheCounterIsFreeArmInTheCounterIsNot) {
  const Loaded m("manipulation_3.yaml", "arm_torso");
  auto c = m.check(kTucked);
  EXPECT_TRUE(c.valid()) << m.why(c);
  // Torso up, arm held level above the counter top, turned a little towards the side.
  c = m.check({{"torso_lift_joint", 0.35}, {"shoulder_pan_joint", 0.5}});
  EXPECT_TRUE(c.valid()) << m.why(c);
  // The same arm lowered by 0.5 rad drives the gripper into the counter.
  c = m.check({{"torso_lift_joint", 0.0}, {"shoulder_lift_joint", 0.5}});
  EXPECT_EQ(c.kind, Kind::Obstacle) << m.why(c);
  EXPECT_EQ(m.world.describe(c.obstacle), "obstacle 'counter'");
}

TEST(ShippedScenes, ArmFoldedIntoTheTorsoIsASelfCollision) {
  const Loaded m("manipulation_1.yaml", "arm_torso");
  const auto c = m.check({{"torso_lift_joint", 0.2},
                          {"shoulder_lift_joint", -1.0},
                          {"elbow_flex_joint", 2.2},
                          {"wrist_flex_joint", 2.0}});
  EXPECT_EQ(c.kind, Kind::SelfCollision) << m.why(c);
}

TEST(ShippedScenes, BaseInsideAPersonCollidesOpenFloorDoesNot) {
  const Loaded n("navigation_9.yaml", "base_head");
  auto c = n.check({{"base_x", -2.8}, {"base_y", -2.0}});
  EXPECT_EQ(c.kind, Kind::Obstacle) << n.why(c);
  EXPECT_EQ(n.world.describe(c.obstacle), "human 'worker_1'");
  c = n.check({{"base_x", 3.3}, {"base_y", -1.0}, {"base_yaw", 2.0}, {"head_tilt_joint", 0.4}});
  EXPECT_TRUE(c.valid()) << n.why(c);
  c = n.check({{"base_x", -1.3}, {"base_y", 0.9}});
  EXPECT_EQ(c.kind, Kind::Obstacle) << n.why(c);
  EXPECT_EQ(n.world.describe(c.obstacle), "obstacle 'bench_west'");
  c = n.check({{"base_x", 4.5}});
  EXPECT_EQ(c.kind, Kind::OutOfBounds);
}

}  // namespace
}  // namespace privmap::scenes
