#include <gtest/gtest.h>

#include <chrono>

#include "../test_support.hpp"
#include "privmap/scenes/data_dir.hpp"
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
  const auto size =
      scene("size.yaml", "groups: [arm]\nobstacles:\n  - {type: box, size: [1, 0, 1]}\n");
  expectInputError([&] { loadScene(size); }, {"size.yaml:4", "obstacles[0].size"});
  const auto nomesh =
      scene("nomesh.yaml", "groups: [arm]\nobstacles:\n  - {type: mesh, path: gone.stl}\n");
  expectInputError([&] { loadScene(nomesh); }, {"nomesh.yaml:4", "obstacles[0].path", "gone.stl"});
  const auto nan = scene("nan.yaml", "groups: [arm]\ncamera: {range: .nan}\n");
  expectInputError([&] { loadScene(nan); }, {"nan.yaml:3", "camera.range", "finite"});
  const auto ws = scene("ws.yaml", "groups: [mobile]\n");
  expectInputError([&] { loadScene(ws); }, {"ws.yaml", "workspace"});
  const auto twice =
      scene("twice.yaml", "groups: [arm]\nhumans:\n  - {name: bo}\n  - {name: bo}\n");
  expectInputError([&] { loadScene(twice); }, {"twice.yaml", "'bo'", "twice"});
  const auto head =
      scene("head.yaml", "groups: [arm]\nhumans:\n  - {mesh: " +
                             (test::sourceDir() / "scenes/assets/human.obj").string() + "}\n");
  expectInputError([&] { loadScene(head); }, {"head.yaml:4", "head"});
}

TEST(SceneLoader, CrowdBlockAddsGeneratedPeopleAfterTheListedOnes) {
  TempDir dir;
  const std::string robot = "robot: " + (test::testData() / "two_link.yaml").string() + "\n";
  dir.write("c.yaml", robot + R"(groups: [arm]
humans:
  - {name: listed, pose: {xyz: [0, 0, 0]}}
crowd:
  count: 5
  region: {x: [-3, 3], y: [-2, 2]}
  min_spacing: 1.0
  seed: 4
  height: [1.6, 1.9]
  facing: [0, 0]
  privacy_radius: 0.3
)");
  const Scene s = loadScene(dir / "c.yaml");
  ASSERT_TRUE(s.crowd.has_value());
  EXPECT_EQ(s.crowd->count, 5u);
  EXPECT_DOUBLE_EQ(s.crowd->region.x_min, -3.0);
  EXPECT_DOUBLE_EQ(s.crowd->region.y_max, 2.0);
  EXPECT_DOUBLE_EQ(s.crowd->min_spacing, 1.0);
  EXPECT_EQ(s.crowd->seed, 4u);
  EXPECT_DOUBLE_EQ(s.crowd->height_min, 1.6);
  EXPECT_DOUBLE_EQ(s.crowd->height_max, 1.9);
  ASSERT_TRUE(s.crowd->face_point.has_value());
  EXPECT_DOUBLE_EQ(s.crowd->privacy_radius, 0.3);
  EXPECT_EQ(s.crowd->mesh, shippedHumanMesh());
  ASSERT_EQ(s.humans.size(), 6u);
  EXPECT_EQ(s.humans[0].name, "listed");
  EXPECT_EQ(s.humans[1].name, "crowd_0");
  ASSERT_EQ(s.regions.size(), 6u);
  EXPECT_DOUBLE_EQ(s.regions[5].radius, 0.3);
  for (std::size_t i = 1; i < 6; ++i)
    EXPECT_GE(s.humans[i].pose.translation().head<2>().norm(), 1.0) << "too close to 'listed'";

  // The defaults: seed 1, spacing 0.8, 1.75 m tall, random facing.
  dir.write("d.yaml",
            robot + "groups: [arm]\ncrowd: {count: 2, region: {x: [-3, 3], y: [-2, 2]}}\n");
  const Scene d = loadScene(dir / "d.yaml");
  ASSERT_TRUE(d.crowd.has_value());
  EXPECT_EQ(d.crowd->seed, 1u);
  EXPECT_DOUBLE_EQ(d.crowd->min_spacing, 0.8);
  EXPECT_DOUBLE_EQ(d.crowd->height_min, 1.75);
  EXPECT_DOUBLE_EQ(d.crowd->height_max, 1.75);
  EXPECT_FALSE(d.crowd->face_point.has_value());
  EXPECT_DOUBLE_EQ(d.crowd->privacy_radius, 0.4);
  EXPECT_EQ(d.humans.size(), 2u);
}

TEST(SceneLoader, BadCrowdBlockNamesFileLineAndField) {
  TempDir dir;
  const std::string robot = "robot: " + (test::testData() / "two_link.yaml").string() + "\n";
  const std::string region = "region: {x: [-3, 3], y: [-2, 2]}";
  auto expectCrowdError = [&](const std::string& block,
                              std::initializer_list<std::string> fragments) {
    static int count = 0;
    const std::string name = "crowd_" + std::to_string(++count) + ".yaml";
    dir.write(name, robot + "groups: [arm]\ncrowd:\n" + block);
    SCOPED_TRACE(block);
    expectInputError([&] { loadScene(dir / name); }, fragments);
  };
  expectCrowdError("  " + region + "\n", {":4: crowd: missing required field 'count'"});
  expectCrowdError("  count: 2\n", {":4: crowd: missing required field 'region'"});
  expectCrowdError("  count: -1\n  " + region + "\n", {":4: crowd.count: must not be negative"});
  expectCrowdError("  count: 2\n  " + region + "\n  seed: -2\n",
                   {":6: crowd.seed: must not be negative"});
  expectCrowdError("  count: 2\n  " + region + "\n  spacing: 1\n",
                   {":6: crowd.spacing: unknown field (expected one of: count, region, "
                    "min_spacing, seed, height, facing, privacy_radius, mesh)"});
  expectCrowdError("  count: 2\n  " + region + "\n  people:\n    - 1\n",
                   {":6: crowd.people: unknown field"});
  expectCrowdError("  count: 2\n  " + region + "\n  facing: north\n",
                   {":6: crowd.facing: expected 'random' or a point [x, y] to face"});
  expectCrowdError("  count: 2\n  " + region + "\n  height: [1.9, 1.6]\n",
                   {":6: crowd.height: expected min < max"});
  expectCrowdError("  count: 2\n  region: {x: [3, -3], y: [-2, 2]}\n",
                   {":5: crowd.region.x: expected min < max"});
  expectCrowdError("  count: 2\n  " + region + "\n  mesh: gone.obj\n",
                   {":6: crowd.mesh: cannot read mesh file", "gone.obj"});
  // More than can ever fit is refused at once, at the count, saying how many fit; a count
  // that could fit but that random placement does not reach fails after bounded attempts.
  expectCrowdError("  count: 200\n  " + region + "\n  min_spacing: 1.0\n",
                   {":4: crowd.count: cannot place 200 people at least 1 m apart in the 6 m x 4 m "
                    "region: at most 38 fit"});
  expectCrowdError("  count: 38\n  " + region + "\n  min_spacing: 1.0\n",
                   {"crowd_", ".yaml: crowd: cannot place 38 people"});
  expectCrowdError("  count: 2\n  " + region + "\n  min_spacing: 0.01\n",
                   {":6: crowd.min_spacing: must be within [0.1, 100] m, found 0.01"});
  expectCrowdError("  count: 2\n  region: {x: [-3, 1e308], y: [-2, 2]}\n",
                   {":5: crowd.region.x[1]: must be within [-1000, 1000] m, found 1e+308"});
  expectCrowdError("  count: 2\n  " + region + "\n  height: [0, 1.6]\n",
                   {":6: crowd.height[0]: must be greater than 0 and at most 3 m, found 0"});
  expectCrowdError("  count: 2\n  " + region + "\n  facing: [0, .inf]\n",
                   {":6: crowd.facing[1]: expected a finite number"});
}

TEST(SceneLoader, AHugeCrowdIsRefusedAtOnceNotAfterMinutes) {
  TempDir dir;
  dir.write("huge.yaml", "robot: " + (test::testData() / "two_link.yaml").string() +
                             "\ngroups: [arm]\ncrowd: {count: 1000000, region: {x: [0, 4], y: "
                             "[0, 4]}}\n");
  const auto start = std::chrono::steady_clock::now();
  expectInputError([&] { loadScene(dir / "huge.yaml"); },
                   {"huge.yaml:3: crowd.count: cannot place 1000000 people", "at most 39 fit"});
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(2));
}

/// A scene of the two-link robot with `body` after its groups line (line 3 on).
class SceneChecks : public ::testing::Test {
 protected:
  void refuse(const std::string& body, std::initializer_list<std::string> fragments) {
    const std::string name = "s" + std::to_string(++count_) + ".yaml";
    dir_.write(name, "robot: " + (test::testData() / "two_link.yaml").string() +
                         "\ngroups: [arm]\n" + body);
    SCOPED_TRACE(body);
    expectInputError([&] { loadScene(dir_ / name); }, fragments);
  }
  TempDir dir_;
  int count_ = 0;
};

TEST_F(SceneChecks, PrivacyRegionNamesAreUniqueAcrossHumansAndFreeRegions) {
  refuse("humans:\n  - {name: alice}\nprivacy_regions:\n  - {name: alice, center: [0, 0, 1]}\n",
         {":6: privacy_regions[0].name: the name 'alice' is used twice: first by "
          "humans[0].name (line 4)"});
  refuse(
      "privacy_regions:\n  - {name: desk, center: [0, 0, 1]}\n  - {name: desk, center: [1, 0, "
      "1]}\n",
      {":5: privacy_regions[1].name: the name 'desk' is used twice: first by "
       "privacy_regions[0].name (line 4)"});
  // Default names count too: the first human is human_0.
  refuse(
      "humans:\n  - {pose: {xyz: [1, 0, 0]}}\nprivacy_regions:\n  - {name: human_0, center: "
      "[0, 0, 1]}\n",
      {":6: privacy_regions[0].name: the name 'human_0' is used twice: first by humans[0] "
       "(line 4)"});
  refuse("humans:\n  - {name: crowd_0}\ncrowd: {count: 1, region: {x: [2, 3], y: [2, 3]}}\n",
         {":5: crowd: the name 'crowd_0' is used twice: first by humans[0].name (line 4)"});
  // Obstacles and humans share their own namespace.
  refuse("obstacles:\n  - {name: bo, type: sphere, radius: 0.1}\nhumans:\n  - {name: bo}\n",
         {":6: humans[0].name: the name 'bo' is used twice: first by obstacles[0].name (line 4)"});
}

TEST_F(SceneChecks, NamesMustBeVisibleUtf8) {
  refuse("humans:\n  - {name: \"\"}\n", {":4: humans[0].name: the name is empty"});
  refuse("humans:\n  - {name: \"a\\tb\"}\n",
         {":4: humans[0].name: the name holds the control character U+0009"});
  refuse("privacy_regions:\n  - {name: \"caf\xe9\", center: [0, 0, 1]}\n",
         {":4: privacy_regions[0].name: the value is not valid UTF-8 (byte 0xe9"});
  refuse("obstacles:\n  - {name: \"x\\ny\", type: sphere, radius: 0.1}\n",
         {":4: obstacles[0].name: the name holds the control character U+000A"});
}

TEST_F(SceneChecks, NumbersStayWithinARoomScaleScene) {
  refuse("humans:\n  - {pose: {xyz: [1e308, 0, 0]}}\n",
         {":4: humans[0].pose.xyz[0]: must be within [-1000, 1000] m, found 1e+308"});
  refuse("obstacles:\n  - {type: box, size: [1, 1e308, 1]}\n",
         {":4: obstacles[0].size[1]: must be greater than 0 and at most 100 m, found 1e+308"});
  refuse("obstacles:\n  - {type: sphere, radius: 0}\n",
         {":4: obstacles[0].radius: must be greater than 0 and at most 100 m, found 0"});
  refuse("obstacles:\n  - {type: cylinder, radius: 1, length: 500}\n",
         {":4: obstacles[0].length: must be greater than 0 and at most 100 m, found 500"});
  refuse("humans:\n  - {height: 1e308}\n",
         {":4: humans[0].height: must be greater than 0 and at most 3 m, found 1e+308"});
  refuse("humans:\n  - {privacy_radius: -1}\n", {":4: humans[0].privacy_radius: must be"});
  refuse("humans:\n  - {pose: {yaw: 100}}\n", {":4: humans[0].pose.yaw: must be within [-6.28"});
  refuse("obstacles:\n  - {type: box, size: [1, 1, 1], pose: {rpy: [0, 7, 0]}}\n",
         {":4: obstacles[0].pose.rpy[1]: must be within"});
  refuse("camera: {range: 1e308}\n",
         {":3: camera.range: must be greater than 0 and at most 100 m"});
  refuse("camera: {fov_deg: 0}\n", {":3: camera.fov_deg: must be greater than 0 and at most 180"});
  refuse("privacy_regions:\n  - {center: [0, 0, -2000]}\n",
         {":4: privacy_regions[0].center[2]: must be within [-1000, 1000] m"});
  refuse("privacy_regions:\n  - {center: [0, 0, 1], radius: 101}\n",
         {":4: privacy_regions[0].radius: must be greater than 0 and at most 100 m, found 101"});
  refuse("joints: {shoulder: 1e308}\n", {":3: joints.shoulder: must be within [-1000, 1000]"});
  refuse("workspace: {x: [-1e308, 2], y: [-2, 2]}\n",
         {":3: workspace.x[0]: must be within [-1000, 1000] m"});
  refuse("obstacles:\n  - {type: mesh, path: " +
             (test::sourceDir() / "scenes/assets/human.obj").string() + ", scale: 1e9}\n",
         {":4: obstacles[0].scale: must be greater than 0 and at most 1000, found 1e+09"});
}

TEST(SceneLoader, MeshWithNonFiniteVerticesIsRefusedNamingTheMesh) {
  TempDir dir;
  dir.write("nan.obj", "v 0 0 0\nv 1 0 0\nv 0 nan 0\nf 1 2 3\n");
  dir.write("huge.obj", "v 0 0 0\nv 1 0 0\nv 0 1e39 0\nf 1 2 3\n");
  dir.write("good.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  expectInputError([&] { loadMeshCached(dir / "nan.obj"); },
                   {"nan.obj: vertices:", "nan", "not a finite point"});
  expectInputError([&] { loadMeshCached(dir / "huge.obj"); },
                   {"huge.obj: vertices:", "not a finite point"});
  EXPECT_EQ(loadMeshCached(dir / "good.obj").vertices.size(), 3u);
  dir.write("s.yaml", "robot: " + (test::testData() / "two_link.yaml").string() +
                          "\ngroups: [arm]\nobstacles:\n  - {type: mesh, path: nan.obj}\n");
  const Scene s = loadScene(dir / "s.yaml");
  expectInputError([&] { buildWorld(s, std::make_shared<const kernels::EmbreeDevice>()); },
                   {"nan.obj: vertices:"});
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
