#include "privmap/labels/label_rig.hpp"

#include "privmap/foundation/input_error.hpp"
#include "privmap/scenes/occluders.hpp"
#include "privmap/scenes/scene_hash.hpp"

namespace privmap::batch {

LabelRig::LabelRig(const scenes::LoadedScene& scene, const roadmap::ConfigurationChecker& checker,
                   const kernels::VisibilitySettings& settings,
                   std::span<const std::string> cameras, double resolution,
                   const std::string& field)
    : cameras_(scene.scene.labelCameras(checker.group().name, cameras, field)) {
  if (cameras_.size() > kMaxLabelCameras)
    throw InputError(field + ": " + std::to_string(cameras_.size()) + " cameras; at most " +
                     std::to_string(kMaxLabelCameras) + " label together");
  kernels_ = scenes::visibilityKernels(scene.scene, scene.device, settings, cameras_);
  std::vector<LabelCamera> looking;
  for (std::size_t c = 0; c < cameras_.size(); ++c)
    looking.push_back({cameras_[c].name, cameras_[c].mount, &kernels_[c]});
  labeller_ = std::make_unique<EdgeLabeller>(checker, std::move(looking), resolution);
  visibility_hash_ = scenes::visibilityHash(scene.scene, settings, cameras_);
}

std::vector<std::string> LabelRig::cameraNames() const {
  std::vector<std::string> names;
  for (const scenes::SceneCamera& c : cameras_) names.push_back(c.name);
  return names;
}

}  // namespace privmap::batch
