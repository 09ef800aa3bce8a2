#include "privmap/kernels/cone.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "sector_math.hpp"

namespace privmap::kernels {

namespace {

// A unit vector perpendicular to the unit vector u.
Eigen::Vector3d anyPerpendicular(const Eigen::Vector3d& u) noexcept {
  const Eigen::Vector3d other =
      std::abs(u.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  return u.cross(other).normalized();
}

}  // namespace

Eigen::Vector3d closestPointInSector(const Cone& cone, const Eigen::Vector3d& p) noexcept {
  const Eigen::Vector3d v = p - cone.apex;
  const Eigen::Vector3d& u = cone.axis;
  const double along = v.dot(u);
  const Eigen::Vector3d radial = v - along * u;
  const double across = radial.norm();
  const double c = std::cos(cone.half_angle);
  const double s = std::sin(cone.half_angle);
  const double d = v.norm();
  if (along * s - across * c >= 0.0) {  // inside the angle: clip to the cap
    return d <= cone.range ? p : Eigen::Vector3d(cone.apex + v * (cone.range / d));
  }
  const Eigen::Vector3d w = across > 0.0 ? Eigen::Vector3d(radial / across) : anyPerpendicular(u);
  const Eigen::Vector3d edge = c * u + s * w;  // the sector's edge in p's meridian half-plane
  const double t = std::clamp(v.dot(edge), 0.0, cone.range);
  return cone.apex + t * edge;
}

double distanceToSector(const Cone& cone, const Eigen::Vector3d& p) noexcept {
  return (p - closestPointInSector(cone, p)).norm();
}

bool sphereMeetsSector(const Cone& cone, const Eigen::Vector3d& center, double radius) noexcept {
  const Eigen::Vector3d v = center - cone.apex;
  const detail::SectorConstants k = detail::sectorConstants(cone.half_angle, cone.range);
  return detail::ballMeetsSector(
      detail::meridian(v.x(), v.y(), v.z(), cone.axis.x(), cone.axis.y(), cone.axis.z()), k,
      radius);
}

std::size_t regionsMeetingSector(const Cone& cone, const RegionSpheres& regions,
                                 std::span<std::uint32_t> out) noexcept {
  const detail::SectorConstants k = detail::sectorConstants(cone.half_angle, cone.range);
  const double ax = cone.apex.x(), ay = cone.apex.y(), az = cone.apex.z();
  const double ux = cone.axis.x(), uy = cone.axis.y(), uz = cone.axis.z();
  std::size_t count = 0;
  for (std::size_t i = 0; i < regions.size(); ++i) {
    const auto m =
        detail::meridian(regions.x[i] - ax, regions.y[i] - ay, regions.z[i] - az, ux, uy, uz);
    out[count] = static_cast<std::uint32_t>(i);
    count += detail::ballMeetsSector(m, k, regions.r[i]) ? 1 : 0;  // branch-free compaction
  }
  return count;
}

}  // namespace privmap::kernels
