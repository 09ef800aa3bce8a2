#pragma once
// A scene ready for work: parsed, its collision world built, checkers on demand.

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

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
  /// A scene made in memory (a crowd added to an environment), on an existing Embree device.
  static LoadedScene fromScene(scenes::Scene scene,
                               std::shared_ptr<const kernels::EmbreeDevice> device);

  /// The validity checker of a group the scene sets up (throws InputError otherwise).
  roadmap::ConfigurationChecker checker(const std::string& group) const;
};

/// A scene, the checker of one of its groups, and configuration rows read for that group:
/// what every per-row inspection starts from.
struct GroupRows {
  LoadedScene loaded;
  roadmap::ConfigurationChecker checker;
  std::vector<std::vector<double>> rows;

  static GroupRows load(const std::filesystem::path& scene, const std::string& group,
                        const std::filesystem::path& configs);

  /// Forward kinematics of row r into ws.link_poses; returns the group's camera pose.
  roadmap::CameraPose place(std::size_t r, roadmap::ConfigurationChecker::Workspace& ws) const;
};

}  // namespace privmap::batch
