#pragma once
// The cameras of one labelling put together (docs/cameras.md): the scene's cameras by name,
// a visibility kernel for each (their cones; one occluder scene shared), and the labeller that
// looks through them all. Every stage that labels motions for a label file builds it from the
// file's camera names, so connections and trajectories are labelled as the roadmap was.

#include <memory>
#include <span>
#include <string>
#include <vector>

#include "privmap/foundation/content_hash.hpp"
#include "privmap/labels/edge_labeller.hpp"
#include "privmap/scenes/loaded_scene.hpp"

namespace privmap::batch {

class LabelRig {
 public:
  /// `cameras`: names as scenes::Scene::labelCameras takes them (empty or {"camera"}: the
  /// group's own camera). `checker` must outlive the rig. Throws InputError naming `field` for
  /// an unknown camera, and for more than kMaxLabelCameras.
  LabelRig(const scenes::LoadedScene& scene, const roadmap::ConfigurationChecker& checker,
           const kernels::VisibilitySettings& settings, std::span<const std::string> cameras,
           double resolution, const std::string& field = "cameras");

  const EdgeLabeller& labeller() const noexcept { return *labeller_; }
  const std::vector<scenes::SceneCamera>& cameras() const noexcept { return cameras_; }
  /// The names a label file keeps, in label order.
  std::vector<std::string> cameraNames() const;
  /// scenes::visibilityHash of the scene, the settings and these cameras.
  const ContentHash& visibilityHash() const noexcept { return visibility_hash_; }

 private:
  std::vector<scenes::SceneCamera> cameras_;
  std::vector<kernels::VisibilityKernel> kernels_;
  std::unique_ptr<EdgeLabeller> labeller_;
  ContentHash visibility_hash_;
};

}  // namespace privmap::batch
