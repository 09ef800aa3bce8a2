#pragma once
// Internal to the visibility kernel: the per-ray arithmetic that the tile loop (tile_loops.cpp),
// the second stage (kernel.cpp) and the exhaustive reference (exhaustive.cpp) share, so that
// they agree bit for bit. Every file that includes this header must be compiled with the same
// floating-point options (-ffp-contract=off: no FMA that one file gets and another not; see
// kernels/CMakeLists.txt). The AVX-512 loops (avx512.cpp) spell the same operations out in
// intrinsics, in the same order, and never include this header (see tile_job.hpp).
//
// In an anonymous namespace: each file gets its own copy, so no two files (or ISA flags) ever
// share one out-of-line definition.

#include <Eigen/Core>
#include <cmath>

#include "privmap/kernels/occluder_scene.hpp"
#include "visibility/tile_job.hpp"

namespace privmap::kernels::detail {
namespace {

// The ray's downward slope for the floor test: max(0, -dz), dz its world z component.
inline float downSlope(const Slope& slope, float ux, float uy, float uz) noexcept {
  const float down = -(slope.r0 * ux + slope.r1 * uy + slope.r2 * uz);
  return down > 0.0f ? down : 0.0f;
}

inline FloatPose floatPose(const Eigen::Vector3d& apex, const Eigen::Matrix3d& frame) noexcept {
  FloatPose pose;
  for (int i = 0; i < 3; ++i) {
    pose.o[i] = static_cast<float>(apex[i]);
    for (int j = 0; j < 3; ++j) pose.f[i][j] = static_cast<float>(frame(i, j));
  }
  return pose;
}

// The world direction of the camera-frame direction u.
inline void worldDirection(const FloatPose& pose, float ux, float uy, float uz, float& x, float& y,
                           float& z) noexcept {
  const auto& f = pose.f;
  x = f[0][0] * ux + f[0][1] * uy + f[0][2] * uz;
  y = f[1][0] * ux + f[1][1] * uy + f[1][2] * uz;
  z = f[2][0] * ux + f[2][1] * uy + f[2][2] * uz;
}

inline Slope slopeOf(const FloatPose& pose) noexcept {
  return {pose.f[2][0], pose.f[2][1], pose.f[2][2]};
}

// The reach of rays from `apex`: the range, and the floor of `opaque` (null: nothing opaque).
inline Reach reachFrom(const Eigen::Vector3d& apex, double range,
                       const OccluderScene* opaque) noexcept {
  Reach reach{static_cast<float>(range), kInfF};
  if (opaque && opaque->floorHeight())
    reach.above = static_cast<float>(apex.z() - *opaque->floorHeight());
  return reach;
}

// Entry distance t of the unit ray u (camera frame, from the apex) into the sphere with
// camera-frame centre c and q = |c|² - ρ², and whether it counts: it enters, before the range
// and the floor. One formula for every path (tile loop, second stage, exhaustive reference), so
// they agree bit for bit. Bitwise & and | (not && and ||) keep the tile loop branch-free, so it
// vectorises.
inline bool sphereEntry(float ux, float uy, float uz, float cx, float cy, float cz, float q,
                        const Reach& reach, float down, float& t) noexcept {
  const float b = ux * cx + uy * cy + uz * cz;
  const float disc = b * b - q;
  const float root = std::sqrt(disc > 0.0f ? disc : 0.0f);
  const bool inside = q <= 0.0f;  // the apex is in the sphere: entered at once
  t = inside ? 0.0f : b - root;
  return (inside | ((b > 0.0f) & (disc >= 0.0f))) & (t < reach.range) & (t * down <= reach.above);
}

}  // namespace
}  // namespace privmap::kernels::detail
