#pragma once
// Internal to kernels/: the sphere-vs-sector test written out on scalars, shared by the
// public cone functions and the visibility kernel's per-pose cull.

#include <cmath>

namespace privmap::kernels::detail {

/// The cone's per-shape constants, computed once.
struct SectorConstants {
  double cos_half = 1.0;
  double sin_half = 0.0;
  double range = 0.0;
};

inline SectorConstants sectorConstants(double half_angle, double range) noexcept {
  return {std::cos(half_angle), std::sin(half_angle), range};
}

/// Meridian coordinates of v (a point relative to the apex) against the unit axis u:
/// along = v·u, across = |v × u| >= 0. The cross product keeps `across` accurate near the axis,
/// where sqrt(|v|² - along²) would cancel.
struct Meridian {
  double along, across, dist2;
};

inline Meridian meridian(double vx, double vy, double vz, double ux, double uy,
                         double uz) noexcept {
  const double cx = vy * uz - vz * uy;
  const double cy = vz * ux - vx * uz;
  const double cz = vx * uy - vy * ux;
  return {vx * ux + vy * uy + vz * uz, std::sqrt(cx * cx + cy * cy + cz * cz),
          vx * vx + vy * vy + vz * vz};
}

/// Whether the ball of radius rho around the point with meridian coordinates m meets the
/// sector. s >= 0 means inside the angle, where only the cap can be far; outside it the closest
/// part of the sector is the edge segment [0, R] at angle α, parametrised by t: the apex
/// (t <= 0), the rim (t >= R) or the segment between. Every case is evaluated and one is picked
/// with bitwise logic, so that a loop over many balls has no branch and vectorises.
inline bool ballMeetsSector(const Meridian& m, const SectorConstants& k, double rho) noexcept {
  const double s = m.along * k.sin_half - m.across * k.cos_half;
  const double t = m.along * k.cos_half + m.across * k.sin_half;
  const double reach = k.range + rho;
  const double rho2 = rho * rho;
  const double rim2 = m.dist2 - 2.0 * k.range * t + k.range * k.range;  // |v - R e|²
  const bool in_angle = m.dist2 <= reach * reach;
  const bool by_apex = t <= 0.0;
  const bool by_rim = !by_apex & (t >= k.range);
  const bool by_edge = !by_apex & !by_rim;
  const bool off_angle =
      (by_apex & (m.dist2 <= rho2)) | (by_rim & (rim2 <= rho2)) | (by_edge & (-s <= rho));
  const bool inside = s >= 0.0;
  return (inside & in_angle) | (!inside & off_angle);
}

}  // namespace privmap::kernels::detail
