#include "privmap/kernels/collision_primitives.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>
#include <vector>

#include "privmap/kernels/robot_spheres.hpp"

namespace privmap::kernels {
namespace {

using Eigen::Isometry3d;
using Eigen::Vector3d;

constexpr double kPi = std::numbers::pi;
constexpr double kInf = std::numeric_limits<double>::infinity();

double above(double r) { return std::nextafter(r, kInf); }

Isometry3d pose(const Vector3d& t, const Vector3d& axis = Vector3d::UnitZ(), double angle = 0.0) {
  Isometry3d m = Isometry3d::Identity();
  m.linear() = Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
  m.translation() = t;
  return m;
}

// ---------------------------------------------------------------------------------- Box

TEST(Box, MakeBoxStoresHalfExtentsAndInversePose) {
  const Isometry3d p = pose({1, 2, 3}, Vector3d(1, 1, 1), 0.7);
  const Box box = makeBox(p, {2, 4, 6});
  EXPECT_EQ(box.half_extents, Vector3d(1, 2, 3));
  EXPECT_TRUE((box.world_to_local * p).matrix().isIdentity(1e-15));
  EXPECT_THROW(makeBox(p, {-1, 1, 1}), std::invalid_argument);
  EXPECT_THROW(makeBox(p, {1, kInf, 1}), std::invalid_argument);
}

TEST(Box, AxisAlignedFacesEdgesAndCorners) {
  const Box box = makeBox(Isometry3d::Identity(), {2, 4, 6});  // half extents 1, 2, 3

  // Wholly inside counts: the box is solid.
  EXPECT_TRUE(sphereOverlapsBox({0, 0, 0}, 0.1, box));
  EXPECT_TRUE(sphereOverlapsBox({0.9, -1.9, 2.9}, 0.01, box));
  EXPECT_FALSE(sphereOverlapsBox({0, 0, 0}, 0.0, box));  // a point penetrates nothing

  // Face: touching is free, any penetration is a hit.
  EXPECT_FALSE(sphereOverlapsBox({1.5, 0, 0}, 0.5, box));
  EXPECT_TRUE(sphereOverlapsBox({1.5, 0, 0}, above(0.5), box));
  EXPECT_FALSE(sphereOverlapsBox({0, 0, -3.25}, 0.25, box));
  EXPECT_TRUE(sphereOverlapsBox({0, 0, -3.25}, above(0.25), box));

  // Edge (x and y outside): distance 1.25 = hypot(0.75, 1).
  EXPECT_FALSE(sphereOverlapsBox({1.75, 3.0, 0}, 1.25, box));
  EXPECT_TRUE(sphereOverlapsBox({1.75, 3.0, 0}, above(1.25), box));
  // Inside both face slabs' reach (0.75 < 1.2, 1 < 1.2) but not the edge's.
  EXPECT_FALSE(sphereOverlapsBox({1.75, 3.0, 0}, 1.2, box));

  // Corner: distance 3 = |(1, 2, 2)|.
  EXPECT_FALSE(sphereOverlapsBox({-2, 4, 5}, 3.0, box));
  EXPECT_TRUE(sphereOverlapsBox({-2, 4, 5}, above(3.0), box));
  EXPECT_FALSE(sphereOverlapsBox({-2, 4, 5}, 2.5, box));
}

TEST(Box, RotatedBox) {
  // 2 x 1 x 1 box turned 45 degrees about z.
  const Vector3d centre(1, 2, 3);
  const Isometry3d p = pose(centre, Vector3d::UnitZ(), kPi / 4);
  const Box box = makeBox(p, {2, 1, 1});
  const Vector3d local_x = p.linear().col(0);
  const Vector3d local_y = p.linear().col(1);

  EXPECT_FALSE(sphereOverlapsBox(centre + 1.5 * local_x, 0.49, box));
  EXPECT_TRUE(sphereOverlapsBox(centre + 1.5 * local_x, 0.51, box));
  EXPECT_FALSE(sphereOverlapsBox(centre + 0.8 * local_y, 0.29, box));
  EXPECT_TRUE(sphereOverlapsBox(centre + 0.8 * local_y, 0.31, box));

  // One metre along world x is inside the unrotated box but 1 - 0.5 sqrt 2 ~ 0.207 outside
  // this one, past its long face.
  const Vector3d c = centre + Vector3d(1, 0, 0);
  EXPECT_FALSE(sphereOverlapsBox(c, 0.2, box));
  EXPECT_TRUE(sphereOverlapsBox(c, 0.21, box));
}

TEST(Box, AgreesUnderRandomRigidMotions) {
  // Moving box and sphere together must not change the answer (away from the boundary).
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Box reference = makeBox(Isometry3d::Identity(), {1.0, 0.6, 0.4});
  int hits = 0, misses = 0;
  for (int i = 0; i < 2000; ++i) {
    const Vector3d c(u(rng), u(rng), u(rng));
    const double r = 0.5 * (u(rng) + 1.0);
    const double dist = (c.cwiseAbs() - reference.half_extents).cwiseMax(0.0).norm();
    if (std::abs(dist - r) < 1e-9) continue;
    const Isometry3d m = pose(Vector3d(u(rng), u(rng), u(rng)) * 5.0,
                              Vector3d(u(rng), u(rng), u(rng)), 3.0 * u(rng));
    const Box moved = makeBox(m, {1.0, 0.6, 0.4});
    const bool expected = dist < r;
    ASSERT_EQ(sphereOverlapsBox(c, r, reference), expected) << i;
    ASSERT_EQ(sphereOverlapsBox(m * c, r, moved), expected) << i;
    (expected ? hits : misses)++;
  }
  EXPECT_GT(hits, 200);
  EXPECT_GT(misses, 200);
}

// ---------------------------------------------------------------------------------- Ball

TEST(Ball, SurfaceInsideAndOutside) {
  const Ball ball{{1, 1, 1}, 2.0};
  EXPECT_TRUE(sphereOverlapsBall({1, 1, 1}, 0.1, ball));          // concentric, inside
  EXPECT_TRUE(sphereOverlapsBall({1.5, 1, 1}, 0.25, ball));       // wholly inside, off centre
  EXPECT_TRUE(sphereOverlapsBall({1, 1, 1}, 5.0, ball));          // swallows the ball
  EXPECT_FALSE(sphereOverlapsBall({1, 4, 1}, 1.0, ball));         // touching
  EXPECT_TRUE(sphereOverlapsBall({1, 4, 1}, 1.0 + 1e-12, ball));  // one ulp is lost in r + R
  EXPECT_FALSE(sphereOverlapsBall({1, 1, -3}, 1.5, ball));        // apart
  EXPECT_FALSE(sphereOverlapsBall({1, 1, 1}, 0.0, ball));         // a point penetrates nothing
}

// ------------------------------------------------------------------------------ Cylinder

TEST(Cylinder, MakeCylinder) {
  const Cylinder c = makeCylinder(pose({0, 0, 1}), 0.5, 3.0);
  EXPECT_EQ(c.radius, 0.5);
  EXPECT_EQ(c.half_length, 1.5);
  EXPECT_EQ(c.world_to_local.translation(), Vector3d(0, 0, -1));
  EXPECT_THROW(makeCylinder(pose({0, 0, 0}), -0.5, 3.0), std::invalid_argument);
  EXPECT_THROW(makeCylinder(pose({0, 0, 0}), 0.5, std::nan("")), std::invalid_argument);
}

TEST(Cylinder, SideCapRimAndInterior) {
  const Cylinder cyl = makeCylinder(Isometry3d::Identity(), 1.0, 2.0);  // |z| <= 1, rho <= 1

  EXPECT_TRUE(sphereOverlapsCylinder({0, 0, 0}, 0.1, cyl));  // wholly inside
  EXPECT_TRUE(sphereOverlapsCylinder({0.5, 0.5, 0.9}, 0.05, cyl));
  EXPECT_FALSE(sphereOverlapsCylinder({0, 0, 0}, 0.0, cyl));

  // Side.
  EXPECT_FALSE(sphereOverlapsCylinder({1.5, 0, 0}, 0.5, cyl));
  EXPECT_TRUE(sphereOverlapsCylinder({1.5, 0, 0}, above(0.5), cyl));
  EXPECT_FALSE(sphereOverlapsCylinder({0, -1.5, 0.3}, 0.4, cyl));

  // Caps.
  EXPECT_FALSE(sphereOverlapsCylinder({0, 0, 1.5}, 0.5, cyl));
  EXPECT_TRUE(sphereOverlapsCylinder({0, 0, 1.5}, above(0.5), cyl));
  EXPECT_TRUE(sphereOverlapsCylinder({0.9, 0, -1.2}, 0.25, cyl));

  // Rim: distance 1.25 = hypot(0.75, 1).
  EXPECT_FALSE(sphereOverlapsCylinder({1.75, 0, 2}, 1.25, cyl));
  EXPECT_TRUE(sphereOverlapsCylinder({1.75, 0, 2}, above(1.25), cyl));
  EXPECT_FALSE(sphereOverlapsCylinder({1.75, 0, 2}, 1.1, cyl));  // beyond both side and cap

  // Inside the bounding box's corner, outside the round side (sqrt(1.28) - 1 ~ 0.131).
  EXPECT_FALSE(sphereOverlapsCylinder({0.8, 0.8, 0}, 0.13, cyl));
  EXPECT_TRUE(sphereOverlapsCylinder({0.8, 0.8, 0}, 0.14, cyl));
}

TEST(Cylinder, RotatedCylinder) {
  // Axis along world y after a 90 degree turn about x, centred at (0, 0, 5).
  const Cylinder cyl = makeCylinder(pose({0, 0, 5}, Vector3d::UnitX(), kPi / 2), 1.0, 2.0);

  // Cap, now facing +-y.
  EXPECT_FALSE(sphereOverlapsCylinder({0, 1.5, 5}, 0.49, cyl));
  EXPECT_TRUE(sphereOverlapsCylinder({0, 1.5, 5}, 0.51, cyl));
  EXPECT_TRUE(sphereOverlapsCylinder({0, -1.2, 5}, 0.3, cyl));
  // Side, now facing x and z.
  EXPECT_FALSE(sphereOverlapsCylinder({1.5, 0, 5}, 0.49, cyl));
  EXPECT_TRUE(sphereOverlapsCylinder({1.5, 0, 5}, 0.51, cyl));
  EXPECT_FALSE(sphereOverlapsCylinder({0, 0.5, 6.5}, 0.49, cyl));
  EXPECT_TRUE(sphereOverlapsCylinder({0, 0.5, 6.5}, 0.51, cyl));
  // Within the radius, 2 m beyond the cap along the (world y) axis.
  EXPECT_FALSE(sphereOverlapsCylinder({0, 3, 5.5}, 1.9, cyl));
  // Rim: hypot(0.2, 0.2) ~ 0.283.
  EXPECT_FALSE(sphereOverlapsCylinder({0, 1.2, 6.2}, 0.28, cyl));
  EXPECT_TRUE(sphereOverlapsCylinder({0, 1.2, 6.2}, 0.29, cyl));
}

// ------------------------------------------------------------------------------ Triangle

// Brute-force closest point: a dense barycentric grid. Its best sample is within the grid
// spacing of the true closest point, so the exact answer must be no farther than the best
// sample and no nearer than it minus the spacing.
struct Sampled {
  double distance;
  double spacing;
};

Sampled sampleTriangle(const Vector3d& p, const Vector3d& a, const Vector3d& b, const Vector3d& c,
                       int n) {
  double best = kInf;
  for (int i = 0; i <= n; ++i) {
    for (int j = 0; i + j <= n; ++j) {
      const double u = double(i) / n, v = double(j) / n;
      best = std::min(best, (a + u * (b - a) + v * (c - a) - p).norm());
    }
  }
  const double longest = std::max({(b - a).norm(), (c - a).norm(), (c - b).norm()});
  return {best, longest / n};
}

// Is x on triangle abc (within tol)? Project onto the plane and check barycentrics.
bool onTriangle(const Vector3d& x, const Vector3d& a, const Vector3d& b, const Vector3d& c,
                double tol) {
  const Vector3d n = (b - a).cross(c - a);
  if (std::abs(n.normalized().dot(x - a)) > tol) return false;
  const double area = n.norm();
  const double u = (c - b).cross(x - b).dot(n) / (area * area);
  const double v = (a - c).cross(x - c).dot(n) / (area * area);
  return u >= -tol && v >= -tol && 1.0 - u - v >= -tol;
}

TEST(Triangle, ClosestPointInEachVoronoiRegion) {
  const Vector3d a(0, 0, 0), b(2, 0, 0), c(0, 2, 0);
  const auto closest = [&](const Vector3d& p) { return closestPointOnTriangle(p, a, b, c); };
  EXPECT_EQ(closest({-1, -1, 3}), a);
  EXPECT_EQ(closest({3, -0.5, -1}), b);
  EXPECT_EQ(closest({-0.5, 4, 0}), c);
  EXPECT_EQ(closest({1, -2, 1}), Vector3d(1, 0, 0));            // edge ab
  EXPECT_EQ(closest({-2, 0.5, 7}), Vector3d(0, 0.5, 0));        // edge ac
  EXPECT_EQ(closest({2, 2, -1}), Vector3d(1, 1, 0));            // edge bc
  EXPECT_EQ(closest({0.5, 0.25, -3}), Vector3d(0.5, 0.25, 0));  // face
}

TEST(Triangle, ClosestPointMatchesDenseSampling) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  constexpr int kGrid = 160;
  for (int trial = 0; trial < 300; ++trial) {
    const Vector3d a(u(rng), u(rng), u(rng));
    Vector3d b(u(rng), u(rng), u(rng));
    Vector3d c(u(rng), u(rng), u(rng));
    if (trial % 5 == 0) c = a + 0.02 * (b - a) + 0.05 * Vector3d(u(rng), u(rng), u(rng));  // sliver
    // Points near the plane exercise the face region, far ones the edges and vertices.
    const Vector3d offset(u(rng), u(rng), u(rng));
    const Vector3d p =
        trial % 3 == 0 ? Vector3d((a + b + c) / 3.0 + 0.1 * offset) : Vector3d(2.0 * offset);
    const Vector3d x = closestPointOnTriangle(p, a, b, c);
    const Sampled s = sampleTriangle(p, a, b, c, kGrid);
    const double d = (x - p).norm();
    ASSERT_TRUE(onTriangle(x, a, b, c, 1e-9)) << trial;
    ASSERT_LE(d, s.distance + 1e-12) << trial;
    ASSERT_GE(d, s.distance - s.spacing) << trial;
  }
}

TEST(Triangle, DegenerateTrianglesFallBackToEdges) {
  const Vector3d a(0, 0, 0), b(2, 0, 0);
  // Repeated vertex: the triangle is the segment ab.
  EXPECT_EQ(closestPointOnTriangle({1, 1, 0}, a, a, b), Vector3d(1, 0, 0));
  EXPECT_EQ(closestPointOnTriangle({1, 1, 0}, a, b, b), Vector3d(1, 0, 0));
  EXPECT_EQ(closestPointOnTriangle({1, 1, 0}, b, a, a), Vector3d(1, 0, 0));
  // Collinear: the longest edge.
  EXPECT_EQ(closestPointOnTriangle({0.5, 0, 3}, a, b, {1, 0, 0}), Vector3d(0.5, 0, 0));
  // A single point.
  EXPECT_EQ(closestPointOnTriangle({5, 5, 5}, b, b, b), b);
  EXPECT_TRUE(closestPointOnTriangle({1, 1, 0}, a, a, b).allFinite());
}

TEST(Triangle, SphereOverlapsTriangle) {
  const Vector3d a(0, 0, 0), b(2, 0, 0), c(0, 2, 0);
  // Face: touching is free.
  EXPECT_FALSE(sphereOverlapsTriangle({0.5, 0.5, 1}, 1.0, a, b, c));
  EXPECT_TRUE(sphereOverlapsTriangle({0.5, 0.5, 1}, above(1.0), a, b, c));
  EXPECT_TRUE(sphereOverlapsTriangle({0.5, 0.5, 0}, 0.01, a, b, c));  // cut by the plane
  // Edge bc is 1 / sqrt(2) ~ 0.707 from (1.5, 1.5, 0); vertex a is 0.5 from (-0.5, 0, 0).
  EXPECT_FALSE(sphereOverlapsTriangle({1.5, 1.5, 0}, 0.7, a, b, c));
  EXPECT_TRUE(sphereOverlapsTriangle({1.5, 1.5, 0}, 0.71, a, b, c));
  EXPECT_FALSE(sphereOverlapsTriangle({-0.5, 0, 0}, 0.5, a, b, c));
  EXPECT_TRUE(sphereOverlapsTriangle({-0.5, 0, 0}, above(0.5), a, b, c));
  // Crosses the plane, but outside the triangle.
  EXPECT_FALSE(sphereOverlapsTriangle({3, 3, 0}, 1.0, a, b, c));
  EXPECT_FALSE(sphereOverlapsTriangle({0.5, 0.5, 0}, 0.0, a, b, c));
}

// --------------------------------------------------------------------------- Robot spheres

TEST(RobotSpheres, PlaceSpheresUsesEachSpheresLink) {
  const Isometry3d poses[] = {Isometry3d::Identity(), pose({1, 0, 0}, Vector3d::UnitZ(), kPi / 2)};
  LinkSpheres spheres;
  spheres.link = {0, 1, 1};
  spheres.center = {Vector3d(0, 0, 1), Vector3d(0, 0, 0), Vector3d(1, 0, 0.5)};
  spheres.radius = {0.1, 0.2, 0.3};
  WorldSpheres world;
  world.resize(spheres.size());
  placeSpheres(spheres, poses, world);

  const Vector3d expected[] = {{0, 0, 1}, {1, 0, 0}, {1, 1, 0.5}};
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_NEAR(world.x[i], expected[i].x(), 1e-15) << i;
    EXPECT_NEAR(world.y[i], expected[i].y(), 1e-15) << i;
    EXPECT_NEAR(world.z[i], expected[i].z(), 1e-15) << i;
    EXPECT_EQ(world.r[i], spheres.radius[i]);
  }
}

TEST(RobotSpheres, FirstOverlappingPairIsStrictAndOrdered) {
  WorldSpheres s;
  s.x = {0.0, 1.0, 3.0, 3.5, 10.0};
  s.y = {0.0, 0.0, 0.0, 0.0, 0.0};
  s.z = {0.0, 0.0, 0.0, 0.0, 0.0};
  s.r = {0.5, 0.5, 0.3, 0.3, 1.0};
  const SpherePair touching{0, 1};  // |d| = 1 = 0.5 + 0.5
  const SpherePair overlapping{2, 3};
  const SpherePair apart{0, 4};

  EXPECT_EQ(firstOverlappingPair(s, {}), -1);
  const SpherePair none[] = {touching, apart, {1, 2}};
  EXPECT_EQ(firstOverlappingPair(s, none), -1);
  const SpherePair some[] = {apart, touching, overlapping, {3, 2}};
  EXPECT_EQ(firstOverlappingPair(s, some), 2);

  s.r[1] = 0.5 + 1e-12;
  EXPECT_EQ(firstOverlappingPair(s, some), 1);
}

}  // namespace
}  // namespace privmap::kernels
