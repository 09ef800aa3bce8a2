#pragma once
// A scene, the checker of one of its groups, and configuration rows read for that group:
// what every per-row inspection starts from.

#include <filesystem>
#include <string>
#include <vector>

#include "privmap/scenes/loaded_scene.hpp"

namespace privmap::batch {

struct GroupRows {
  scenes::LoadedScene loaded;
  roadmap::ConfigurationChecker checker;
  std::vector<std::vector<double>> rows;

  static GroupRows load(const std::filesystem::path& scene, const std::string& group,
                        const std::filesystem::path& configs);
  /// Forward kinematics of row r into ws.link_poses; returns the group's camera pose.
  roadmap::CameraPose place(std::size_t r, roadmap::ConfigurationChecker::Workspace& ws) const;
};

}  // namespace privmap::batch
