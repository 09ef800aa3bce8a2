#include <algorithm>

#include "privmap/foundation/input_error.hpp"
#include "privmap/scenes/scene.hpp"

namespace privmap::scenes {

std::vector<SceneCamera> Scene::labelCameras(const std::string& group_name,
                                             std::span<const std::string> names,
                                             const std::string& field) const {
  const SceneCamera own{std::string(kGroupCamera), group(group_name).camera, camera};
  if (names.empty()) return {own};
  std::vector<SceneCamera> out;
  for (const std::string& name : names) {
    if (std::any_of(out.begin(), out.end(), [&](const SceneCamera& c) { return c.name == name; }))
      throw InputError(field + ": camera '" + name + "' is named twice");
    if (name == kGroupCamera) {
      out.push_back(own);
      continue;
    }
    const auto it = std::find_if(cameras.begin(), cameras.end(),
                                 [&](const SceneCamera& c) { return c.name == name; });
    if (it == cameras.end()) {
      std::string known(kGroupCamera);
      for (const SceneCamera& c : cameras) known += ", " + c.name;
      throw InputError(field + ": unknown camera '" + name + "' (" + file.string() +
                       " has: " + known + ")");
    }
    out.push_back(*it);
  }
  return out;
}

}  // namespace privmap::scenes
