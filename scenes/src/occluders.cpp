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

kernels::VisibilityKernel visibilityKernel(const Scene& scene,
                                           std::shared_ptr<const kernels::EmbreeDevice> device,
                                           const kernels::VisibilitySettings& settings) {
  if (settings.rays == 0) throw InputError("visibility: --rays must be at least 1");
  const bool needs_occluders =
      settings.model == kernels::VisibilityModel::Rays && settings.occlusion;
  try {
    return kernels::VisibilityKernel(
        regionSpheres(scene), scene.camera.halfAngle(), scene.camera.range, settings,
        needs_occluders ? buildOccluders(scene, std::move(device)) : nullptr);
  } catch (const std::invalid_argument& e) {
    throw InputError(scene.file.string() + ": " + e.what());
  }
}

}  // namespace privmap::scenes
