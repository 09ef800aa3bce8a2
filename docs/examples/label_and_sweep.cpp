// label_and_sweep: privmap's pipeline as library calls, on one scene and group.
//
//   label_and_sweep <scene.yaml> [group] [roadmap file]
//
// 1. load the scene (its robot, obstacles, people and camera);
// 2. build a small PRM* roadmap of the group (300 vertices), or load one `privmap roadmap` wrote;
// 3. label every roadmap edge with what the camera sees along it (computeLabels);
// 4. draw 10 random queries and answer them for two privacy weights, 1 (agnostic: shortest
//    path) and -5 (violating: a path that keeps people in view), with runSweepStage;
// 5. print, per weight, the mean violation fraction (the share of the path's length along
//    which the camera sees a person's private region) and the mean length, over solved queries.
//
// Errors (a missing file, a scene without that group, a roadmap built for another scene...)
// come out as one line on stderr and exit status 1.

#include <cstddef>
#include <cstdint>
#include <exception>
#include <iomanip>
#include <iostream>
#include <stdexcept>
#include <string>
#include <string_view>

#include "privmap/foundation/input_error.hpp"
#include "privmap/foundation/progress.hpp"
#include "privmap/labels/label_file.hpp"
#include "privmap/labels/label_stage.hpp"
#include "privmap/roadmap/roadmap_builder.hpp"
#include "privmap/roadmap/roadmap_file.hpp"
#include "privmap/scenes/loaded_scene.hpp"
#include "privmap/scenes/scene_hash.hpp"
#include "privmap/sweep/sweep_stage.hpp"

namespace {

using namespace privmap;

// Library calls never print; a caller that wants to see progress says so with callbacks.
// Here: one line per phase on stderr ("labelling edges: 2345").
Progress phasesOnStderr() {
  Progress progress;
  progress.begin = [](std::string_view phase, std::uint64_t total) {
    std::cerr << "  " << phase << ": " << total << "\n";
  };
  return progress;
}

// The roadmap from a file (checked against the scene and group), or built now. The stages
// after it identify a roadmap by its file's checksum, so a freshly built roadmap goes through
// serializeRoadmap/parseRoadmap: exactly what a saved file would hold, without touching disk.
roadmap::Roadmap roadmapFor(const scenes::LoadedScene& scene, const std::string& group,
                            const char* file) {
  if (file) return scenes::loadRoadmapFor(file, scene, group);
  const roadmap::ConfigurationChecker checker = scene.checker(group);
  roadmap::RoadmapSettings settings;  // every field has a default: set what differs
  settings.vertices = 300;            // small, so the example runs in seconds
  settings.seed = 1;
  const roadmap::BuildResult built = roadmap::buildRoadmap(
      checker, settings, scenes::validityHash(scene.scene, group), phasesOnStderr());
  return roadmap::parseRoadmap(roadmap::serializeRoadmap(built.info, built.graph), "roadmap");
}

int run(int argc, char** argv) {
  const scenes::LoadedScene scene = scenes::LoadedScene::load(argv[1]);
  if (scene.scene.groups.empty()) throw InputError(std::string(argv[1]) + ": no groups");
  const std::string group = argc > 2 ? argv[2] : scene.scene.groups.front();

  const roadmap::Roadmap roadmap = roadmapFor(scene, group, argc > 3 ? argv[3] : nullptr);
  std::cout << "roadmap: " << group << ", " << roadmap.graph.vertexCount() << " vertices, "
            << roadmap.graph.edgeCount() << " edges\n";

  // Labels with the default camera model (a ray bundle, people and obstacles occlude).
  const batch::LabelSettings label_settings;
  const batch::LabelResult labelled =
      batch::computeLabels(scene, roadmap, label_settings, phasesOnStderr());
  // As for the roadmap: the sweep checks the labels against the roadmap's and the scene's
  // hashes, which a label file carries, so they go through the file format in memory.
  const std::string label_bytes = batch::serializeLabels(labelled.info, labelled.labels);
  const batch::LabelFile labels = batch::parseLabels(label_bytes, "labels");
  std::cout << "labels: "
            << batch::describeLabelling(labelled.stats, labelled.info.visibility,
                                        label_bytes.size())
            << "\n";

  batch::SweepSettings sweep_settings;
  sweep_settings.weights = {1.0, -5.0};
  sweep_settings.queries = 10;
  sweep_settings.seed = 1;
  const batch::SweepRun sweep =
      batch::runSweepStage(scene, roadmap, labels, sweep_settings, phasesOnStderr());
  std::cout << "sweep: " << batch::describeSweep(sweep) << "\n";

  const batch::SweepResult& result = sweep.result;
  for (std::size_t w = 0; w < result.weights.size(); ++w) {
    std::size_t solved = 0;
    double fraction = 0.0, length = 0.0;
    for (std::size_t q = 0; q < result.queries; ++q) {
      const batch::PathRecord& path = result.at(q, w);
      if (!path.solved) continue;
      ++solved;
      fraction += path.violationFraction();
      length += path.length;
    }
    if (solved == 0) {
      throw std::runtime_error("weight " + std::to_string(result.weights[w]) + ": no query solved");
    }
    std::cout << "weight " << result.weights[w] << ": solved " << solved << "/" << result.queries
              << ", mean violation fraction " << std::fixed << std::setprecision(4)
              << fraction / static_cast<double>(solved) << ", mean length "
              << length / static_cast<double>(solved) << "\n"
              << std::defaultfloat;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || argc > 4) {
    std::cerr << "usage: label_and_sweep <scene.yaml> [group] [roadmap file]\n";
    return 2;
  }
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {  // InputError and the rest: their what() is one line
    std::cerr << "label_and_sweep: " << e.what() << "\n";
    return 1;
  }
}
