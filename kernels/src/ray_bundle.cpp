#include "privmap/kernels/ray_bundle.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <numeric>
#include <stdexcept>
#include <string>
#include <utility>

namespace privmap::kernels {

namespace {

// Position of the cell (x, y) of a 2^16 x 2^16 grid along the Hilbert curve. Unlike a Z-order
// curve it never jumps: cells next on the curve are next to each other in the plane, so any
// run of consecutive rays is a compact patch of the image.
std::uint64_t hilbertIndex(std::uint32_t x, std::uint32_t y) noexcept {
  constexpr std::uint32_t kSide = 1u << 16;
  std::uint64_t d = 0;
  for (std::uint32_t s = kSide / 2; s > 0; s /= 2) {
    const std::uint32_t rx = (x & s) ? 1u : 0u;
    const std::uint32_t ry = (y & s) ? 1u : 0u;
    d += static_cast<std::uint64_t>(s) * s * ((3u * rx) ^ ry);
    if (ry == 0) {  // rotate the quadrant so the sub-curve joins its neighbours
      if (rx == 1) {
        x = kSide - 1 - x;
        y = kSide - 1 - y;
      }
      std::swap(x, y);
    }
  }
  return d;
}

// 16-bit quantisation of a coordinate in [-extent, extent].
std::uint32_t quantise(double v, double extent) noexcept {
  const double unit = std::clamp((v / extent + 1.0) * 0.5, 0.0, 1.0);
  return static_cast<std::uint32_t>(std::lround(unit * 65535.0));
}

}  // namespace

RayBundle::RayBundle(std::size_t count, double half_angle)
    : count_(count), half_angle_(half_angle) {
  if (count == 0) throw std::invalid_argument("RayBundle: the bundle needs at least one ray");
  if (!(half_angle > 0.0 && half_angle < std::numbers::pi)) {
    throw std::invalid_argument("RayBundle: half-angle must be in (0, pi), got " +
                                std::to_string(half_angle));
  }
  const double golden = std::numbers::pi * (3.0 - std::sqrt(5.0));
  const double one_minus_cos = 1.0 - std::cos(half_angle);
  const double n = static_cast<double>(count);
  std::vector<Eigen::Vector3d> dirs(count);
  for (std::size_t k = 0; k < count; ++k) {
    const double kd = static_cast<double>(k);
    const double cos_t = 1.0 - (kd + 0.5) * one_minus_cos / n;
    const double sin_t = std::sqrt(std::max(0.0, 1.0 - cos_t * cos_t));
    const double phi = std::fmod(kd * golden, 2.0 * std::numbers::pi);
    dirs[k] = {sin_t * std::cos(phi), sin_t * std::sin(phi), cos_t};
  }

  // Hilbert order of the image-plane position (the directions' x, y), ties by spiral index.
  const double extent = half_angle < std::numbers::pi / 2 ? std::sin(half_angle) : 1.0;
  std::vector<std::uint64_t> code(count);
  for (std::size_t k = 0; k < count; ++k) {
    code[k] = hilbertIndex(quantise(dirs[k].x(), extent), quantise(dirs[k].y(), extent));
  }
  std::vector<std::size_t> order(count);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return code[a] != code[b] ? code[a] < code[b] : a < b;
  });

  const std::size_t padded = (count + kTile - 1) / kTile * kTile;
  x_.resize(padded);
  y_.resize(padded);
  z_.resize(padded);
  for (std::size_t i = 0; i < padded; ++i) {
    const Eigen::Vector3d& d = dirs[order[std::min(i, count - 1)]];
    x_[i] = static_cast<float>(d.x());
    y_[i] = static_cast<float>(d.y());
    z_[i] = static_cast<float>(d.z());
  }

  // Tile bounds from the stored (float) directions, plus a margin for their rounding.
  constexpr double kMargin = 1e-5;  // radians; float directions are good to ~1e-7
  const std::size_t tiles = padded / kTile;
  for (auto* v : {&tiles_.x, &tiles_.y, &tiles_.z, &tiles_.cos_half, &tiles_.sin_half}) {
    v->resize(tiles);
  }
  for (std::size_t t = 0; t < tiles; ++t) {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (std::size_t i = t * kTile; i < (t + 1) * kTile; ++i)
      sum += Eigen::Vector3d(x_[i], y_[i], z_[i]);
    const Eigen::Vector3d axis = sum.normalized();
    double widest = 0.0;
    for (std::size_t i = t * kTile; i < (t + 1) * kTile; ++i) {
      const Eigen::Vector3d d = Eigen::Vector3d(x_[i], y_[i], z_[i]).normalized();
      widest = std::max(widest, std::atan2(axis.cross(d).norm(), axis.dot(d)));
    }
    widest = std::min(widest + kMargin, std::numbers::pi);
    tiles_.x[t] = axis.x();
    tiles_.y[t] = axis.y();
    tiles_.z[t] = axis.z();
    tiles_.cos_half[t] = std::cos(widest);
    tiles_.sin_half[t] = std::sin(widest);
  }
}

}  // namespace privmap::kernels
