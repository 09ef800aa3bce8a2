#include "tiny_files.hpp"

#include "fuzz_support.hpp"
#include "privmap/labels/label_stage.hpp"
#include "privmap/roadmap/roadmap_builder.hpp"
#include "privmap/scenes/loaded_scene.hpp"
#include "privmap/scenes/scene_hash.hpp"

namespace privmap::fuzz {

namespace {

// Few vertices: small files, fast parses, every section present.
constexpr std::size_t kTinyVertices = 24;

const scenes::LoadedScene& tinyScene() {
  static const auto scene = scenes::LoadedScene::load(workFolder() / "tiny_scene.yaml");
  return scene;
}

std::string roadmapBytes(const std::string& group) {
  roadmap::RoadmapSettings settings;
  settings.vertices = kTinyVertices;
  settings.threads = 1;
  const auto& scene = tinyScene();
  const auto built = roadmap::buildRoadmap(scene.checker(group), settings,
                                           scenes::validityHash(scene.scene, group));
  return roadmap::serializeRoadmap(built.info, built.graph);
}

batch::LabelResult armLabels(kernels::VisibilityModel model) {
  batch::LabelSettings settings;
  settings.visibility.model = model;
  settings.threads = 1;
  return batch::computeLabels(tinyScene(), tinyArmRoadmap(), settings);
}

/// Blocks every other edge that sees nobody: the mask a crowd standing on them would give.
batch::EdgeLabels withBlockedMask(batch::EdgeLabels labels) {
  labels.blocked.assign(labels.edgeCount(), 0);
  for (std::size_t e = 0; e < labels.edgeCount(); e += 2)
    labels.blocked[e] = labels.violating[e] == 0 && labels.regionsSeen(e).empty();
  return labels;
}

}  // namespace

const roadmap::Roadmap& tinyArmRoadmap() {
  static const auto roadmap = roadmap::parseRoadmap(roadmapBytes("arm"), "arm.roadmap");
  return roadmap;
}

std::vector<std::pair<std::string, std::string>> tinyRoadmapFiles() {
  return {{"arm.roadmap", roadmapBytes("arm")}, {"mobile.roadmap", roadmapBytes("mobile")}};
}

std::vector<std::pair<std::string, std::string>> tinyLabelFiles() {
  const auto rays = armLabels(kernels::VisibilityModel::Rays);
  const auto analytic = armLabels(kernels::VisibilityModel::Analytic);
  return {{"arm_rays.labels", batch::serializeLabels(rays.info, rays.labels)},
          {"arm_analytic.labels", batch::serializeLabels(analytic.info, analytic.labels)},
          {"arm_masked.labels", batch::serializeLabels(rays.info, withBlockedMask(rays.labels))}};
}

}  // namespace privmap::fuzz
