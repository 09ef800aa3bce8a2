#include "privmap/roadmap/self_collision_sampling.hpp"

#include <gtest/gtest.h>

#include "../test_support.hpp"

namespace privmap::roadmap {
namespace {

std::string reasonFor(const std::vector<AllowedCollision>& list, const RobotModel& robot,
                      const std::string& a, const std::string& b) {
  const auto ia = robot.linkIndex(a), ib = robot.linkIndex(b);
  for (const auto& p : list)
    if ((p.link_a == ia && p.link_b == ib) || (p.link_a == ib && p.link_b == ia)) return p.reason;
  return "";
}

TEST(SelfCollisionSampling, FindsAdjacentPairsAndKeepsPairsThatCanCollide) {
  const RobotModel robot = RobotModel::load(test::testData() / "two_link.yaml");
  const auto list = sampleAllowedCollisions(robot, {10000, 3, 0.99});
  EXPECT_EQ(reasonFor(list, robot, "base", "upper"), "adjacent");
  EXPECT_EQ(reasonFor(list, robot, "upper", "lower"), "adjacent");
  // The folded elbow brings the lower link onto the base: that pair must stay tested.
  EXPECT_EQ(reasonFor(list, robot, "base", "lower"), "");
}

TEST(SelfCollisionSampling, SameSeedSameList) {
  const RobotModel robot = RobotModel::load(test::sourceDir() / "scenes/robots/fetch.yaml", false);
  const auto a = sampleAllowedCollisions(robot, {10000, 9, 0.99});
  const auto b = sampleAllowedCollisions(robot, {10000, 9, 0.99});
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].link_a, b[i].link_a);
    EXPECT_EQ(a[i].link_b, b[i].link_b);
    EXPECT_EQ(a[i].reason, b[i].reason);
  }
  // Fetch's arm can hit its own base: never listed, whatever the sampling.
  EXPECT_EQ(reasonFor(a, robot, "base_link", "wrist_flex_link"), "");
  EXPECT_EQ(reasonFor(a, robot, "torso_lift_link", "gripper_link"), "");
}

}  // namespace
}  // namespace privmap::roadmap
