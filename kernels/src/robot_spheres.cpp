#include "privmap/kernels/robot_spheres.hpp"

namespace privmap::kernels {

void placeSpheres(const LinkSpheres& spheres, const Eigen::Isometry3d* link_poses,
                  WorldSpheres& out) noexcept {
  const std::size_t n = spheres.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Isometry3d& pose = link_poses[spheres.link[i]];
    const Eigen::Vector3d p = pose.linear() * spheres.center[i] + pose.translation();
    out.x[i] = p.x();
    out.y[i] = p.y();
    out.z[i] = p.z();
    out.r[i] = spheres.radius[i];
  }
}

std::int64_t firstOverlappingPair(const WorldSpheres& spheres,
                                  std::span<const SpherePair> pairs) noexcept {
  const double* x = spheres.x.data();
  const double* y = spheres.y.data();
  const double* z = spheres.z.data();
  const double* r = spheres.r.data();
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const std::uint32_t a = pairs[k].a;
    const std::uint32_t b = pairs[k].b;
    const double dx = x[a] - x[b];
    const double dy = y[a] - y[b];
    const double dz = z[a] - z[b];
    const double reach = r[a] + r[b];
    if (dx * dx + dy * dy + dz * dz < reach * reach) return static_cast<std::int64_t>(k);
  }
  return -1;
}

}  // namespace privmap::kernels
