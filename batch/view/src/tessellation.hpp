#pragma once
// Triangle meshes of the shapes a viewer draws (boxes, spheres, cylinders, the camera's
// sector), with outward-facing counter-clockwise triangles.

#include <Eigen/Geometry>

#include "privmap/kernels/triangle_scene.hpp"

namespace privmap::view::detail {

/// A box of full extents `size` centred at the origin of `pose`.
kernels::TriangleMesh boxMesh(const Eigen::Vector3d& size, const Eigen::Isometry3d& pose);
/// A UV sphere of `rings` × 2·`rings` quads.
kernels::TriangleMesh sphereMesh(const Eigen::Vector3d& center, double radius, int rings = 12);
/// A capped cylinder along local z, centred at the origin of `pose`.
kernels::TriangleMesh cylinderMesh(double radius, double length, const Eigen::Isometry3d& pose,
                                   int sides = 24);
/// The spherical sector {p : |p| <= range, angle(p, +z) <= half_angle}: a cone from the apex at
/// the origin closed by a spherical cap.
kernels::TriangleMesh sectorMesh(double half_angle, double range, int sides = 32, int rings = 4);

/// Appends `part` to `mesh`.
void append(kernels::TriangleMesh& mesh, const kernels::TriangleMesh& part);

}  // namespace privmap::view::detail
