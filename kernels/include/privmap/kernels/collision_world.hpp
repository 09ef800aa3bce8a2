#pragma once
// Everything a robot sphere can hit, as flat arrays, plus the sphere-vs-world query.

#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "privmap/kernels/collision_primitives.hpp"
#include "privmap/kernels/triangle_scene.hpp"

namespace privmap::kernels {

struct CollisionWorld {
  std::vector<Box> boxes;
  std::vector<Ball> balls;
  std::vector<Cylinder> cylinders;
  std::shared_ptr<const TriangleScene> meshes;  ///< may be null (no mesh obstacles)
  std::optional<double> floor_height;           ///< the plane z = h, solid below
};

enum class ObstacleKind : std::uint8_t { None, Box, Ball, Cylinder, Mesh, Floor };

/// Which obstacle a sphere hit: kind and index within that kind's array (mesh index for Mesh,
/// 0 for Floor).
struct ObstacleHit {
  ObstacleKind kind = ObstacleKind::None;
  std::int32_t index = -1;
  explicit operator bool() const noexcept { return kind != ObstacleKind::None; }
};

/// The first obstacle the sphere penetrates, in the order floor, boxes, balls, cylinders, meshes.
/// check_floor = false skips the floor (for links that rest on it, like wheels).
ObstacleHit firstObstacleHit(const CollisionWorld& world, const Eigen::Vector3d& center,
                             double radius, bool check_floor = true) noexcept;

}  // namespace privmap::kernels
