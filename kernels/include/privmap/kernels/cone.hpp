#pragma once
// The camera's visible volume, a spherical sector, and the exact test of privacy spheres
// against it (the analytic visibility model and the cull in front of the ray model).
//
// The sector of a cone (apex a, unit axis u, half-angle α, range R) is
//   S = {p : |p - a| <= R, angle(p - a, u) <= α},
// a cone capped by the sphere of radius R around the apex. S is rotationally symmetric about
// its axis, so the point of S closest to a query point lies in the query's meridian half-plane,
// where S is a 2-D circular sector; the distance is the distance to that sector: to the cap
// inside the angle, and outside it to the edge segment from the apex to the cap's rim.

#include <Eigen/Core>
#include <cstdint>
#include <span>
#include <vector>

namespace privmap::kernels {

struct Cone {
  Eigen::Vector3d apex = Eigen::Vector3d::Zero();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  ///< unit
  double half_angle = 0.0;                          ///< radians, in (0, π)
  double range = 0.0;                               ///< metres, > 0
};

/// Euclidean distance from p to the sector (0 inside it).
double distanceToSector(const Cone& cone, const Eigen::Vector3d& p) noexcept;

/// The point of the sector closest to p (p itself inside).
Eigen::Vector3d closestPointInSector(const Cone& cone, const Eigen::Vector3d& p) noexcept;

/// Whether the closed ball (center, radius) and the sector share a point, i.e. whether the
/// ball's centre is within `radius` of the sector. Covers the apex inside the ball, the ball
/// beside the cone's side surface, and the ball meeting only the spherical cap.
bool sphereMeetsSector(const Cone& cone, const Eigen::Vector3d& center, double radius) noexcept;

/// Privacy spheres, structure of arrays (index = region index in the scene).
struct RegionSpheres {
  std::vector<double> x, y, z, r;

  std::size_t size() const noexcept { return x.size(); }
  void add(const Eigen::Vector3d& center, double radius) {
    x.push_back(center.x());
    y.push_back(center.y());
    z.push_back(center.z());
    r.push_back(radius);
  }
  Eigen::Vector3d center(std::size_t i) const noexcept { return {x[i], y[i], z[i]}; }
};

/// Writes the indices (ascending) of the regions whose spheres meet the sector to `out`
/// (which must hold regions.size() entries) and returns how many. No allocation.
std::size_t regionsMeetingSector(const Cone& cone, const RegionSpheres& regions,
                                 std::span<std::uint32_t> out) noexcept;

}  // namespace privmap::kernels
