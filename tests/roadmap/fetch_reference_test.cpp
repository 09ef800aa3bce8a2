// The project's Fetch model against hand-computed poses and against the published Fetch URDF
// (../shared/reference/fetch), parsed independently by urdfdom.

#include <gtest/gtest.h>
#include <urdf_parser/urdf_parser.h>

#include <map>
#include <numbers>
#include <random>

#include "../test_support.hpp"
#include "privmap/kernels/kinematic_tree.hpp"
#include "privmap/roadmap/robot_model.hpp"

namespace privmap::roadmap {
namespace {

constexpr double kPi = std::numbers::pi;

class FetchModel : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    robot_ = new RobotModel(RobotModel::load(test::sourceDir() / "scenes/robots/fetch.yaml"));
  }
  static void TearDownTestSuite() { delete robot_; }

  /// World poses for the default configuration with the named variables overridden.
  std::vector<Eigen::Isometry3d> fk(const std::map<std::string, double>& values) const {
    Eigen::VectorXd q = robot_->defaultConfiguration();
    for (const auto& [name, v] : values) {
      const auto i = robot_->variableIndex(name);
      EXPECT_GE(i, 0) << name;
      q[i] = v;
    }
    std::vector<Eigen::Isometry3d> poses(robot_->tree().linkCount());
    kernels::forwardKinematics(robot_->tree(), q.data(), poses.data());
    return poses;
  }
  const Eigen::Isometry3d& link(const std::vector<Eigen::Isometry3d>& poses,
                                const char* name) const {
    return poses[robot_->linkIndex(name)];
  }
  static RobotModel* robot_;
};
RobotModel* FetchModel::robot_ = nullptr;

// Arm straight out along +x at zero joints: the gripper frame sits at the sum of the published
// link offsets along x, at shoulder height plus the torso lift.
TEST_F(FetchModel, ArmTorsoHandComputedPoses) {
  const double x0 =
      -0.086875 + 0.119525 + 0.117 + 0.219 + 0.133 + 0.197 + 0.1245 + 0.1385 + 0.16645;
  const double z0 = 0.37743 + 0.34858 + 0.06;
  {
    const auto poses = fk({{"torso_lift_joint", 0.0}});
    const auto& g = link(poses, "gripper_link");
    EXPECT_NEAR((g.translation() - Eigen::Vector3d(x0, 0, z0)).norm(), 0.0, 1e-6);
    EXPECT_TRUE(g.rotation().isIdentity(1e-9));
  }
  {
    // Torso up 0.3 m and the shoulder panned a quarter turn: the arm points along +y.
    const auto poses = fk({{"torso_lift_joint", 0.3}, {"shoulder_pan_joint", kPi / 2}});
    const auto& g = link(poses, "gripper_link");
    const double reach = x0 - (-0.086875 + 0.119525);
    EXPECT_NEAR((g.translation() - Eigen::Vector3d(-0.086875 + 0.119525, reach, z0 + 0.3)).norm(),
                0.0, 1e-6);
    EXPECT_NEAR((g.rotation() * Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitY()).norm(), 0.0,
                1e-9);
  }
  {
    // Shoulder lifted (a positive lift about +y points the arm down).
    const double lift = 1.2;
    const auto poses = fk({{"shoulder_lift_joint", lift}});
    const Eigen::Vector3d shoulder(-0.086875 + 0.119525 + 0.117, 0, z0);
    const double arm = x0 - shoulder.x();
    const Eigen::Vector3d expected =
        shoulder + arm * Eigen::Vector3d(std::cos(lift), 0, -std::sin(lift));
    EXPECT_NEAR((link(poses, "gripper_link").translation() - expected).norm(), 0.0, 1e-6);
  }
}

// The head camera looks along the base's heading; tilting down by t turns the view axis by t
// below the horizon; the base pose moves everything rigidly.
TEST_F(FetchModel, BaseHeadHandComputedPoses) {
  const PlanningGroup& g = robot_->group("base_head");
  const Eigen::Vector3d cam_offset(-0.086875 + 0.053125 + 0.14253 + 0.055, 0.02,
                                   0.37743 + 0.603001417713939 + 0.057999 + 0.0225);
  {
    const auto poses = fk({{"torso_lift_joint", 0.0}});
    const CameraPose cam = cameraPose(g.camera, poses.data());
    EXPECT_NEAR((cam.position - cam_offset).norm(), 0.0, 1e-6);
    EXPECT_NEAR((cam.axis - Eigen::Vector3d::UnitX()).norm(), 0.0, 1e-9);
  }
  {
    const double tilt = 0.5, yaw = kPi / 2;
    const auto poses =
        fk({{"base_x", 1.0}, {"base_y", 2.0}, {"base_yaw", yaw}, {"head_tilt_joint", tilt}});
    const CameraPose cam = cameraPose(g.camera, poses.data());
    // In the base frame the axis is (cos t, 0, -sin t); the base yaw of 90 degrees maps x to y.
    EXPECT_NEAR((cam.axis - Eigen::Vector3d(0, std::cos(tilt), -std::sin(tilt))).norm(), 0.0, 1e-9);
    EXPECT_NEAR((link(poses, "base_link").translation() - Eigen::Vector3d(1, 2, 0)).norm(), 0.0,
                1e-12);
  }
  {
    const double pan = -0.7;
    const auto poses = fk({{"head_pan_joint", pan}});
    const CameraPose cam = cameraPose(g.camera, poses.data());
    EXPECT_NEAR((cam.axis - Eigen::Vector3d(std::cos(pan), std::sin(pan), 0)).norm(), 0.0, 1e-9);
  }
}

/// Naive FK straight from urdfdom's model: the independent reference.
void referencePoses(const urdf::LinkConstSharedPtr& link, const Eigen::Isometry3d& pose,
                    const std::map<std::string, double>& q,
                    std::map<std::string, Eigen::Isometry3d>& out) {
  out[link->name] = pose;
  for (const auto& child : link->child_links) {
    const auto& joint = *child->parent_joint;
    const auto& o = joint.parent_to_joint_origin_transform;
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.translate(Eigen::Vector3d(o.position.x, o.position.y, o.position.z));
    t.rotate(Eigen::Quaterniond(o.rotation.w, o.rotation.x, o.rotation.y, o.rotation.z));
    const Eigen::Vector3d axis(joint.axis.x, joint.axis.y, joint.axis.z);
    const auto it = q.find(joint.name);
    const double v = it == q.end() ? 0.0 : it->second;
    if (joint.type == urdf::Joint::REVOLUTE || joint.type == urdf::Joint::CONTINUOUS)
      t.rotate(Eigen::AngleAxisd(v, axis.normalized()));
    else if (joint.type == urdf::Joint::PRISMATIC)
      t.translate(v * axis.normalized());
    referencePoses(child, pose * t, q, out);
  }
}

TEST_F(FetchModel, MatchesPublishedUrdfOnRandomConfigurations) {
  const auto reference = test::sharedDir() / "reference/fetch/fetch.urdf";
  if (!std::filesystem::exists(reference)) GTEST_SKIP() << "no ../shared reference data";
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDFFile(reference.string());
  ASSERT_TRUE(model);

  std::mt19937_64 rng(2024);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::size_t compared = 0;
  double worst = 0.0;
  for (int trial = 0; trial < 1000; ++trial) {
    Eigen::VectorXd q = robot_->defaultConfiguration();
    std::map<std::string, double> named;
    for (std::size_t v = 0; v < robot_->variableCount(); ++v) {
      const Variable& var = robot_->variables()[v];
      const double lo = std::isfinite(var.lower) ? var.lower : -3.0;
      const double hi = std::isfinite(var.upper) ? var.upper : 3.0;
      q[v] = lo + (hi - lo) * unit(rng);
      named[var.name] = q[v];
    }
    std::vector<Eigen::Isometry3d> poses(robot_->tree().linkCount());
    kernels::forwardKinematics(robot_->tree(), q.data(), poses.data());

    // The reference has no planar base: compose it by hand.
    const Eigen::Isometry3d base = Eigen::Translation3d(named["base_x"], named["base_y"], 0.0) *
                                   Eigen::AngleAxisd(named["base_yaw"], Eigen::Vector3d::UnitZ());
    std::map<std::string, Eigen::Isometry3d> expected;
    referencePoses(model->getRoot(), base, named, expected);
    for (const auto& [name, pose] : expected) {
      const auto index = robot_->linkIndex(name);
      ASSERT_GE(index, 0) << "link " << name << " missing from the project's Fetch";
      worst = std::max(worst, (poses[index].translation() - pose.translation()).norm());
      EXPECT_NEAR((poses[index].translation() - pose.translation()).norm(), 0.0, 1e-6) << name;
      EXPECT_TRUE(poses[index].rotation().isApprox(pose.rotation(), 1e-6)) << name;
      ++compared;
    }
  }
  EXPECT_GT(compared, 1000u * 20);
  RecordProperty("worst_position_error_m", std::to_string(worst));
}

}  // namespace
}  // namespace privmap::roadmap
