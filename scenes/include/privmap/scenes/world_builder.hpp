#pragma once
// Turns a scene into the flat collision world the kernels test against, and remembers
// which scene object each world entry came from (for messages).

#include <memory>
#include <string>
#include <vector>

#include "privmap/kernels/collision_world.hpp"
#include "privmap/kernels/embree_device.hpp"
#include "privmap/scenes/scene.hpp"

namespace privmap::scenes {

/// A scene's obstacles and humans as kernel primitives and world-space meshes (mesh obstacles
/// first, then one mesh per human), each with the name messages use. The one place scene
/// poses become world geometry: the collision world and the camera's occluders both start here.
struct SceneGeometry {
  std::vector<kernels::Box> boxes;
  std::vector<kernels::Ball> balls;
  std::vector<kernels::Cylinder> cylinders;
  std::vector<kernels::TriangleMesh> meshes;
  std::vector<std::string> box_names, ball_names, cylinder_names, mesh_names;
};

/// Throws InputError when a mesh cannot be read.
SceneGeometry sceneGeometry(const Scene& scene);

struct SceneWorld {
  std::shared_ptr<const kernels::CollisionWorld> world;
  std::vector<std::string> box_names, ball_names, cylinder_names, mesh_names;
  std::size_t triangle_count = 0;

  /// "obstacle 'counter'", "human 'customer'", "the floor".
  std::string describe(const kernels::ObstacleHit& hit) const;
};

/// Primitives stay analytic; mesh obstacles and humans become one Embree triangle scene.
SceneWorld buildWorld(const Scene& scene, std::shared_ptr<const kernels::EmbreeDevice> device);

}  // namespace privmap::scenes
