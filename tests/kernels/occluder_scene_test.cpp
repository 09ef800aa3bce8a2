#include "privmap/kernels/occluder_scene.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <random>

#include "privmap/kernels/embree_device.hpp"
#include "privmap/kernels/visibility.hpp"

namespace privmap::kernels {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(OccluderScene, BoxMeshIsTheClosedSurfaceWithOutwardNormals) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translate(Eigen::Vector3d(1, 2, 3));
  pose.rotate(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 1, 0).normalized()));
  const Box b = makeBox(pose, {0.4, 1.0, 2.0});
  const TriangleMesh m = boxMesh(b);
  ASSERT_EQ(m.vertices.size(), 8u);
  ASSERT_EQ(m.triangles.size(), 12u);
  double area = 0.0;
  for (const auto& t : m.triangles) {
    const Eigen::Vector3d a = m.vertices[t[0]].cast<double>(), bb = m.vertices[t[1]].cast<double>(),
                          c = m.vertices[t[2]].cast<double>();
    const Eigen::Vector3d n = (bb - a).cross(c - a);
    area += 0.5 * n.norm();
    EXPECT_GT(n.dot((a + bb + c) / 3 - pose.translation()), 0.0) << "inward-facing triangle";
  }
  EXPECT_NEAR(area, 2 * (0.4 * 1.0 + 1.0 * 2.0 + 0.4 * 2.0), 1e-5);
}

TEST(OccluderScene, RayCylinderHitsSideCapsAndInterior) {
  const Cylinder c = makeCylinder(Eigen::Isometry3d(Eigen::Translation3d(0, 0, 1)), 0.5, 2.0);
  // Side, from outside.
  EXPECT_NEAR(rayCylinderHit(c, {-2, 0, 1}, {1, 0, 0}, 0, 10), 1.5, 1e-12);
  // Cap, from above.
  EXPECT_NEAR(rayCylinderHit(c, {0.2, 0, 3}, {0, 0, -1}, 0, 10), 1.0, 1e-12);
  // Missing: above the top, and beside.
  EXPECT_EQ(rayCylinderHit(c, {-2, 0, 2.1}, {1, 0, 0}, 0, 10), kInf);
  EXPECT_EQ(rayCylinderHit(c, {-2, 0.6, 1}, {1, 0, 0}, 0, 10), kInf);
  // Outside the segment.
  EXPECT_EQ(rayCylinderHit(c, {-2, 0, 1}, {1, 0, 0}, 0, 1.4), kInf);
  // From inside: the exit.
  EXPECT_NEAR(rayCylinderHit(c, {0, 0, 1}, {0, 1, 0}, 0, 10), 0.5, 1e-12);
  // Oblique, against sampling along the ray.
  std::mt19937_64 rng(4);
  std::normal_distribution<double> n;
  int hits = 0;
  for (int i = 0; i < 200; ++i) {
    const Eigen::Vector3d o(3 * n(rng), 3 * n(rng), 1 + 3 * n(rng));
    const Eigen::Vector3d d =
        (Eigen::Vector3d(0.4 * n(rng), 0.4 * n(rng), 1 + 0.7 * n(rng)) - o).normalized();
    const double t = rayCylinderHit(c, o, d, 0, 20);
    double first = kInf;
    for (double s = 0; s < 20; s += 1e-3) {
      const Eigen::Vector3d p = c.world_to_local * (o + s * d);
      if (std::hypot(p.x(), p.y()) <= 0.5 && std::abs(p.z()) <= 1.0) {
        first = s;
        break;
      }
    }
    if (first == kInf) {
      EXPECT_EQ(t, kInf);
    } else {
      ++hits;
      EXPECT_NEAR(t, first, 2e-3);
    }
  }
  EXPECT_GT(hits, 50);
}

TEST(OccluderScene, EmbreeFindsEveryKindOfPrimitive) {
  auto device = std::make_shared<const EmbreeDevice>();
  const std::vector<Box> boxes{
      makeBox(Eigen::Isometry3d(Eigen::Translation3d(2, 0, 1)), {0.2, 0.2, 0.2})};
  const std::vector<Ball> balls{{{0, 2, 1}, 0.1}};
  const std::vector<Cylinder> cylinders{
      makeCylinder(Eigen::Isometry3d(Eigen::Translation3d(-2, 0, 1)), 0.1, 0.4)};
  TriangleMesh tri;
  tri.vertices = {{-0.1f, -2.0f, 0.9f}, {0.1f, -2.0f, 0.9f}, {0.0f, -2.0f, 1.1f}};
  tri.triangles = {{0, 1, 2}};
  const std::vector<TriangleMesh> meshes{tri};
  const OccluderScene scene(device, meshes, boxes, balls, cylinders, 0.0);
  EXPECT_EQ(scene.triangleCount(), 13u);
  EXPECT_EQ(scene.ballCount(), 1u);
  EXPECT_EQ(scene.cylinderCount(), 1u);
  EXPECT_EQ(scene.floorHeight(), 0.0);

  // From (0, 0, 1): rays towards each primitive hit, rays between them miss.
  RayBatch batch;
  RayBatch::Call call;
  call.origin[0] = 0;
  call.origin[1] = 0;
  call.origin[2] = 1;
  const std::vector<Eigen::Vector3f> dirs{{1, 0, 0}, {0, 1, 0},  {-1, 0, 0},  {0, -1, 0},
                                          {1, 1, 0}, {-1, 1, 0}, {-1, -1, 0}, {1, -1, 0}};
  for (const auto& d0 : dirs) {
    const Eigen::Vector3f d = d0.normalized();
    batch.dx.push_back(d.x());
    batch.dy.push_back(d.y());
    batch.dz.push_back(d.z());
    batch.tnear.push_back(0);
    batch.tfar.push_back(5);
  }
  call.count = dirs.size();
  batch.calls.push_back(call);
  for (const auto t : {RayTracing::Single, RayTracing::Packet8, RayTracing::Packet16}) {
    EXPECT_EQ(traceRayBatch(scene, batch, t), 4u);
    batch.calls[0].intersect = true;
    EXPECT_EQ(traceRayBatch(scene, batch, t), 4u);
    batch.calls[0].intersect = false;
  }
}

TEST(OccluderScene, RejectsBadGeometry) {
  auto device = std::make_shared<const EmbreeDevice>();
  const std::vector<Ball> bad_ball{{{0, 0, std::nan("")}, 0.1}};
  EXPECT_THROW(OccluderScene(device, {}, {}, bad_ball, {}, std::nullopt), std::invalid_argument);
  TriangleMesh bad;
  bad.vertices = {{0, 0, 0}};
  bad.triangles = {{0, 0, 3}};
  const std::vector<TriangleMesh> meshes{bad};
  EXPECT_THROW(OccluderScene(device, meshes, {}, {}, {}, std::nullopt), std::invalid_argument);
  EXPECT_THROW(OccluderScene(nullptr, {}, {}, {}, {}, std::nullopt), std::invalid_argument);
}

}  // namespace
}  // namespace privmap::kernels
