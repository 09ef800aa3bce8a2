#include "privmap/roadmap/configuration_checker.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "two_link_world.hpp"

namespace privmap::roadmap {
namespace {

using Kind = Contact::Kind;

// The two-link test robot (base sphere at z 0.4, shoulder at z 0.5, links 0.5 m) in a world
// of one box, one ball and the floor (two_link_world.hpp).
class TwoLinkChecker : public ::testing::Test {
 protected:
  ConfigurationChecker checker(const std::string& group) const {
    return test::twoLinkChecker(group);
  }
  std::shared_ptr<const RobotModel> robot_ = test::twoLinkRobot();
  std::shared_ptr<const kernels::CollisionWorld> world_ = test::twoLinkWorld();
};

TEST_F(TwoLinkChecker, FreeConfigurationsAreValid) {
  const auto c = checker("arm");
  auto ws = c.makeWorkspace();
  EXPECT_TRUE(c.isValid(std::vector<double>{0.0, 0.0}, ws));
  EXPECT_TRUE(c.isValid(std::vector<double>{-1.0, 0.5}, ws));
  // Reaching straight down leaves the tip sphere touching the floor: touching is free.
  EXPECT_TRUE(c.isValid(std::vector<double>{0.0, 1.2}, ws));
}

TEST_F(TwoLinkChecker, ObstacleFloorAndSelfCollisionsAreFound) {
  const auto c = checker("arm");
  auto ws = c.makeWorkspace();
  Contact hit = c.check(std::vector<double>{1.5, 0.0}, ws);  // arm swung into the box
  EXPECT_EQ(hit.kind, Kind::Obstacle);
  EXPECT_EQ(hit.obstacle.kind, kernels::ObstacleKind::Box);
  EXPECT_EQ(robot_->linkNames()[hit.link_a], "lower");

  hit = c.check(std::vector<double>{0.0, 1.4}, ws);
  EXPECT_EQ(hit.kind, Kind::Obstacle);  // tip sphere 2.3 cm into the floor
  EXPECT_EQ(hit.obstacle.kind, kernels::ObstacleKind::Floor);

  hit = c.check(std::vector<double>{0.0, 3.0}, ws);  // folded back onto the base
  EXPECT_EQ(hit.kind, Kind::SelfCollision);
  EXPECT_EQ(robot_->linkNames()[hit.link_a], "base");
  EXPECT_EQ(robot_->linkNames()[hit.link_b], "lower");
  EXPECT_NE(describeContact(hit, c).find("self-collision between 'base' and 'lower'"),
            std::string::npos);
}

TEST_F(TwoLinkChecker, BoundsAndNonFiniteValuesAreRejectedFirst) {
  const auto c = checker("arm");
  auto ws = c.makeWorkspace();
  Contact hit = c.check(std::vector<double>{1.6, 0.0}, ws);
  EXPECT_EQ(hit.kind, Kind::OutOfBounds);
  EXPECT_EQ(hit.variable, 0);
  hit = c.check(std::vector<double>{0.0, std::numeric_limits<double>::quiet_NaN()}, ws);
  EXPECT_EQ(hit.kind, Kind::NotFinite);
  EXPECT_EQ(hit.variable, 1);
  EXPECT_NE(describeContact(hit, c).find("'elbow'"), std::string::npos);
}

TEST_F(TwoLinkChecker, MobileGroupMovesTheWholeRobot) {
  const auto c = checker("mobile");
  auto ws = c.makeWorkspace();
  EXPECT_TRUE(c.isValid(std::vector<double>{0.0, 0.0, 0.0}, ws));
  // Turned around, the straight arm reaches into the ball behind the base.
  const Contact hit = c.check(std::vector<double>{0.0, 0.0, 3.14159}, ws);
  EXPECT_EQ(hit.kind, Kind::Obstacle);
  EXPECT_EQ(hit.obstacle.kind, kernels::ObstacleKind::Ball);
  // The arm's shape is fixed in this group, so no self-collision pair is left to test.
  EXPECT_EQ(c.selfPairCount(), 0u);
}

TEST_F(TwoLinkChecker, PairsTheGroupCannotMoveRelativelyAreNotTested) {
  // Fold the arm onto the base in the fixed configuration, then plan only the base: the
  // overlap is the same for every configuration of the group, so it is not a reason to refuse.
  PlanningGroup g = robot_->group("mobile");
  g.lower.setConstant(-2.0);
  g.upper.setConstant(2.0);
  Eigen::VectorXd fixed = robot_->defaultConfiguration();
  fixed[robot_->variableIndex("elbow")] = 3.0;
  const ConfigurationChecker c(robot_, g, world_, fixed);
  auto ws = c.makeWorkspace();
  EXPECT_TRUE(c.isValid(std::vector<double>{0.5, -0.5, 0.0}, ws));
  EXPECT_EQ(c.linkPairCount(), 0u);
}

TEST_F(TwoLinkChecker, AStaticLinkInAnObstacleInvalidatesEveryConfiguration) {
  auto world = std::make_shared<kernels::CollisionWorld>(*world_);
  world->balls.push_back({Eigen::Vector3d(0.0, 0.0, 0.4), 0.05});  // inside the base sphere
  PlanningGroup g = robot_->group("arm");
  const ConfigurationChecker c(robot_, g, world, robot_->defaultConfiguration());
  auto ws = c.makeWorkspace();
  const Contact hit = c.check(std::vector<double>{0.0, 0.0}, ws);
  EXPECT_EQ(hit.kind, Kind::Obstacle);
  EXPECT_EQ(robot_->linkNames()[hit.link_a], "base");
  EXPECT_EQ(c.check(std::vector<double>{-1.0, 1.0}, ws).kind, Kind::Obstacle);
}

}  // namespace
}  // namespace privmap::roadmap
