#pragma once
// Static triangle meshes (humans, obstacle meshes) in one Embree BVH.
//
// Built once per scene; queries are const and thread-safe. The same scene serves collision
// (sphere point queries here) and, later, visibility rays.
//
// Meshes are surfaces, not solids: a sphere wholly inside a closed mesh, touching none of its
// triangles, does not overlap it. Callers that need solid interiors must model them some other
// way (e.g. with boxes, or with spheres large enough to reach the surface).

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

namespace privmap::kernels {

class EmbreeDevice;

/// One triangle mesh in world coordinates.
struct TriangleMesh {
  std::vector<Eigen::Vector3f> vertices;
  std::vector<std::array<std::uint32_t, 3>> triangles;
};

class TriangleScene {
 public:
  /// Builds the BVH over all meshes; mesh i gets Embree geometry id i.
  /// Throws std::invalid_argument for an out-of-range vertex index, EmbreeError on failure.
  TriangleScene(std::shared_ptr<const EmbreeDevice> device, std::span<const TriangleMesh> meshes);
  ~TriangleScene();
  TriangleScene(const TriangleScene&) = delete;
  TriangleScene& operator=(const TriangleScene&) = delete;

  std::size_t meshCount() const noexcept;
  std::size_t triangleCount() const noexcept;

  /// Index of a mesh the sphere penetrates (exact sphere-triangle test, in double precision on
  /// the stored float vertices), or -1 if none. Stops at the first overlap found, which need
  /// not be the lowest index. Thread-safe.
  int meshOverlappingSphere(const Eigen::Vector3d& center, double radius) const noexcept;

  /// Axis-aligned bounds of mesh i's triangles (its vertices referenced by a triangle):
  /// min x, y, z, max x, y, z, exactly the stored float values. Empty meshes get an empty box
  /// (min +inf, max -inf).
  std::array<double, 6> meshBounds(std::size_t mesh) const noexcept;

  /// The RTCScene, as an opaque pointer for kernels/ sources.
  void* handle() const noexcept;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace privmap::kernels
