#include <gtest/gtest.h>

#include "../test_support.hpp"
#include "privmap/scenes/mesh_loader.hpp"
#include "privmap/scenes/scene.hpp"
#include "privmap/scenes/world_builder.hpp"

namespace privmap::scenes {
namespace {

using test::expectInputError;
using test::TempDir;

TEST(SceneLoader, ReadsEveryPartOfTheTinyScene) {
  const Scene s = loadScene(test::testData() / "tiny_scene.yaml");
  EXPECT_EQ(s.robot->name(), "two_link");
  ASSERT_EQ(s.groups.size(), 2u);
  ASSERT_EQ(s.obstacles.size(), 2u);
  EXPECT_EQ(s.obstacles[0].shape, Shape::Box);
  EXPECT_TRUE(s.obstacles[0].size.isApprox(Eigen::Vector3d(0.2, 0.2, 0.2)));
  EXPECT_EQ(s.obstacles[1].shape, Shape::Sphere);
  ASSERT_EQ(s.humans.size(), 1u);
  ASSERT_EQ(s.regions.size(), 2u);  // alice's head, then the free-standing desk
  EXPECT_EQ(s.regions[0].human, 0);
  EXPECT_NEAR((s.regions[0].center - Eigen::Vector3d(1.5, 0.0, 1.64)).norm(), 0.0, 1e-6);
  EXPECT_DOUBLE_EQ(s.regions[0].radius, 0.4);
  EXPECT_EQ(s.regions[1].human, -1);
  EXPECT_DOUBLE_EQ(s.regions[1].radius, 0.3);
  EXPECT_DOUBLE_EQ(s.camera.fov_deg, 42.0);
  EXPECT_DOUBLE_EQ(s.camera.range, 2.0);
  EXPECT_NEAR(s.camera.halfAngle(), 21.0 * M_PI / 180.0, 1e-12);
  const auto mobile = s.group("mobile");
  EXPECT_DOUBLE_EQ(mobile.lower[0], -2.0);
  EXPECT_DOUBLE_EQ(mobile.upper[1], 2.0);
}

TEST(SceneLoader, HumanMeshLoadsThroughAssimpWithEnoughTriangles) {
  const auto& mesh = loadMeshCached(test::sourceDir() / "scenes/assets/human.obj");
  EXPECT_GE(mesh.triangles.size(), 500u);
  float top = -1e9f, bottom = 1e9f;
  for (const auto& v : mesh.vertices) {
    top = std::max(top, v.z());
    bottom = std::min(bottom, v.z());
  }
  EXPECT_NEAR(top, 1.75, 0.01);
  EXPECT_NEAR(bottom, 0.0, 0.01);
}

TEST(SceneLoader, ScaledHumansMoveTheirHeads) {
  TempDir dir;
  dir.write("s.yaml", "robot: " + (test::testData() / "two_link.yaml").string() +
                          "\ngroups: [arm]\nhumans:\n  - {pose: {xyz: [2, 0, 0]}, height: 1.5}\n");
  const Scene s = loadScene(dir / "s.yaml");
  EXPECT_NEAR(s.regions[0].center.z(), 1.64 * 1.5 / 1.75, 1e-9);
}

TEST(SceneLoader, BadInputNamesFileLineAndField) {
  TempDir dir;
  const std::string robot = "robot: " + (test::testData() / "two_link.yaml").string() + "\n";
  auto scene = [&](const std::string& name, const std::string& body) {
    dir.write(name, robot + body);
    return dir / name;
  };
  expectInputError([&] { loadScene(dir / "none.yaml"); }, {"none.yaml", "cannot read"});
  const auto malformed = scene("malformed.yaml", "groups: [arm\n");
  expectInputError([&] { loadScene(malformed); }, {"malformed.yaml", "malformed YAML"});
  const auto unknown = scene("unknown.yaml", "groups: [arm]\nlighting: dim\n");
  expectInputError([&] { loadScene(unknown); }, {"unknown.yaml:3", "lighting", "unknown field"});
  const auto group = scene("group.yaml", "groups: [legs]\n");
  expectInputError([&] { loadScene(group); }, {"group.yaml:2", "groups[0]", "legs"});
  const auto joint = scene("joint.yaml", "groups: [arm]\njoints: {knee: 0.1}\n");
  expectInputError([&] { loadScene(joint); }, {"joint.yaml:3", "joints.knee", "unknown joint"});
  const auto shape = scene("shape.yaml", "groups: [arm]\nobstacles:\n  - {type: cone}\n");
  expectInputError([&] { loadScene(shape); }, {"shape.yaml:4", "obstacles[0].type", "cone"});
  const auto size = scene("size.yaml", "groups: [arm]\nobstacles:\n  - {type: box, size: [1, 0, 1]}\n");
  expectInputError([&] { loadScene(size); }, {"size.yaml:4", "obstacles[0].size"});
  const auto nomesh = scene("nomesh.yaml", "groups: [arm]\nobstacles:\n  - {type: mesh, path: gone.stl}\n");
  expectInputError([&] { loadScene(nomesh); }, {"nomesh.yaml:4", "obstacles[0].path", "gone.stl"});
  const auto nan = scene("nan.yaml", "groups: [arm]\ncamera: {range: .nan}\n");
  expectInputError([&] { loadScene(nan); }, {"nan.yaml:3", "camera.range", "finite"});
  const auto ws = scene("ws.yaml", "groups: [mobile]\n");
  expectInputError([&] { loadScene(ws); }, {"ws.yaml", "workspace"});
  const auto twice = scene("twice.yaml", "groups: [arm]\nhumans:\n  - {name: bo}\n  - {name: bo}\n");
  expectInputError([&] { loadScene(twice); }, {"twice.yaml", "'bo'", "twice"});
  const auto head = scene("head.yaml", "groups: [arm]\nhumans:\n  - {mesh: " +
                                           (test::sourceDir() / "scenes/assets/human.obj").string() + "}\n");
  expectInputError([&] { loadScene(head); }, {"head.yaml:4", "head"});
}

TEST(SceneLoader, MeshAssimpCannotReadIsRefusedWhenTheWorldIsBuilt) {
  TempDir dir;
  dir.write("junk.stl", "solid junk\n this is not a mesh\n");
  dir.write("bad.yaml", "robot: " + (test::testData() / "two_link.yaml").string() +
                            "\ngroups: [arm]\nobstacles:\n  - {type: mesh, path: junk.stl}\n");
  const Scene s = loadScene(dir / "bad.yaml");
  auto device = std::make_shared<const kernels::EmbreeDevice>();
  expectInputError([&] { buildWorld(s, device); }, {"junk.stl"});
}

TEST(SceneLoader, WorldHasPrimitivesAndOneMeshPerHuman) {
  const Scene s = loadScene(test::testData() / "tiny_scene.yaml");
  const SceneWorld w = buildWorld(s, std::make_shared<const kernels::EmbreeDevice>());
  EXPECT_EQ(w.world->boxes.size(), 1u);
  EXPECT_EQ(w.world->balls.size(), 1u);
  ASSERT_TRUE(w.world->meshes);
  EXPECT_EQ(w.world->meshes->meshCount(), 1u);
  EXPECT_EQ(w.mesh_names[0], "human 'alice'");
  // A sphere at alice's chest surface hits her; one beside her does not.
  EXPECT_EQ(w.world->meshes->meshOverlappingSphere(Eigen::Vector3d(1.5, 0.0, 1.3), 0.3), 0);
  EXPECT_EQ(w.world->meshes->meshOverlappingSphere(Eigen::Vector3d(0.5, 0.0, 1.3), 0.3), -1);
}

}  // namespace
}  // namespace privmap::scenes
