#pragma once
// A scene ready for work: parsed, its collision world built, checkers on demand; and the
// roadmap files that belong to it.

#include <filesystem>
#include <memory>
#include <string>

#include "privmap/kernels/embree_device.hpp"
#include "privmap/roadmap/configuration_checker.hpp"
#include "privmap/roadmap/roadmap_file.hpp"
#include "privmap/scenes/scene.hpp"
#include "privmap/scenes/world_builder.hpp"

namespace privmap::scenes {

struct LoadedScene {
  Scene scene;
  std::shared_ptr<const kernels::EmbreeDevice> device;
  SceneWorld world;

  static LoadedScene load(const std::filesystem::path& file);
  /// A scene made in memory (a crowd added to an environment), on an existing Embree device.
  static LoadedScene fromScene(Scene scene, std::shared_ptr<const kernels::EmbreeDevice> device);

  /// The validity checker of a group the scene sets up (throws InputError otherwise).
  roadmap::ConfigurationChecker checker(const std::string& group) const;
};

/// roadmap::loadRoadmap, then refuses (InputError naming both files) a roadmap that was not
/// built for `group` of this scene as it is now.
roadmap::Roadmap loadRoadmapFor(const std::filesystem::path& file, const LoadedScene& scene,
                                const std::string& group);

}  // namespace privmap::scenes
