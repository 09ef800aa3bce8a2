#pragma once
// Everything opaque to the camera, in one Embree scene: triangle meshes (humans, mesh
// obstacles), boxes (as their 12 exact triangles), balls (Embree sphere points, exact) and
// capped cylinders (a user geometry with an exact ray-cylinder test), plus an optional floor.
//
// The floor is the solid half-space z < h. It is not put into the BVH: whether a ray segment
// dips below a plane is one comparison, which the visibility kernel makes itself.
//
// Built once per scene; the scene is immutable and every query on it is thread-safe. Embree
// types stay inside kernels/ (the handle is an opaque pointer).

#include <cstddef>
#include <memory>
#include <optional>
#include <span>

#include "privmap/kernels/collision_primitives.hpp"
#include "privmap/kernels/triangle_scene.hpp"

namespace privmap::kernels {

class EmbreeDevice;

class OccluderScene {
 public:
  /// Copies the geometry. Throws std::invalid_argument for a bad mesh or a non-finite or
  /// negative primitive, EmbreeError if Embree fails.
  OccluderScene(std::shared_ptr<const EmbreeDevice> device, std::span<const TriangleMesh> meshes,
                std::span<const Box> boxes, std::span<const Ball> balls,
                std::span<const Cylinder> cylinders, std::optional<double> floor_height);
  ~OccluderScene();
  OccluderScene(const OccluderScene&) = delete;
  OccluderScene& operator=(const OccluderScene&) = delete;

  std::optional<double> floorHeight() const noexcept;
  /// Triangles in the BVH: the meshes' and 12 per box.
  std::size_t triangleCount() const noexcept;
  std::size_t ballCount() const noexcept;
  std::size_t cylinderCount() const noexcept;
  /// True when the BVH holds nothing (a floor alone needs no ray).
  bool emptyBvh() const noexcept;

  const EmbreeDevice& device() const noexcept;
  /// The RTCScene, as an opaque pointer for kernels/ sources.
  void* handle() const noexcept;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// The 12 triangles of a box's surface, in world coordinates (outward winding).
TriangleMesh boxMesh(const Box& box);

/// Exact distance along the ray o + t d (any non-zero d) to the first point of the solid capped
/// cylinder's surface with t in [t_min, t_max], or +infinity. Exposed for tests.
double rayCylinderHit(const Cylinder& cylinder, const Eigen::Vector3d& o, const Eigen::Vector3d& d,
                      double t_min, double t_max) noexcept;

}  // namespace privmap::kernels
