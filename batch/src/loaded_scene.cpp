#include "privmap/batch/loaded_scene.hpp"

namespace privmap::batch {

LoadedScene LoadedScene::load(const std::filesystem::path& file) {
  LoadedScene s;
  s.scene = scenes::loadScene(file);
  s.device = std::make_shared<const kernels::EmbreeDevice>();
  s.world = scenes::buildWorld(s.scene, s.device);
  return s;
}

roadmap::ConfigurationChecker LoadedScene::checker(const std::string& group) const {
  return roadmap::ConfigurationChecker(scene.robot, scene.group(group), world.world,
                                       scene.fixed_configuration);
}

}  // namespace privmap::batch
