#include "privmap/kernels/collision_world.hpp"

namespace privmap::kernels {

namespace {

template <typename Primitive, typename Test>
std::int32_t firstHit(const std::vector<Primitive>& items, Test test) noexcept {
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (test(items[i])) return static_cast<std::int32_t>(i);
  }
  return -1;
}

}  // namespace

ObstacleHit firstObstacleHit(const CollisionWorld& world, const Eigen::Vector3d& center,
                             double radius, bool check_floor) noexcept {
  // Cheapest and most often hit first: the floor, then the analytic primitives, then the BVH.
  if (check_floor && world.floor_height && center.z() - radius < *world.floor_height) {
    return {ObstacleKind::Floor, 0};
  }
  if (const auto i =
          firstHit(world.boxes, [&](const Box& b) { return sphereOverlapsBox(center, radius, b); });
      i >= 0) {
    return {ObstacleKind::Box, i};
  }
  if (const auto i = firstHit(world.balls,
                              [&](const Ball& b) { return sphereOverlapsBall(center, radius, b); });
      i >= 0) {
    return {ObstacleKind::Ball, i};
  }
  if (const auto i =
          firstHit(world.cylinders,
                   [&](const Cylinder& c) { return sphereOverlapsCylinder(center, radius, c); });
      i >= 0) {
    return {ObstacleKind::Cylinder, i};
  }
  if (world.meshes) {
    if (const int i = world.meshes->meshOverlappingSphere(center, radius); i >= 0) {
      return {ObstacleKind::Mesh, static_cast<std::int32_t>(i)};
    }
  }
  return {};
}

}  // namespace privmap::kernels
