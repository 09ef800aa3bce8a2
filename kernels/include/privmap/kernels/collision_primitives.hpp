#pragma once
// Exact overlap tests between a robot collision sphere and obstacle primitives.
//
// "Overlap" means penetration: the distance from the sphere centre to the primitive is
// strictly less than the radius. Touching is free, so a robot resting on a surface is valid.

#include <Eigen/Geometry>

namespace privmap::kernels {

/// Oriented box; world_to_local is the inverse of its pose, cached for the tests.
struct Box {
  Eigen::Isometry3d world_to_local = Eigen::Isometry3d::Identity();
  Eigen::Vector3d half_extents = Eigen::Vector3d::Zero();
};

struct Ball {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  double radius = 0.0;
};

/// Capped cylinder along its local z axis, centred at its local origin.
struct Cylinder {
  Eigen::Isometry3d world_to_local = Eigen::Isometry3d::Identity();
  double radius = 0.0;
  double half_length = 0.0;
};

Box makeBox(const Eigen::Isometry3d& pose, const Eigen::Vector3d& size);
Cylinder makeCylinder(const Eigen::Isometry3d& pose, double radius, double length);

bool sphereOverlapsBox(const Eigen::Vector3d& c, double r, const Box& box) noexcept;
bool sphereOverlapsBall(const Eigen::Vector3d& c, double r, const Ball& ball) noexcept;
bool sphereOverlapsCylinder(const Eigen::Vector3d& c, double r, const Cylinder& cyl) noexcept;

/// Closest point of triangle (a, b, c) to p (Ericson, Real-Time Collision Detection, 5.1.5).
Eigen::Vector3d closestPointOnTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                       const Eigen::Vector3d& b, const Eigen::Vector3d& c) noexcept;

bool sphereOverlapsTriangle(const Eigen::Vector3d& center, double r, const Eigen::Vector3d& a,
                            const Eigen::Vector3d& b, const Eigen::Vector3d& c) noexcept;

}  // namespace privmap::kernels
