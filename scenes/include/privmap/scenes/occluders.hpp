#pragma once
// What the camera of a scene needs: its opaque geometry, its privacy spheres, and the
// visibility kernel put together from them.

#include <memory>
#include <span>
#include <vector>

#include "privmap/kernels/embree_device.hpp"
#include "privmap/kernels/occluder_scene.hpp"
#include "privmap/kernels/visibility.hpp"
#include "privmap/scenes/scene.hpp"

namespace privmap::scenes {

/// Humans, obstacles (the same world geometry the collision world is built from) and the
/// floor z = 0 when the scene has one. Throws InputError when a mesh cannot be read.
std::shared_ptr<const kernels::OccluderScene> buildOccluders(
    const Scene& scene, std::shared_ptr<const kernels::EmbreeDevice> device);

/// The scene's privacy regions (scene.regions order) as spheres.
kernels::RegionSpheres regionSpheres(const Scene& scene);

/// The visibility kernel of the scene's camera. Builds the occluders only when the settings
/// need them (rays with occlusion). Throws InputError for bad settings (e.g. zero rays).
kernels::VisibilityKernel visibilityKernel(const Scene& scene,
                                           std::shared_ptr<const kernels::EmbreeDevice> device,
                                           const kernels::VisibilitySettings& settings);

/// One kernel per camera (its cone), all over the scene's regions and sharing one occluder
/// scene (built once, when the settings need it).
std::vector<kernels::VisibilityKernel> visibilityKernels(
    const Scene& scene, std::shared_ptr<const kernels::EmbreeDevice> device,
    const kernels::VisibilitySettings& settings, std::span<const SceneCamera> cameras);

}  // namespace privmap::scenes
