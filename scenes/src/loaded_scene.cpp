#include "privmap/scenes/loaded_scene.hpp"

#include "privmap/scenes/scene_hash.hpp"

namespace privmap::scenes {

LoadedScene LoadedScene::load(const std::filesystem::path& file) {
  return fromScene(loadScene(file), std::make_shared<const kernels::EmbreeDevice>());
}

LoadedScene LoadedScene::fromScene(Scene scene,
                                   std::shared_ptr<const kernels::EmbreeDevice> device) {
  LoadedScene s;
  s.scene = std::move(scene);
  s.device = std::move(device);
  s.world = buildWorld(s.scene, s.device);
  return s;
}

roadmap::ConfigurationChecker LoadedScene::checker(const std::string& group) const {
  return roadmap::ConfigurationChecker(scene.robot, scene.group(group), world.world,
                                       scene.fixed_configuration);
}

roadmap::Roadmap loadRoadmapFor(const std::filesystem::path& file, const LoadedScene& scene,
                                const std::string& group) {
  roadmap::Roadmap r = roadmap::loadRoadmap(file);
  roadmap::requireRoadmapMatches(r, file.string(), validityHash(scene.scene, group),
                                 scene.scene.file.string(), group);
  return r;
}

}  // namespace privmap::scenes
