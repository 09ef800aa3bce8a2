#include "privmap/kernels/ray_bundle.hpp"

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace privmap::kernels {
namespace {

const double kAlpha = 21.0 * std::numbers::pi / 180.0;

TEST(RayBundle, IsDeterministicPaddedAndInsideTheCone) {
  const RayBundle a(1000, kAlpha), b(1000, kAlpha);
  ASSERT_EQ(a.size(), 1000u);
  EXPECT_EQ(a.paddedSize(), 1008u);
  EXPECT_EQ(a.tileCount(), 63u);
  EXPECT_EQ(a.tileSize(62), 8u);
  EXPECT_EQ(a.tileSize(0), RayBundle::kTile);
  for (std::size_t i = 0; i < a.paddedSize(); ++i) {
    ASSERT_EQ(a.x()[i], b.x()[i]);
    ASSERT_EQ(a.y()[i], b.y()[i]);
    ASSERT_EQ(a.z()[i], b.z()[i]);
    const Eigen::Vector3d d(a.x()[i], a.y()[i], a.z()[i]);
    EXPECT_NEAR(d.norm(), 1.0, 1e-6);
    EXPECT_LT(std::acos(std::min(1.0, d.z() / d.norm())), kAlpha);
  }
}

TEST(RayBundle, SpreadsRaysUniformlyInSolidAngle) {
  // 8 bands of equal solid angle (equal steps of cos θ) x 8 azimuth sectors: 64 cells of
  // equal solid angle, 64 rays expected in each.
  const RayBundle bundle(4096, kAlpha);
  const double cos_alpha = std::cos(kAlpha);
  int cells[8][8] = {};
  for (std::size_t i = 0; i < bundle.size(); ++i) {
    const double z = bundle.z()[i];
    const int band = std::min(7, static_cast<int>((1.0 - z) / (1.0 - cos_alpha) * 8));
    const double phi = std::atan2(bundle.y()[i], bundle.x()[i]) + std::numbers::pi;
    const int sector = std::min(7, static_cast<int>(phi / (2 * std::numbers::pi) * 8));
    ++cells[band][sector];
  }
  int band_total[8] = {};
  for (int b = 0; b < 8; ++b) {
    for (int s = 0; s < 8; ++s) {
      EXPECT_NEAR(cells[b][s], 64, 8) << "band " << b << " sector " << s;
      band_total[b] += cells[b][s];
    }
    EXPECT_NEAR(band_total[b], 512, 1) << "band " << b;  // exact by construction
  }
}

TEST(RayBundle, TileBoundsContainTheirRays) {
  const RayBundle bundle(777, kAlpha);
  const auto& t = bundle.tiles();
  double widest = 0.0;
  for (std::size_t k = 0; k < bundle.tileCount(); ++k) {
    const Eigen::Vector3d axis(t.x[k], t.y[k], t.z[k]);
    const double half = std::atan2(t.sin_half[k], t.cos_half[k]);
    widest = std::max(widest, half);
    for (std::size_t i = k * RayBundle::kTile; i < (k + 1) * RayBundle::kTile; ++i) {
      const Eigen::Vector3d d =
          Eigen::Vector3d(bundle.x()[i], bundle.y()[i], bundle.z()[i]).normalized();
      EXPECT_LE(std::acos(std::min(1.0, axis.dot(d))), half);
    }
  }
  // Hilbert order keeps tiles small: far below the cone's own half-angle.
  EXPECT_LT(widest, 0.5 * kAlpha);
}

TEST(RayBundle, RejectsBadArguments) {
  EXPECT_THROW(RayBundle(0, kAlpha), std::invalid_argument);
  EXPECT_THROW(RayBundle(16, 0.0), std::invalid_argument);
  EXPECT_THROW(RayBundle(16, std::numbers::pi), std::invalid_argument);
}

}  // namespace
}  // namespace privmap::kernels
