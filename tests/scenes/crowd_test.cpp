#include "privmap/scenes/crowd.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>

#include "../test_support.hpp"

namespace privmap::scenes {
namespace {

CrowdSpec spec(std::size_t n, std::uint64_t seed) {
  CrowdSpec c;
  c.count = n;
  c.region = {-3, 3, -2, 2};
  c.min_spacing = 0.8;
  c.seed = seed;
  c.height_min = 1.6;
  c.height_max = 1.9;
  c.mesh = "human.obj";
  return c;
}

TEST(Crowd, PeopleStandClearOfFurniture) {
  // A rotated bench across the middle and a pillar: nobody's body may reach into them.
  Obstacle bench;
  bench.shape = Shape::Box;
  bench.size = Eigen::Vector3d(3.0, 0.6, 0.9);
  bench.pose =
      Eigen::Translation3d(0.0, 0.0, 0.45) * Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ());
  Obstacle pillar;
  pillar.shape = Shape::Cylinder;
  pillar.radius = 0.3;
  pillar.length = 3.0;
  pillar.pose = Eigen::Isometry3d(Eigen::Translation3d(2.0, -1.0, 1.5));
  const std::vector<Obstacle> furniture{bench, pillar};
  std::size_t inside_without = 0;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    for (const Human& h : generateCrowd(spec(20, seed), {}, "test", furniture)) {
      const Eigen::Vector3d local = bench.pose.inverse() * h.pose.translation();
      const double bench_gap =
          (local.head<2>().cwiseAbs() - Eigen::Vector2d(1.5, 0.3)).cwiseMax(0.0).norm();
      EXPECT_GE(bench_gap, kPersonRadius) << "seed " << seed;
      EXPECT_GE((h.pose.translation().head<2>() - Eigen::Vector2d(2.0, -1.0)).norm(),
                0.3 + kPersonRadius);
    }
    for (const Human& h : generateCrowd(spec(20, seed), {}, "test")) {
      const Eigen::Vector3d local = bench.pose.inverse() * h.pose.translation();
      inside_without +=
          (local.head<2>().cwiseAbs() - Eigen::Vector2d(1.5, 0.3)).cwiseMax(0.0).norm() <
          kPersonRadius;
    }
  }
  EXPECT_GT(inside_without, 0u) << "without the furniture some would stand in the bench";
}

TEST(Crowd, RespectsRegionSpacingAndHeights) {
  Human fixed;
  fixed.pose.translation() = Eigen::Vector3d(0, 0, 0);
  const auto crowd = generateCrowd(spec(20, 3), {fixed}, "test");
  ASSERT_EQ(crowd.size(), 20u);
  for (std::size_t i = 0; i < crowd.size(); ++i) {
    const Eigen::Vector3d p = crowd[i].pose.translation();
    EXPECT_GE(p.x(), -3.0);
    EXPECT_LE(p.x(), 3.0);
    EXPECT_GE(p.y(), -2.0);
    EXPECT_LE(p.y(), 2.0);
    EXPECT_GE(p.head<2>().norm(), 0.8) << "too close to the listed human";
    const double height = crowd[i].scale * kShippedHumanHeight;
    EXPECT_GE(height, 1.6);
    EXPECT_LE(height, 1.9);
    for (std::size_t j = 0; j < i; ++j) EXPECT_GE((p - crowd[j].pose.translation()).norm(), 0.8);
  }
}

TEST(Crowd, SameSeedSameCrowdOtherSeedOtherCrowd) {
  const auto a = generateCrowd(spec(10, 5), {}, "test");
  const auto b = generateCrowd(spec(10, 5), {}, "test");
  const auto c = generateCrowd(spec(10, 6), {}, "test");
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].pose.matrix(), b[i].pose.matrix());
    EXPECT_EQ(a[i].scale, b[i].scale);
  }
  EXPECT_NE(a[0].pose.translation(), c[0].pose.translation());
}

TEST(Crowd, FacingAPointTurnsEveryone) {
  CrowdSpec s = spec(6, 1);
  s.face_point = Eigen::Vector2d(0, 0);
  for (const Human& h : generateCrowd(s, {}, "test")) {
    const Eigen::Vector3d forward = h.pose.rotation() * Eigen::Vector3d::UnitX();
    const Eigen::Vector3d to_point = -h.pose.translation().normalized();
    EXPECT_GT(forward.dot(to_point), 0.999);
  }
}

TEST(Crowd, ImpossibleCrowdIsAClearError) {
  CrowdSpec s = spec(200, 1);
  s.min_spacing = 1.0;
  test::expectInputError([&] { generateCrowd(s, {}, "scene.yaml: crowd"); },
                         {"scene.yaml: crowd", "cannot place 200"});
}

TEST(Crowd, ACountBeyondWhatFitsIsRefusedAtOnceSayingHowManyFit) {
  const auto start = std::chrono::steady_clock::now();
  test::expectInputError([&] { generateCrowd(spec(1000000, 1), {}, "scene.yaml: crowd"); },
                         {"scene.yaml: crowd: cannot place 1000000 people at least 0.8 m apart",
                          "6 m x 4 m region: at most 56 fit"});
  // It used to try 10^9 placements, each against everyone placed so far.
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(1));
}

TEST(Crowd, CapacityBoundsEveryPackingAndIsNotFarAboveTheDensest) {
  // The densest packing, a hexagonal lattice at the spacing, never exceeds the bound; on a
  // large region the bound is within a few percent of it.
  for (const double d : {0.5, 0.8, 1.0, 2.5}) {
    for (const auto& [w, h] : {std::pair{4.0, 4.0}, {6.0, 2.0}, {30.0, 20.0}, {1.0, 1.0}}) {
      std::size_t lattice = 0;
      for (int row = 0; row * d * std::sqrt(3.0) / 2 <= h; ++row)
        for (double x = (row % 2) * d / 2; x <= w; x += d) ++lattice;
      const std::size_t bound = crowdCapacity({0, w, 0, h}, d);
      EXPECT_GE(bound, lattice) << d << " " << w << "x" << h;
      if (w * h / (d * d) > 500) {
        EXPECT_LT(bound, 1.15 * static_cast<double>(lattice));
      }
    }
  }
  EXPECT_EQ(crowdCapacity({0, 1, 0, 1}, 2.0), 2u);  // 1 fits; the bound allows for the border
}

TEST(Crowd, LargeCrowdsArePlacedInTimeLinearInTheirAttempts) {
  CrowdSpec big = spec(3000, 2);
  big.region = {0, 100, 0, 100};
  const auto start = std::chrono::steady_clock::now();
  const auto crowd = generateCrowd(big, {}, "test");
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(2));
  ASSERT_EQ(crowd.size(), 3000u);
  // Spot-check the spacing against everyone (the placement only compares neighbouring cells).
  for (std::size_t i = 0; i < crowd.size(); i += 97)
    for (std::size_t j = 0; j < crowd.size(); ++j) {
      if (i != j) {
        ASSERT_GE((crowd[i].pose.translation() - crowd[j].pose.translation()).norm(), 0.8);
      }
    }
}

}  // namespace
}  // namespace privmap::scenes
