#pragma once
// A deterministic bundle of ray directions spread uniformly in solid angle over a cone.
//
// Directions are in the camera frame, around +z. Ray k of N lies on the golden-angle spiral on
// the spherical cap of half-angle θ: cos θ_k = 1 - (k + ½)(1 - cos θ)/N, azimuth k·π(3 - √5).
// Each ray thus stands for an equal share of the cap's solid angle 2π(1 - cos θ), and every
// ray is strictly inside the cone.
//
// The bundle is then reordered along a Hilbert curve of the image-plane position, so that
// consecutive rays are neighbours: a packet of kTile consecutive rays is coherent, and
// each tile carries a bounding cone that lets a caller skip all its rays at once. The order
// does not change any count over the bundle.

#include <cstddef>
#include <span>
#include <vector>

namespace privmap::kernels {

class RayBundle {
 public:
  /// Rays per tile: the widest packet Embree traces (16), so a tile fills one packet.
  static constexpr std::size_t kTile = 16;

  /// Throws std::invalid_argument unless count >= 1 and half_angle is in (0, π).
  RayBundle(std::size_t count, double half_angle);

  std::size_t size() const noexcept { return count_; }
  /// size() rounded up to a whole number of tiles; the padding lanes repeat the last ray and
  /// must be masked off (tileSize tells how many lanes of a tile are real).
  std::size_t paddedSize() const noexcept { return x_.size(); }
  std::size_t tileCount() const noexcept { return paddedSize() / kTile; }
  std::size_t tileSize(std::size_t tile) const noexcept {
    const std::size_t begin = tile * kTile;
    return count_ - begin < kTile ? count_ - begin : kTile;
  }
  double halfAngle() const noexcept { return half_angle_; }

  /// Unit directions, structure of arrays, paddedSize() entries each.
  std::span<const float> x() const noexcept { return x_; }
  std::span<const float> y() const noexcept { return y_; }
  std::span<const float> z() const noexcept { return z_; }

  /// Each tile's bounding cone: unit axis and cosine/sine of its half-angle, enlarged so that
  /// float rounding of the directions can never put a ray outside it.
  struct TileBounds {
    std::vector<double> x, y, z, cos_half, sin_half;
  };
  const TileBounds& tiles() const noexcept { return tiles_; }

 private:
  std::size_t count_;
  double half_angle_;
  std::vector<float> x_, y_, z_;
  TileBounds tiles_;
};

}  // namespace privmap::kernels
