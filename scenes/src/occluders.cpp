#include "privmap/scenes/occluders.hpp"

#include <stdexcept>

#include "privmap/foundation/input_error.hpp"
#include "privmap/scenes/world_builder.hpp"

namespace privmap::scenes {

std::shared_ptr<const kernels::OccluderScene> buildOccluders(
    const Scene& scene, std::shared_ptr<const kernels::EmbreeDevice> device) {
  const SceneGeometry g = sceneGeometry(scene);
  return std::make_shared<const kernels::OccluderScene>(
      std::move(device), g.meshes, g.boxes, g.balls, g.cylinders,
      scene.floor ? std::optional<double>(0.0) : std::nullopt);
}

kernels::RegionSpheres regionSpheres(const Scene& scene) {
  kernels::RegionSpheres spheres;
  for (const PrivacyRegion& r : scene.regions) spheres.add(r.center, r.radius);
  return spheres;
}

std::vector<kernels::VisibilityKernel> visibilityKernels(
    const Scene& scene, std::shared_ptr<const kernels::EmbreeDevice> device,
    const kernels::VisibilitySettings& settings, std::span<const SceneCamera> cameras) {
  if (settings.rays == 0) throw InputError("visibility: --rays must be at least 1");
  const bool needs_occluders =
      settings.model == kernels::VisibilityModel::Rays && settings.occlusion;
  const auto occluders = needs_occluders ? buildOccluders(scene, std::move(device)) : nullptr;
  std::vector<kernels::VisibilityKernel> kernels;
  kernels.reserve(cameras.size());
  try {
    for (const SceneCamera& c : cameras)
      kernels.emplace_back(regionSpheres(scene), c.spec.halfAngle(), c.spec.range, settings,
                           occluders);
  } catch (const std::invalid_argument& e) {
    throw InputError(scene.file.string() + ": " + e.what());
  }
  return kernels;
}

kernels::VisibilityKernel visibilityKernel(const Scene& scene,
                                           std::shared_ptr<const kernels::EmbreeDevice> device,
                                           const kernels::VisibilitySettings& settings) {
  const SceneCamera own{std::string(kGroupCamera), {}, scene.camera};
  return std::move(visibilityKernels(scene, std::move(device), settings, {&own, 1}).front());
}

}  // namespace privmap::scenes
