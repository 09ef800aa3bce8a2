#include "privmap/kernels/cone.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <random>

namespace privmap::kernels {
namespace {

double uniform(std::mt19937_64& rng, double a, double b) {
  return std::uniform_real_distribution<double>(a, b)(rng);
}

Eigen::Vector3d randomUnit(std::mt19937_64& rng) {
  std::normal_distribution<double> n;
  return Eigen::Vector3d(n(rng), n(rng), n(rng)).normalized();
}

Cone randomCone(std::mt19937_64& rng) {
  Cone c;
  c.apex = Eigen::Vector3d(uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1));
  c.axis = randomUnit(rng);
  c.half_angle = uniform(rng, 0.05, 1.4);
  c.range = uniform(rng, 0.5, 3.0);
  return c;
}

// Membership by the definition, with a relative tolerance for rounding.
bool inSector(const Cone& c, const Eigen::Vector3d& p, double tol = 1e-9) {
  const Eigen::Vector3d v = p - c.apex;
  const double d = v.norm();
  if (d <= tol) return true;
  const double angle = std::acos(std::clamp(v.dot(c.axis) / d, -1.0, 1.0));
  return d <= c.range * (1 + tol) + tol && angle <= c.half_angle + tol;
}

// Dense samples of the sector's boundary (cap and side surface) and its apex: the closest
// point of the sector to an outside point lies on them.
std::vector<Eigen::Vector3d> boundarySamples(const Cone& c, int n) {
  const Eigen::Vector3d e1 = c.axis.unitOrthogonal();
  const Eigen::Vector3d e2 = c.axis.cross(e1);
  std::vector<Eigen::Vector3d> out{c.apex};
  for (int i = 0; i <= n; ++i) {
    for (int j = 0; j < n; ++j) {
      const double phi = 2 * std::numbers::pi * j / n;
      const Eigen::Vector3d radial = std::cos(phi) * e1 + std::sin(phi) * e2;
      const double theta = c.half_angle * i / n;  // cap
      out.push_back(c.apex + c.range * (std::cos(theta) * c.axis + std::sin(theta) * radial));
      const double rho = c.range * i / n;  // side
      out.push_back(c.apex +
                    rho * (std::cos(c.half_angle) * c.axis + std::sin(c.half_angle) * radial));
    }
  }
  return out;
}

TEST(Cone, ClosestPointIsInTheSectorAndNoBoundarySampleIsCloser) {
  std::mt19937_64 rng(1);
  for (int trial = 0; trial < 60; ++trial) {
    const Cone cone = randomCone(rng);
    const auto samples = boundarySamples(cone, 160);
    for (int k = 0; k < 10; ++k) {
      const Eigen::Vector3d p = cone.apex + uniform(rng, 0, 1.5 * cone.range) * randomUnit(rng);
      const Eigen::Vector3d q = closestPointInSector(cone, p);
      ASSERT_TRUE(inSector(cone, q)) << "trial " << trial;
      const double d = distanceToSector(cone, p);
      EXPECT_NEAR(d, (p - q).norm(), 1e-12);
      if (inSector(cone, p, 0.0)) {
        EXPECT_EQ(d, 0.0);
        continue;
      }
      double brute = std::numeric_limits<double>::infinity();
      for (const auto& s : samples) brute = std::min(brute, (p - s).norm());
      EXPECT_GE(brute, d - 1e-9) << "a sample is closer than the exact closest point";
      // Sample spacing on the boundary is at most range·π/160 (azimuth) along each direction.
      EXPECT_LE(brute, d + 0.03 * cone.range) << "trial " << trial;
    }
  }
}

TEST(Cone, SphereTestAgreesWithBruteForceSampling) {
  std::mt19937_64 rng(2);
  int met = 0, missed = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const Cone cone = randomCone(rng);
    const auto samples = boundarySamples(cone, 120);
    for (int k = 0; k < 20; ++k) {
      const Eigen::Vector3d c = cone.apex + uniform(rng, 0, 2.0 * cone.range) * randomUnit(rng);
      const double r = uniform(rng, 0.02, 0.6);
      const bool exact = sphereMeetsSector(cone, c, r);
      const Eigen::Vector3d q = closestPointInSector(cone, c);
      if (exact) {
        ++met;
        // A witness: a point of the sector inside the ball.
        EXPECT_TRUE(inSector(cone, q));
        EXPECT_LE((q - c).norm(), r + 1e-9);
      } else {
        ++missed;
        // No point of the sector is inside the ball: the centre is outside the sector, so the
        // nearest sector point is on the sampled boundary.
        EXPECT_FALSE(inSector(cone, c, 0.0));
        double brute = std::numeric_limits<double>::infinity();
        for (const auto& s : samples) brute = std::min(brute, (c - s).norm());
        EXPECT_GT(brute, r - 1e-9);
      }
    }
  }
  EXPECT_GT(met, 100);
  EXPECT_GT(missed, 100);
}

TEST(Cone, NamedCases) {
  const double alpha = 21.0 * std::numbers::pi / 180.0;
  const Cone cone{Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX(), alpha, 2.0};
  const double r = 0.4;
  // The apex inside the sphere, even behind the camera.
  EXPECT_TRUE(sphereMeetsSector(cone, Eigen::Vector3d(-0.3, 0, 0), r));
  // Behind the apex, not containing it.
  EXPECT_FALSE(sphereMeetsSector(cone, Eigen::Vector3d(-0.41, 0, 0), r));
  // Beyond the cap along the axis: touching at range + r.
  EXPECT_TRUE(sphereMeetsSector(cone, Eigen::Vector3d(2.0 + r - 1e-6, 0, 0), r));
  EXPECT_FALSE(sphereMeetsSector(cone, Eigen::Vector3d(2.0 + r + 1e-6, 0, 0), r));
  // Beside the side surface at mid-range: the distance is perpendicular to the edge.
  const Eigen::Vector3d edge(std::cos(alpha), std::sin(alpha), 0);
  const Eigen::Vector3d out_normal(-std::sin(alpha), std::cos(alpha), 0);
  EXPECT_TRUE(sphereMeetsSector(cone, 1.0 * edge + (r - 1e-6) * out_normal, r));
  EXPECT_FALSE(sphereMeetsSector(cone, 1.0 * edge + (r + 1e-6) * out_normal, r));
  // Off the rim: nearest sector point is the rim point 2·edge.
  const Eigen::Vector3d rim_dir = (edge + out_normal).normalized();
  EXPECT_TRUE(sphereMeetsSector(cone, 2.0 * edge + (r - 1e-6) * rim_dir, r));
  EXPECT_FALSE(sphereMeetsSector(cone, 2.0 * edge + (r + 1e-6) * rim_dir, r));
  // A big sphere swallowing the whole sector.
  EXPECT_TRUE(sphereMeetsSector(cone, Eigen::Vector3d(1, 0, 0), 10.0));
}

TEST(Cone, BatchListsTheSameRegionsInAscendingOrder) {
  std::mt19937_64 rng(3);
  const Cone cone = randomCone(rng);
  RegionSpheres regions;
  for (int i = 0; i < 300; ++i)
    regions.add(cone.apex + uniform(rng, 0, 3 * cone.range) * randomUnit(rng),
                uniform(rng, 0.05, 0.5));
  std::vector<std::uint32_t> out(regions.size());
  const std::size_t n = regionsMeetingSector(cone, regions, out);
  std::vector<std::uint32_t> expected;
  for (std::uint32_t i = 0; i < regions.size(); ++i)
    if (sphereMeetsSector(cone, regions.center(i), regions.r[i])) expected.push_back(i);
  ASSERT_GT(expected.size(), 5u);
  EXPECT_EQ(std::vector<std::uint32_t>(out.begin(), out.begin() + n), expected);
}

}  // namespace
}  // namespace privmap::kernels
