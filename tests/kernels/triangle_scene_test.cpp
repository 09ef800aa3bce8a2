#include "privmap/kernels/triangle_scene.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "privmap/kernels/collision_primitives.hpp"
#include "privmap/kernels/collision_world.hpp"
#include "privmap/kernels/embree_device.hpp"

namespace privmap::kernels {
namespace {

using Eigen::Vector3d;
using Eigen::Vector3f;

constexpr double kInf = std::numeric_limits<double>::infinity();

// Axis-aligned cube [lo, lo + size]^3 as 12 triangles.
TriangleMesh cube(const Vector3f& lo, float size) {
  TriangleMesh m;
  for (int i = 0; i < 8; ++i) {
    m.vertices.push_back(lo + size * Vector3f(i & 1, (i >> 1) & 1, (i >> 2) & 1));
  }
  m.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6},   // z = lo, z = hi
                 {0, 1, 4}, {1, 5, 4}, {2, 6, 3}, {3, 6, 7},   // y = lo, y = hi
                 {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};  // x = lo, x = hi
  return m;
}

// Latitude-longitude sphere: 2 * slices * (stacks - 1) triangles.
TriangleMesh uvSphere(const Vector3f& centre, float radius, int stacks, int slices) {
  TriangleMesh m;
  const float pi = std::numbers::pi_v<float>;
  m.vertices.push_back(centre + Vector3f(0, 0, radius));
  for (int i = 1; i < stacks; ++i) {
    const float theta = pi * float(i) / float(stacks);
    for (int j = 0; j < slices; ++j) {
      const float phi = 2.0f * pi * float(j) / float(slices);
      m.vertices.push_back(centre + radius * Vector3f(std::sin(theta) * std::cos(phi),
                                                      std::sin(theta) * std::sin(phi),
                                                      std::cos(theta)));
    }
  }
  m.vertices.push_back(centre - Vector3f(0, 0, radius));
  const auto ring = [&](int i, int j) {
    return static_cast<std::uint32_t>(1 + (i - 1) * slices + (j % slices));
  };
  const auto south = static_cast<std::uint32_t>(m.vertices.size() - 1);
  for (int j = 0; j < slices; ++j) {
    m.triangles.push_back({0, ring(1, j), ring(1, j + 1)});
    m.triangles.push_back({south, ring(stacks - 1, j + 1), ring(stacks - 1, j)});
  }
  for (int i = 1; i + 1 < stacks; ++i) {
    for (int j = 0; j < slices; ++j) {
      m.triangles.push_back({ring(i, j), ring(i + 1, j), ring(i + 1, j + 1)});
      m.triangles.push_back({ring(i, j), ring(i + 1, j + 1), ring(i, j + 1)});
    }
  }
  return m;
}

TriangleMesh randomSoup(std::mt19937_64& rng, int count, const Vector3f& lo, float extent) {
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  TriangleMesh m;
  for (int t = 0; t < count; ++t) {
    const Vector3f anchor = lo + extent * Vector3f(u(rng), u(rng), u(rng));
    for (int k = 0; k < 3; ++k) {
      m.vertices.push_back(anchor + 0.3f * Vector3f(u(rng), u(rng), u(rng)));
    }
    const auto v = static_cast<std::uint32_t>(3 * t);
    m.triangles.push_back({v, v + 1, v + 2});
  }
  return m;
}

Vector3d vertex(const TriangleMesh& m, std::uint32_t i) { return m.vertices[i].cast<double>(); }

bool bruteOverlaps(const TriangleMesh& m, const Vector3d& c, double r) {
  for (const auto& t : m.triangles) {
    if (sphereOverlapsTriangle(c, r, vertex(m, t[0]), vertex(m, t[1]), vertex(m, t[2]))) {
      return true;
    }
  }
  return false;
}

double bruteDistance(const TriangleMesh& m, const Vector3d& c) {
  double best = kInf;
  for (const auto& t : m.triangles) {
    const Vector3d a = vertex(m, t[0]), b = vertex(m, t[1]), d = vertex(m, t[2]);
    best = std::min(best, (closestPointOnTriangle(c, a, b, d) - c).norm());
  }
  return best;
}

std::shared_ptr<const EmbreeDevice> device() {
  static const auto shared = std::make_shared<const EmbreeDevice>();
  return shared;
}

// ------------------------------------------------------------------------------ EmbreeDevice

TEST(EmbreeDevice, CreatesADeviceAndReportsNoError) {
  const EmbreeDevice dev;
  EXPECT_NE(dev.handle(), nullptr);
  EXPECT_NO_THROW(dev.throwIfError());
  const EmbreeDevice configured("threads=1,verbose=0");
  EXPECT_NE(configured.handle(), nullptr);
}

TEST(EmbreeDevice, BadConfigThrowsEmbreeError) {
  EXPECT_THROW(EmbreeDevice("threads=abc"), EmbreeError);
}

// ----------------------------------------------------------------------------- TriangleScene

class TwoMeshScene : public ::testing::Test {
 protected:
  // Mesh 0: unit cube at the origin. Mesh 1: a 0.5 m cube at x = 3.
  std::vector<TriangleMesh> meshes{cube({0, 0, 0}, 1.0f), cube({3, 0, 0}, 0.5f)};
  TriangleScene scene{device(), meshes};
};

TEST_F(TwoMeshScene, Counts) {
  EXPECT_EQ(scene.meshCount(), 2u);
  EXPECT_EQ(scene.triangleCount(), 24u);
  EXPECT_NE(scene.handle(), nullptr);
}

TEST_F(TwoMeshScene, MeshesAreSurfacesNotSolids) {
  // Inside the cube, 0.1 m from every face: no triangle is touched.
  EXPECT_EQ(scene.meshOverlappingSphere({0.5, 0.5, 0.5}, 0.4), -1);
  EXPECT_EQ(scene.meshOverlappingSphere({0.2, 0.3, 0.7}, 0.15), -1);
  // Reaching the faces from inside is a hit.
  EXPECT_EQ(scene.meshOverlappingSphere({0.5, 0.5, 0.5}, 0.6), 0);
}

TEST_F(TwoMeshScene, CrossingAFaceHitsThatMesh) {
  EXPECT_EQ(scene.meshOverlappingSphere({0.5, 0.5, 1.1}, 0.2), 0);
  EXPECT_EQ(scene.meshOverlappingSphere({3.25, 0.25, -0.05}, 0.1), 1);
  EXPECT_EQ(scene.meshOverlappingSphere({3.6, 0.6, 0.6}, 0.2), 1);  // at a corner
}

TEST_F(TwoMeshScene, TouchingIsFreeAndTheBoundaryIsExact) {
  // 0.25 m above the top face: the float culling must not decide either way.
  EXPECT_EQ(scene.meshOverlappingSphere({0.5, 0.5, 1.25}, 0.25), -1);
  EXPECT_EQ(scene.meshOverlappingSphere({0.5, 0.5, 1.25}, std::nextafter(0.25, kInf)), 0);
  // Between the cubes: 0.75 m from the first, 1.25 m from the second.
  EXPECT_EQ(scene.meshOverlappingSphere({1.75, 0.25, 0.25}, 0.75), -1);
  EXPECT_EQ(scene.meshOverlappingSphere({1.75, 0.25, 0.25}, std::nextafter(0.75, kInf)), 0);
  EXPECT_EQ(scene.meshOverlappingSphere({1.75, 0.25, 0.25}, 1.25), 0);
  EXPECT_EQ(scene.meshOverlappingSphere({2.25, 0.25, 0.25}, 0.75), -1);
  EXPECT_EQ(scene.meshOverlappingSphere({2.25, 0.25, 0.25}, 0.8), 1);
}

TEST_F(TwoMeshScene, FarAndDegenerateQueriesMiss) {
  EXPECT_EQ(scene.meshOverlappingSphere({50, 50, 50}, 1.0), -1);
  EXPECT_EQ(scene.meshOverlappingSphere({0.5, 0.5, 1.0}, 0.0), -1);
  EXPECT_EQ(scene.meshOverlappingSphere({0.5, 0.5, 1.0}, -1.0), -1);
  EXPECT_EQ(scene.meshOverlappingSphere({std::nan(""), 0.5, 1.0}, 1.0), -1);
  // A huge sphere reaches everything, even beyond float range.
  EXPECT_GE(scene.meshOverlappingSphere({0, 0, 0}, 1e6), 0);
  EXPECT_GE(scene.meshOverlappingSphere({0, 0, 0}, 1e300), 0);
  EXPECT_GE(scene.meshOverlappingSphere({0, 0, 0}, kInf), 0);
}

TEST(TriangleScene, InvalidIndexThrowsNamingMeshAndTriangle) {
  std::vector<TriangleMesh> meshes{cube({0, 0, 0}, 1.0f), cube({2, 0, 0}, 1.0f)};
  meshes[1].triangles[3][2] = 8;  // one past the last vertex
  try {
    TriangleScene scene(device(), meshes);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("mesh 1"), std::string::npos) << what;
    EXPECT_NE(what.find("triangle 3"), std::string::npos) << what;
  }
  EXPECT_THROW(TriangleScene(nullptr, meshes), std::invalid_argument);
}

TEST(TriangleScene, EmptyMeshesKeepGeometryIdsAligned) {
  std::vector<TriangleMesh> meshes(3);
  meshes[2] = cube({0, 0, 0}, 1.0f);
  const TriangleScene scene(device(), meshes);
  EXPECT_EQ(scene.meshCount(), 3u);
  EXPECT_EQ(scene.meshOverlappingSphere({0.5, 0.5, 1.0}, 0.1), 2);

  const TriangleScene nothing(device(), std::span<const TriangleMesh>{});
  EXPECT_EQ(nothing.meshCount(), 0u);
  EXPECT_EQ(nothing.meshOverlappingSphere({0, 0, 0}, 1.0), -1);
}

// A mixed scene (sphere of ~1000 triangles, cube, random soup, a far-away mesh) against brute
// force over every triangle. Half the radii sit on the exact distance to the nearest triangle
// (or one ulp either side), which is where float culling would go wrong.
class RandomScene : public ::testing::Test {
 protected:
  static std::vector<TriangleMesh> makeMeshes() {
    std::mt19937_64 rng(99);
    std::vector<TriangleMesh> m;
    m.push_back(uvSphere({0.0f, 0.0f, 1.0f}, 0.6f, 20, 26));
    m.push_back(cube({1.0f, -0.5f, 0.0f}, 0.8f));
    m.push_back(randomSoup(rng, 150, {-2.0f, -2.0f, 0.0f}, 4.0f));
    m.push_back(uvSphere({400.0f, -300.0f, 2.0f}, 0.5f, 8, 12));  // float ulp here ~ 3e-5
    return m;
  }

  struct Case {
    Vector3d centre;
    double radius;
  };

  std::vector<Case> makeCases(int count, std::uint64_t seed) const {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::vector<Case> cases;
    for (int i = 0; i < count; ++i) {
      const bool far_mesh = i % 10 == 0;
      const Vector3d lo = far_mesh ? Vector3d(399, -301, 1) : Vector3d(-2.5, -2.5, -0.5);
      const double extent = far_mesh ? 2.0 : 5.0;
      const Vector3d c = lo + extent * Vector3d(u(rng), u(rng), u(rng));
      double r = 0.02 + 0.5 * u(rng);
      if (i % 2 == 1) {
        double nearest = kInf;
        for (const TriangleMesh& m : meshes) nearest = std::min(nearest, bruteDistance(m, c));
        const int shift = i % 6;  // exact, one ulp below, one ulp above
        r = shift < 2   ? nearest
            : shift < 4 ? std::nextafter(nearest, 0.0)
                        : std::nextafter(nearest, kInf);
      }
      cases.push_back({c, r});
    }
    return cases;
  }

  // Checks one answer; returns whether brute force found any overlap.
  bool check(const Case& q, int got) const {
    bool any = false;
    for (const TriangleMesh& m : meshes) any = any || bruteOverlaps(m, q.centre, q.radius);
    EXPECT_EQ(got >= 0, any) << "centre " << q.centre.transpose() << " r " << q.radius;
    if (got >= 0) {
      EXPECT_LT(got, static_cast<int>(meshes.size()));
      EXPECT_TRUE(bruteOverlaps(meshes[got], q.centre, q.radius)) << "mesh " << got;
    }
    return any;
  }

  std::vector<TriangleMesh> meshes = makeMeshes();
  TriangleScene scene{device(), meshes};
};

TEST_F(RandomScene, AgreesWithBruteForce) {
  ASSERT_GE(meshes[0].triangles.size(), 900u);
  int hits = 0;
  const std::vector<Case> cases = makeCases(3000, 1);
  for (const Case& q : cases) {
    hits += check(q, scene.meshOverlappingSphere(q.centre, q.radius));
    if (HasFailure()) return;
  }
  // Both outcomes must be well represented, or the comparison proves little.
  EXPECT_GT(hits, 300);
  EXPECT_LT(hits, 2700);
}

TEST_F(RandomScene, ConcurrentQueriesAgreeWithBruteForce) {
  const std::vector<Case> cases = makeCases(1000, 2);
  std::vector<int> got(cases.size(), -2);
  const auto run = [&](std::size_t begin) {
    for (std::size_t i = begin; i < cases.size(); i += 2) {
      got[i] = scene.meshOverlappingSphere(cases[i].centre, cases[i].radius);
    }
  };
  std::thread other(run, 1);
  run(0);
  other.join();
  for (std::size_t i = 0; i < cases.size(); ++i) check(cases[i], got[i]);
}

// --------------------------------------------------------------------------- CollisionWorld

TEST(CollisionWorld, FirstObstacleHitOrderAndFloorRule) {
  CollisionWorld world;
  world.floor_height = 0.0;
  world.boxes = {makeBox(Eigen::Isometry3d(Eigen::Translation3d(5, 0, 1)), {1, 1, 1}),
                 makeBox(Eigen::Isometry3d(Eigen::Translation3d(0, 0, 0.5)), {1, 1, 1})};
  world.balls = {Ball{{9, 9, 9}, 0.1}, Ball{{0, 0, 0.5}, 0.4}};
  world.cylinders = {makeCylinder(Eigen::Isometry3d(Eigen::Translation3d(0, 0, 0.5)), 0.3, 1.0)};
  const std::vector<TriangleMesh> meshes{cube({5, 5, 5}, 1.0f), cube({-0.5f, -0.5f, 0.0f}, 1.0f)};
  world.meshes = std::make_shared<const TriangleScene>(device(), meshes);

  // A sphere through everything: floor, then boxes, balls, cylinders, meshes.
  const Vector3d c(0, 0, 0.1);
  const double r = 0.45;
  ObstacleHit hit = firstObstacleHit(world, c, r);
  EXPECT_EQ(hit.kind, ObstacleKind::Floor);
  EXPECT_TRUE(hit);
  hit = firstObstacleHit(world, c, r, /*check_floor=*/false);
  EXPECT_EQ(hit.kind, ObstacleKind::Box);
  EXPECT_EQ(hit.index, 1);
  world.boxes.pop_back();
  hit = firstObstacleHit(world, c, r, false);
  EXPECT_EQ(hit.kind, ObstacleKind::Ball);
  EXPECT_EQ(hit.index, 1);
  world.balls.clear();
  hit = firstObstacleHit(world, c, r, false);
  EXPECT_EQ(hit.kind, ObstacleKind::Cylinder);
  EXPECT_EQ(hit.index, 0);
  world.cylinders.clear();
  hit = firstObstacleHit(world, c, r, false);
  EXPECT_EQ(hit.kind, ObstacleKind::Mesh);
  EXPECT_EQ(hit.index, 1);
  world.meshes.reset();
  hit = firstObstacleHit(world, c, r, false);
  EXPECT_EQ(hit.kind, ObstacleKind::None);
  EXPECT_EQ(hit.index, -1);
  EXPECT_FALSE(hit);

  // Floor: resting on it is free, dipping below is a hit, so is lying wholly beneath it.
  world.floor_height = 0.25;
  EXPECT_FALSE(firstObstacleHit(world, {0, 0, 0.5}, 0.25));
  EXPECT_EQ(firstObstacleHit(world, {0, 0, 0.5}, std::nextafter(0.25, 1.0)).kind,
            ObstacleKind::Floor);
  EXPECT_EQ(firstObstacleHit(world, {0, 0, -3.0}, 0.1).kind, ObstacleKind::Floor);
  EXPECT_FALSE(firstObstacleHit(world, {0, 0, -3.0}, 0.1, false));
  world.floor_height.reset();
  EXPECT_FALSE(firstObstacleHit(world, {0, 0, -3.0}, 0.1));
}

}  // namespace
}  // namespace privmap::kernels
