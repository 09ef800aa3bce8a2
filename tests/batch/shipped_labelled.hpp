#pragma once
// A small roadmap of a shipped scene, as its file holds it (with its checksum), and its labels
// with the default settings: what the tests on shipped scenes search on.

#include <cstddef>

#include "privmap/labels/label_file.hpp"
#include "privmap/labels/label_stage.hpp"
#include "privmap/roadmap/roadmap_builder.hpp"
#include "privmap/roadmap/roadmap_file.hpp"
#include "privmap/scenes/loaded_scene.hpp"
#include "privmap/scenes/scene_hash.hpp"

namespace privmap::test {

struct LabelledRoadmap {
  roadmap::Roadmap roadmap;
  batch::LabelFile labels;
};

inline LabelledRoadmap labelledRoadmap(const scenes::LoadedScene& scene, const char* group,
                                       std::size_t vertices) {
  roadmap::RoadmapSettings settings;
  settings.vertices = vertices;
  settings.threads = 2;
  const auto built = roadmap::buildRoadmap(scene.checker(group), settings,
                                           scenes::validityHash(scene.scene, group));
  LabelledRoadmap l{roadmap::parseRoadmap(roadmap::serializeRoadmap(built.info, built.graph), "r"),
                    {}};
  const batch::LabelResult result = batch::computeLabels(scene, l.roadmap, batch::LabelSettings{});
  l.labels = batch::parseLabels(batch::serializeLabels(result.info, result.labels), "l");
  return l;
}

}  // namespace privmap::test
