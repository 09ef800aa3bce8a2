// Fuzz target: scene YAML text, loaded for work as every command loads a scene (parsed, the
// collision world and occluders built), then each group's bounds and validity hash.

#include <cstddef>
#include <cstdint>
#include <memory>

#include "fuzz_support.hpp"
#include "privmap/kernels/visibility.hpp"
#include "privmap/scenes/loaded_scene.hpp"
#include "privmap/scenes/scene_hash.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace privmap;
  // One Embree device for the process, as a command keeps one.
  static const auto device = std::make_shared<const kernels::EmbreeDevice>();
  const auto file = fuzz::writeInput("scene.yaml", data, size);
  fuzz::acceptInputErrors([&] {
    const auto loaded = scenes::LoadedScene::fromScene(scenes::loadScene(file), device);
    for (const auto& group : loaded.scene.groups) {
      loaded.scene.group(group);
      scenes::validityHash(loaded.scene, group);
    }
    scenes::visibilityHash(loaded.scene, kernels::VisibilitySettings{});
  });
  return 0;
}
