#pragma once
// A scene ready for work: parsed, its collision world built, checkers on demand.

#include <filesystem>
#include <memory>
#include <string>

#include "privmap/kernels/embree_device.hpp"
#include "privmap/roadmap/configuration_checker.hpp"
#include "privmap/scenes/scene.hpp"
#include "privmap/scenes/world_builder.hpp"

namespace privmap::batch {

struct LoadedScene {
  scenes::Scene scene;
  std::shared_ptr<const kernels::EmbreeDevice> device;
  scenes::SceneWorld world;

  static LoadedScene load(const std::filesystem::path& file);

  /// The validity checker of a group the scene sets up (throws InputError otherwise).
  roadmap::ConfigurationChecker checker(const std::string& group) const;
};

}  // namespace privmap::batch
