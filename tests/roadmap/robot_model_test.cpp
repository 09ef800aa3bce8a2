#include "privmap/roadmap/robot_model.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "../test_support.hpp"

namespace privmap::roadmap {
namespace {

using test::expectInputError;
using test::TempDir;

TEST(RobotModel, LoadsTreeVariablesGroupsAndSpheres) {
  const RobotModel robot = RobotModel::load(test::testData() / "two_link.yaml");
  EXPECT_EQ(robot.name(), "two_link");
  // world, two virtual planar links, base, upper, lower, tool
  ASSERT_EQ(robot.linkNames().size(), 7u);
  EXPECT_TRUE(robot.isVirtualLink(0));
  EXPECT_FALSE(robot.isVirtualLink(robot.linkIndex("base")));
  ASSERT_EQ(robot.variableCount(), 5u);
  EXPECT_EQ(robot.variables()[0].name, "base_x");
  EXPECT_EQ(robot.variables()[2].name, "base_yaw");
  const Variable& elbow = robot.variables()[robot.variableIndex("elbow")];
  EXPECT_TRUE(elbow.continuous);
  EXPECT_DOUBLE_EQ(elbow.lower, -std::numbers::pi);
  EXPECT_DOUBLE_EQ(elbow.upper, std::numbers::pi);
  const Variable& shoulder = robot.variables()[robot.variableIndex("shoulder")];
  EXPECT_DOUBLE_EQ(shoulder.lower, -1.5);
  EXPECT_DOUBLE_EQ(shoulder.upper, 1.5);

  EXPECT_EQ(robot.spheres().size(), 5u);
  const PlanningGroup& arm = robot.group("arm");
  EXPECT_EQ(arm.dimension(), 2u);
  EXPECT_EQ(arm.camera.link, robot.linkIndex("tool"));
  EXPECT_TRUE(robot.touchesFloor(robot.linkIndex("base")));
  EXPECT_FALSE(robot.touchesFloor(robot.linkIndex("upper")));
  EXPECT_TRUE(robot.isCollisionAllowed(robot.linkIndex("base"), robot.linkIndex("upper")));
  EXPECT_FALSE(robot.isCollisionAllowed(robot.linkIndex("base"), robot.linkIndex("lower")));
  EXPECT_DOUBLE_EQ(robot.namedStates().at("folded")[robot.variableIndex("elbow")], 3.0);
}

TEST(RobotModel, ShippedFetchHasThePapersGroups) {
  const RobotModel robot = RobotModel::load(test::sourceDir() / "scenes/robots/fetch.yaml");
  const PlanningGroup& arm = robot.group("arm_torso");
  ASSERT_EQ(arm.dimension(), 8u);
  EXPECT_EQ(robot.variables()[arm.variables[0]].name, "torso_lift_joint");
  EXPECT_EQ(robot.variables()[arm.variables[7]].name, "wrist_roll_joint");
  EXPECT_EQ(robot.linkNames()[arm.camera.link], "gripper_link");
  EXPECT_TRUE(arm.camera.axis.isApprox(Eigen::Vector3d::UnitX()));
  const PlanningGroup& base = robot.group("base_head");
  ASSERT_EQ(base.dimension(), 5u);
  EXPECT_EQ(robot.variables()[base.variables[2]].name, "base_yaw");
  EXPECT_EQ(robot.linkNames()[base.camera.link], "head_camera_rgb_optical_frame");
  // Every link that carries geometry on the real robot has spheres.
  std::vector<int> count(robot.linkNames().size(), 0);
  for (auto link : robot.spheres().link) ++count[link];
  for (const char* link :
       {"base_link", "torso_lift_link", "head_pan_link", "head_tilt_link", "shoulder_pan_link",
        "shoulder_lift_link", "upperarm_roll_link", "elbow_flex_link", "forearm_roll_link",
        "wrist_flex_link", "wrist_roll_link", "gripper_link", "l_wheel_link", "r_wheel_link"})
    EXPECT_GT(count[robot.linkIndex(link)], 0) << link;
  EXPECT_FALSE(robot.allowedCollisions().empty());
}

TEST(RobotModel, BadInputIsOneLineNamingFileAndField) {
  TempDir dir;
  const std::string urdf = (test::testData() / "two_link.urdf").string();
  expectInputError([&] { RobotModel::load(dir / "absent.yaml"); }, {"absent.yaml", "cannot read"});
  dir.write("malformed.yaml", "urdf: [unclosed\n");
  expectInputError([&] { RobotModel::load(dir / "malformed.yaml"); },
                   {"malformed.yaml", "malformed YAML"});
  dir.write("unknown.yaml", "urdf: " + urdf + "\ncolour: red\n");
  expectInputError([&] { RobotModel::load(dir / "unknown.yaml"); },
                   {"unknown.yaml:2", "colour", "unknown field"});
  dir.write("joint.yaml", "urdf: " + urdf +
                              "\ngroups:\n  g:\n    joints: [shoulder, knee]\n    camera: {link: "
                              "tool, axis: [1,0,0]}\n");
  expectInputError([&] { RobotModel::load(dir / "joint.yaml"); },
                   {"joint.yaml:4", "groups.g.joints[1]", "knee"});
  dir.write(
      "link.yaml",
      "urdf: " + urdf +
          "\ngroups:\n  g:\n    joints: [shoulder]\n    camera: {link: hand, axis: [1,0,0]}\n");
  expectInputError([&] { RobotModel::load(dir / "link.yaml"); },
                   {"link.yaml:5", "camera.link", "hand"});
  dir.write("nourdf.yaml", "urdf: missing.urdf\n");
  expectInputError([&] { RobotModel::load(dir / "nourdf.yaml"); }, {"missing.urdf", "cannot read"});
  dir.write("garbage.urdf",
            "<robot name='x'><link name='a'/><joint name='j' type='revolute'></robot>");
  dir.write("garbage.yaml", "urdf: garbage.urdf\n");
  expectInputError([&] { RobotModel::load(dir / "garbage.yaml"); },
                   {"garbage.urdf", "urdfdom rejected"});
  dir.write("box.urdf",
            "<robot name='x'><link name='a'><collision><geometry><box size='1 1 1'/></geometry>"
            "</collision></link></robot>");
  expectInputError([&] { RobotModel::fromUrdf(dir / "box.urdf"); },
                   {"box.urdf", "link 'a'", "spheres", "box"});
  dir.write("state.yaml", "urdf: " + urdf + "\nnamed_states:\n  s: {shoulder: 2.0}\n");
  expectInputError([&] { RobotModel::load(dir / "state.yaml"); },
                   {"state.yaml:3", "named_states.s.shoulder", "limits"});
}

}  // namespace
}  // namespace privmap::roadmap
