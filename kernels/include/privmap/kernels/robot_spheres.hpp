#pragma once
// Robot collision spheres: placing them in the world and testing pairs of them.

#include <Eigen/Geometry>
#include <cstdint>
#include <span>
#include <vector>

namespace privmap::kernels {

/// Collision spheres in their links' frames, structure of arrays.
struct LinkSpheres {
  std::vector<std::int32_t> link;
  std::vector<Eigen::Vector3d> center;
  std::vector<double> radius;
  std::size_t size() const noexcept { return link.size(); }
};

/// Sphere centres in the world frame (one entry per LinkSpheres entry), structure of arrays.
struct WorldSpheres {
  std::vector<double> x, y, z, r;
  void resize(std::size_t n) {
    x.resize(n);
    y.resize(n);
    z.resize(n);
    r.resize(n);
  }
};

/// Transforms every sphere by its link's pose. out must already have spheres.size() entries.
void placeSpheres(const LinkSpheres& spheres, const Eigen::Isometry3d* link_poses,
                  WorldSpheres& out) noexcept;

/// A pair of sphere indices to test against each other.
struct SpherePair {
  std::uint32_t a;
  std::uint32_t b;
};

/// Index into pairs of the first pair whose spheres penetrate each other, or -1.
std::int64_t firstOverlappingPair(const WorldSpheres& spheres,
                                  std::span<const SpherePair> pairs) noexcept;

}  // namespace privmap::kernels
