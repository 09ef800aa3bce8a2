#include "privmap/batch/loaded_scene.hpp"

#include "privmap/batch/config_csv.hpp"
#include "privmap/kernels/kinematic_tree.hpp"

namespace privmap::batch {

LoadedScene LoadedScene::load(const std::filesystem::path& file) {
  return fromScene(scenes::loadScene(file), std::make_shared<const kernels::EmbreeDevice>());
}

LoadedScene LoadedScene::fromScene(scenes::Scene scene,
                                   std::shared_ptr<const kernels::EmbreeDevice> device) {
  LoadedScene s;
  s.scene = std::move(scene);
  s.device = std::move(device);
  s.world = scenes::buildWorld(s.scene, s.device);
  return s;
}

roadmap::ConfigurationChecker LoadedScene::checker(const std::string& group) const {
  return roadmap::ConfigurationChecker(scene.robot, scene.group(group), world.world,
                                       scene.fixed_configuration);
}

GroupRows GroupRows::load(const std::filesystem::path& scene, const std::string& group,
                          const std::filesystem::path& configs) {
  LoadedScene loaded = LoadedScene::load(scene);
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
