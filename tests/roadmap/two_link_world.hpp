#pragma once
// The two-link test robot (post with a 2-joint arm; planar base) in a world of one box, one
// ball and the floor, with finite bounds on every variable: a fast, real roadmap problem.

#include <cmath>
#include <memory>
#include <string>

#include "../test_support.hpp"
#include "privmap/roadmap/configuration_checker.hpp"

namespace privmap::test {

inline std::shared_ptr<const roadmap::RobotModel> twoLinkRobot() {
  static const auto robot = std::make_shared<const roadmap::RobotModel>(
      roadmap::RobotModel::load(testData() / "two_link.yaml"));
  return robot;
}

inline std::shared_ptr<const kernels::CollisionWorld> twoLinkWorld() {
  auto world = std::make_shared<kernels::CollisionWorld>();
  world->floor_height = 0.0;
  Eigen::Isometry3d box = Eigen::Isometry3d::Identity();
  box.translation() = Eigen::Vector3d(0.0, 0.8, 0.5);
  world->boxes.push_back(kernels::makeBox(box, Eigen::Vector3d(0.2, 0.2, 0.2)));
  world->balls.push_back({Eigen::Vector3d(-0.8, 0.0, 0.5), 0.1});
  return world;
}

/// "arm" (shoulder in [-1.5, 1.5], elbow in [-pi, pi]) or "mobile" (base in [-2, 2]^2, yaw).
inline roadmap::ConfigurationChecker twoLinkChecker(const std::string& group) {
  const auto robot = twoLinkRobot();
  roadmap::PlanningGroup g = robot->group(group);
  for (std::size_t i = 0; i < g.dimension(); ++i) {
    if (!std::isfinite(g.lower[i])) g.lower[i] = -2.0;
    if (!std::isfinite(g.upper[i])) g.upper[i] = 2.0;
  }
  return roadmap::ConfigurationChecker(robot, g, twoLinkWorld(), robot->defaultConfiguration());
}

}  // namespace privmap::test
