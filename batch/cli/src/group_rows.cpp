#include "privmap/cli/group_rows.hpp"

#include "privmap/cli/config_csv.hpp"
#include "privmap/kernels/kinematic_tree.hpp"

namespace privmap::batch {

GroupRows GroupRows::load(const std::filesystem::path& scene, const std::string& group,
                          const std::filesystem::path& configs) {
  scenes::LoadedScene loaded = scenes::LoadedScene::load(scene);
  roadmap::ConfigurationChecker checker = loaded.checker(group);
  auto rows = readConfigurations(configs, *loaded.scene.robot, checker.group());
  return {std::move(loaded), std::move(checker), std::move(rows)};
}

roadmap::CameraPose GroupRows::place(std::size_t r,
                                     roadmap::ConfigurationChecker::Workspace& ws) const {
  checker.toFull(rows[r], ws.full);
  kernels::forwardKinematics(loaded.scene.robot->tree(), ws.full.data(), ws.link_poses.data());
  return roadmap::cameraPose(checker.group().camera, ws.link_poses.data());
}

}  // namespace privmap::batch
