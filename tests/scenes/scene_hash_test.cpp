// The validity hash changes with everything that decides collisions, and only with that.

#include "privmap/scenes/scene_hash.hpp"

#include <gtest/gtest.h>

#include "../test_support.hpp"

namespace privmap::scenes {
namespace {

const char* kTriangle = "v 0 0 0\nv 1 0 0\nv 0 1 1\nf 1 2 3\n";

class SceneHash : public ::testing::Test {
 protected:
  /// A scene in a fresh folder; `extra` is appended to a base with two obstacles and a mesh.
  ContentHash hash(const std::string& extra, const std::string& group = "arm",
                   const std::string& mesh_text = kTriangle) {
    dir_.write("thing.obj", mesh_text);
    dir_.write(
        "s.yaml",
        "robot: " + (test::testData() / "two_link.yaml").string() +
            "\ngroups: [arm, mobile]\nworkspace: {x: [-2, 2], y: [-2, 2]}\n"
            "obstacles:\n"
            "  - {name: block, type: box, size: [0.2, 0.2, 0.2], pose: {xyz: [0.0, 0.8, 0.5]}}\n"
            "  - {name: thing, type: mesh, path: thing.obj, pose: {xyz: [1.5, 1.5, 0]}}\n" +
            extra);
    return validityHash(loadScene(dir_ / "s.yaml"), group);
  }
  test::TempDir dir_;
};

TEST_F(SceneHash, IsStableAndIgnoresWhatOnlyTheCameraCaresAbout) {
  const ContentHash base = hash("");
  EXPECT_EQ(hash(""), base);
  EXPECT_EQ(hash("camera: {fov_deg: 60, range: 3.0}\n"), base);
  EXPECT_EQ(hash("privacy_regions:\n  - {name: desk, center: [0, -1.5, 1], radius: 0.3}\n"), base);
  EXPECT_EQ(hash("name: renamed\ndescription: another text\n"), base);
  EXPECT_NE(hash("", "mobile"), base);  // another group, other bounds
}

TEST_F(SceneHash, ChangesWithObstaclesMeshesFloorAndFixedJoints) {
  const ContentHash base = hash("");
  EXPECT_NE(hash("floor: false\n"), base);
  EXPECT_NE(hash("joints: {elbow: 0.5}\n"), base);  // the fixed configuration
  EXPECT_NE(hash("", "arm", "v 0 0 0\nv 1 0 0\nv 0 1 2\nf 1 2 3\n"), base);  // mesh bytes
  EXPECT_NE(hash("base_pose: {x: 0.5}\n"), base);
  EXPECT_NE(
      hash("humans:\n  - {name: h, mesh: thing.obj, head: [0, 0, 1], pose: {xyz: [1, -1, 0]}}\n"),
      base);
  EXPECT_NE(
      hash("humans:\n  - {name: h, mesh: thing.obj, head: [0, 0, 1], pose: {xyz: [1, -1, 0]}, "
           "height: 1.6}\n"),
      hash("humans:\n  - {name: h, mesh: thing.obj, head: [0, 0, 1], pose: {xyz: [1, -1, 0]}}\n"));
}

TEST_F(SceneHash, WorkspaceChangesOnlyTheBaseGroup) {
  const ContentHash arm = hash(""), mobile = hash("", "mobile");
  dir_.write(
      "w.yaml",
      "robot: " + (test::testData() / "two_link.yaml").string() +
          "\ngroups: [arm, mobile]\nworkspace: {x: [-3, 3], y: [-2, 2]}\n"
          "obstacles:\n"
          "  - {name: block, type: box, size: [0.2, 0.2, 0.2], pose: {xyz: [0.0, 0.8, 0.5]}}\n"
          "  - {name: thing, type: mesh, path: thing.obj, pose: {xyz: [1.5, 1.5, 0]}}\n");
  const Scene wide = loadScene(dir_ / "w.yaml");
  EXPECT_EQ(validityHash(wide, "arm"), arm);
  EXPECT_NE(validityHash(wide, "mobile"), mobile);
}

TEST_F(SceneHash, UnknownGroupIsAnInputError) {
  hash("");
  const Scene s = loadScene(dir_ / "s.yaml");
  test::expectInputError([&] { validityHash(s, "legs"); }, {"s.yaml", "legs"});
}

}  // namespace
}  // namespace privmap::scenes
