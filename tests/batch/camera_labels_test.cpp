// Labels seen through several cameras (docs/cameras.md): what each camera sees is kept apart,
// so a camera's share of the labels is what labelling with that camera alone gives.

#include <gtest/gtest.h>

#include "../test_support.hpp"
#include "privmap/labels/edge_labeller.hpp"
#include "privmap/labels/label_file.hpp"
#include "privmap/labels/label_focus.hpp"
#include "privmap/labels/label_rig.hpp"
#include "privmap/roadmap/roadmap_builder.hpp"
#include "privmap/scenes/scene_hash.hpp"

namespace privmap::batch {
namespace {

using test::expectInputError;

roadmap::RoadmapGraph roadmapOf(const scenes::LoadedScene& scene, const std::string& group,
                                std::size_t vertices) {
  roadmap::RoadmapSettings settings;
  settings.vertices = vertices;
  settings.seed = 3;
  settings.threads = 2;
  return roadmap::buildRoadmap(scene.checker(group), settings,
                               scenes::validityHash(scene.scene, group))
      .graph;
}

EdgeLabels labelWith(const scenes::LoadedScene& scene, const roadmap::ConfigurationChecker& checker,
                     const roadmap::RoadmapGraph& graph,
                     const kernels::VisibilitySettings& visibility,
                     std::vector<std::string> cameras, std::size_t threads = 2) {
  const LabelRig rig(scene, checker, visibility, cameras, 0.05);
  return labelRoadmap(graph, rig.labeller(), threads);
}

LabelFocus camerasOnly(std::vector<std::uint32_t> cameras) {
  LabelFocus f;
  f.cameras = std::move(cameras);
  return f;
}

kernels::VisibilitySettings analytic() {
  kernels::VisibilitySettings s;
  s.model = kernels::VisibilityModel::Analytic;
  return s;
}

TEST(CameraLabels, OnlyTheHeadCameraSeesBobWhileTheArmMoves) {
  const auto scene = scenes::LoadedScene::load(test::testData() / "two_cameras_scene.yaml");
  const roadmap::ConfigurationChecker checker = scene.checker("arm");
  const roadmap::RoadmapGraph graph = roadmapOf(scene, "arm", 120);
  for (const kernels::VisibilitySettings& visibility :
       {analytic(), kernels::VisibilitySettings{}}) {
    const EdgeLabels tool = labelWith(scene, checker, graph, visibility, {"camera"});
    const EdgeLabels head = labelWith(scene, checker, graph, visibility, {"head"});
    const EdgeLabels both = labelWith(scene, checker, graph, visibility, {"camera", "head"});
    ASSERT_EQ(both.cameras, 2u);
    std::size_t tool_sees_desk = 0;
    for (std::size_t e = 0; e < graph.edgeCount(); ++e) {
      for (const RegionSeen& s : tool.regionsSeen(e)) {
        EXPECT_EQ(s.region, 1u) << "the tool camera never reaches bob";
        tool_sees_desk += s.segments;
      }
      // The head camera sees bob at every midpoint of every motion of the arm, and no desk.
      ASSERT_EQ(head.regionsSeen(e).size(), 1u) << "edge " << e;
      EXPECT_EQ(head.regionsSeen(e)[0].region, 0u);
      EXPECT_EQ(head.regionsSeen(e)[0].segments, head.segments[e]);
      EXPECT_EQ(both.violating[e], both.segments[e]);
    }
    EXPECT_GT(tool_sees_desk, 0u) << "the tool camera should pass close to the desk sometimes";
    // Each camera's share of the two-camera labels is that camera's labels, bit for bit.
    EXPECT_EQ(focusLabels(both, 2, camerasOnly({0})), tool);
    EXPECT_EQ(focusLabels(both, 2, camerasOnly({1})), head);
    EXPECT_EQ(focusLabels(both, 2, {}), both);
    // Seen by anyone: the union, not the sum, of the two cameras' segments.
    for (std::size_t e = 0; e < graph.edgeCount(); ++e)
      EXPECT_EQ(both.exposed_rays[e], tool.exposed_rays[e] + head.exposed_rays[e]);
    EXPECT_EQ(labelWith(scene, checker, graph, visibility, {"camera", "head"}, 1), both)
        << "labels must not depend on the thread count";
  }
}

TEST(CameraLabels, TheFetchsWristAndHeadCamerasLabelApartAndTogether) {
  const auto scene = scenes::LoadedScene::load(test::shippedScene("manipulation_3.yaml"));
  const roadmap::ConfigurationChecker checker = scene.checker("arm_torso");
  const roadmap::RoadmapGraph graph = roadmapOf(scene, "arm_torso", 150);
  const kernels::VisibilitySettings rays;  // 1024 rays, occlusion on
  const EdgeLabels wrist = labelWith(scene, checker, graph, rays, {"wrist"});
  const EdgeLabels head = labelWith(scene, checker, graph, rays, {"head"});
  const EdgeLabels both = labelWith(scene, checker, graph, rays, {"wrist", "head"});
  EXPECT_EQ(focusLabels(both, 3, camerasOnly({0})), wrist);
  EXPECT_EQ(focusLabels(both, 3, camerasOnly({1})), head);
  // The arm group's own camera is the wrist camera.
  EXPECT_EQ(labelWith(scene, checker, graph, rays, {}), wrist);
  std::uint64_t w = 0, h = 0, any = 0;
  for (std::size_t e = 0; e < graph.edgeCount(); ++e) {
    w += wrist.violating[e];
    h += head.violating[e];
    any += both.violating[e];
    EXPECT_GE(both.violating[e], std::max(wrist.violating[e], head.violating[e]));
    EXPECT_LE(both.violating[e], wrist.violating[e] + head.violating[e]);
  }
  EXPECT_GT(h, 0u) << "the head camera should see someone across the counter";
  // Two cameras' labels write and read back (each camera may expose its whole bundle).
  LabelInfo info;
  info.visibility = rays;
  info.resolution = 0.05;
  info.regions = {"left", "centre", "right"};
  info.cameras = {"wrist", "head"};
  EXPECT_EQ(parseLabels(serializeLabels(info, both), "both.labels").labels, both);
  EXPECT_GT(any, w) << "a second camera should see more than the wrist camera alone";
}

TEST(CameraLabels, CamerasAreNamedAndMountedOnRealLinks) {
  const auto scene = scenes::LoadedScene::load(test::shippedScene("manipulation_3.yaml"));
  const roadmap::ConfigurationChecker checker = scene.checker("arm_torso");
  expectInputError([&] { LabelRig(scene, checker, {}, std::vector<std::string>{"nose"}, 0.05); },
                   {"cameras: unknown camera 'nose'", "has: camera, wrist, head"});
  expectInputError(
      [&] {
        LabelRig(scene, checker, {}, std::vector<std::string>{"head", "head"}, 0.05);
      },
      {"cameras: camera 'head' is named twice"});
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "privmap_cameras";
  std::filesystem::create_directories(dir);
  const auto sceneWith = [&](const std::string& cameras) {
    const auto file = dir / "scene.yaml";
    std::ofstream(file) << "name: s\nrobot: " << (test::testData() / "two_link.yaml").string()
                        << "\ngroups: [arm]\ncameras:\n"
                        << cameras;
    return file;
  };
  expectInputError(
      [&] { scenes::loadScene(sceneWith("  - {name: eye, link: nowhere, axis: [1, 0, 0]}\n")); },
      {"scene.yaml:5: cameras[0].link: unknown link 'nowhere'"});
  expectInputError([&] { scenes::loadScene(sceneWith("  - {name: eye, link: base}\n")); },
                   {"scene.yaml:5: cameras[0]: camera 'eye'", "needs link and axis"});
  expectInputError(
      [&] { scenes::loadScene(sceneWith("  - {name: camera, link: base, axis: [1, 0, 0]}\n")); },
      {"cameras[0].name: 'camera' names the group's own camera"});
  expectInputError(
      [&] {
        scenes::loadScene(
            sceneWith("  - {name: eye, link: base, axis: [1, 0, 0], fov_deg: 190}\n"));
      },
      {"cameras[0].fov_deg"});
}

}  // namespace
}  // namespace privmap::batch
