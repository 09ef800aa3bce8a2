#include "privmap/kernels/visibility.hpp"

#include <gtest/gtest.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include <Eigen/Geometry>
#include <cstring>
#include <limits>
#include <memory>
#include <numbers>
#include <random>

#include "allocation_counter.hpp"
#include "privmap/kernels/embree_device.hpp"
#include "privmap/kernels/occluder_scene.hpp"

namespace privmap::kernels {
namespace {

const double kAlpha = 21.0 * std::numbers::pi / 180.0;
constexpr double kRange = 2.0;

// World <- camera frame looking from `apex` at `target`.
Eigen::Matrix3d lookAt(const Eigen::Vector3d& apex, const Eigen::Vector3d& target) {
  const Eigen::Vector3d z = (target - apex).normalized();
  const Eigen::Vector3d x = z.unitOrthogonal();
  Eigen::Matrix3d f;
  f.col(0) = x;
  f.col(1) = z.cross(x);
  f.col(2) = z;
  return f;
}

Eigen::Matrix3d randomFrame(std::mt19937_64& rng) {
  std::normal_distribution<double> n;
  return Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized().toRotationMatrix();
}

double uniform(std::mt19937_64& rng, double a, double b) {
  return std::uniform_real_distribution<double>(a, b)(rng);
}

Box box(const Eigen::Vector3d& center, const Eigen::Vector3d& size) {
  return makeBox(Eigen::Isometry3d(Eigen::Translation3d(center)), size);
}

// A cluttered room: walls, posts (cylinders), balls, a mesh, the floor; and regions at head
// height among them.
struct Room {
  std::shared_ptr<const EmbreeDevice> device = std::make_shared<const EmbreeDevice>();
  std::shared_ptr<const OccluderScene> occluders;
  RegionSpheres regions;

  Room() {
    std::mt19937_64 rng(5);
    std::vector<Box> boxes;
    std::vector<Cylinder> cylinders;
    std::vector<Ball> balls;
    std::vector<TriangleMesh> meshes;
    for (int i = 0; i < 6; ++i) {
      boxes.push_back(box({uniform(rng, -3, 3), uniform(rng, -3, 3), 1.0},
                          {uniform(rng, 0.05, 1.5), uniform(rng, 0.05, 1.5), 2.0}));
      Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
      pose.translation() << uniform(rng, -3, 3), uniform(rng, -3, 3), 1.2;
      pose.rotate(Eigen::AngleAxisd(uniform(rng, -0.5, 0.5), Eigen::Vector3d::UnitX()));
      cylinders.push_back(makeCylinder(pose, uniform(rng, 0.05, 0.3), 2.4));
      balls.push_back({{uniform(rng, -3, 3), uniform(rng, -3, 3), uniform(rng, 0.3, 2.0)},
                       uniform(rng, 0.05, 0.3)});
    }
    meshes.push_back(boxMesh(box({0.5, -0.5, 1.4}, {0.3, 0.3, 0.6})));  // a box as a "mesh"
    occluders = std::make_shared<const OccluderScene>(device, meshes, boxes, balls, cylinders, 0.0);
    for (int i = 0; i < 12; ++i)
      regions.add({uniform(rng, -3, 3), uniform(rng, -3, 3), uniform(rng, 1.2, 1.9)},
                  uniform(rng, 0.2, 0.5));
  }

  VisibilityKernel kernel(VisibilitySettings s) const {
    return VisibilityKernel(regions, kAlpha, kRange, s, occluders);
  }

  // The kernel with the AVX-512 loops allowed or not, over the first `count` regions.
  VisibilityKernel kernel(VisibilitySettings s, bool avx512,
                          std::size_t count = std::numeric_limits<std::size_t>::max()) const {
    RegionSpheres some;
    for (std::size_t r = 0; r < std::min(count, regions.size()); ++r)
      some.add(regions.center(r), regions.r[r]);
    detail::allowAvx512(avx512);
    VisibilityKernel k(some, kAlpha, kRange, s, occluders);
    detail::allowAvx512(true);
    return k;
  }

  // Camera poses: half at random, half aimed near a random region so that rays are traced.
  std::vector<std::pair<Eigen::Vector3d, Eigen::Matrix3d>> poses(std::size_t n,
                                                                 std::uint64_t seed) const {
    std::mt19937_64 rng(seed);
    std::vector<std::pair<Eigen::Vector3d, Eigen::Matrix3d>> out;
    for (std::size_t i = 0; i < n; ++i) {
      const Eigen::Vector3d apex(uniform(rng, -3.5, 3.5), uniform(rng, -3.5, 3.5),
                                 uniform(rng, 0.3, 2.0));
      if (i % 2 == 0) {
        out.emplace_back(apex, randomFrame(rng));
      } else {
        const std::size_t r = rng() % regions.size();
        const Eigen::Vector3d target =
            regions.center(r) +
            Eigen::Vector3d(uniform(rng, -.5, .5), uniform(rng, -.5, .5), uniform(rng, -.5, .5));
        out.emplace_back(apex, lookAt(apex, target));
      }
    }
    return out;
  }
};

bool same(const PoseVisibility& a, const PoseVisibility& b) {
  return a.seen == b.seen && a.rays_seen == b.rays_seen && a.rays_exposed == b.rays_exposed &&
         a.exposure == b.exposure;
}

// The same calls with the same rays, bit for bit.
bool sameBits(const std::vector<float>& a, const std::vector<float>& b) {
  return a.size() == b.size() &&
         (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0);
}
bool same(const RayBatch& a, const RayBatch& b) {
  if (a.calls.size() != b.calls.size()) return false;
  for (std::size_t i = 0; i < a.calls.size(); ++i) {
    const auto &x = a.calls[i], &y = b.calls[i];
    if (x.intersect != y.intersect || x.first != y.first || x.count != y.count ||
        std::memcmp(x.origin, y.origin, sizeof x.origin) != 0)
      return false;
  }
  return sameBits(a.dx, b.dx) && sameBits(a.dy, b.dy) && sameBits(a.dz, b.dz) &&
         sameBits(a.tnear, b.tnear) && sameBits(a.tfar, b.tfar);
}

TEST(Visibility, RaysWithoutOcclusionAgreeWithTheAnalyticModel) {
  const Room room;
  VisibilitySettings rays_s;
  rays_s.occlusion = false;
  VisibilitySettings analytic_s;
  analytic_s.model = VisibilityModel::Analytic;
  const auto rays = room.kernel(rays_s);
  const auto analytic = room.kernel(analytic_s);
  auto ws = rays.makeWorkspace();
  auto a = rays.makeResult(), b = analytic.makeResult();
  const auto poses = room.poses(5000, 11);
  std::size_t agree = 0, seen = 0;
  for (const auto& [apex, frame] : poses) {
    rays.evaluate(apex, frame, ws, a);
    analytic.evaluate(apex, frame, ws, b);
    EXPECT_EQ(a.rays_traced, 0u) << "occlusion off needs no Embree ray";
    EXPECT_TRUE(std::includes(b.seen.begin(), b.seen.end(), a.seen.begin(), a.seen.end()))
        << "a ray saw a region that does not meet the sector";
    agree += a.seen == b.seen;
    seen += !b.seen.empty();
    // Disagreements only where the sphere grazes the sector: the part no ray found is thin.
    const Cone cone{apex, frame.col(2), kAlpha, kRange};
    for (const std::uint32_t r : b.seen) {
      if (std::binary_search(a.seen.begin(), a.seen.end(), r)) continue;
      EXPECT_LT(room.regions.r[r] - distanceToSector(cone, room.regions.center(r)), 0.02);
    }
  }
  EXPECT_GT(seen, 2000u);
  // This room is harsher than the shipped scenes (half the poses aim at a region, so spheres
  // sit at the cone's edge far more often); the 99.5% acceptance is checked on the shipped
  // scenes (scenes_tests, VisibilityScenes.RaysAgreeWithTheAnalyticModelOnTheShippedScenes).
  EXPECT_GE(static_cast<double>(agree) / poses.size(), 0.99);
}

TEST(Visibility, PacketsAndSingleRaysGiveIdenticalAnswers) {
  const Room room;
  VisibilitySettings s16, s8, s1;
  s8.tracing = RayTracing::Packet8;
  s1.tracing = RayTracing::Single;
  const auto k16 = room.kernel(s16), k8 = room.kernel(s8), k1 = room.kernel(s1);
  auto ws = k16.makeWorkspace();
  auto a = k16.makeResult(), b = k16.makeResult(), c = k16.makeResult();
  std::size_t traced = 0;
  for (const auto& [apex, frame] : room.poses(2000, 12)) {
    k16.evaluate(apex, frame, ws, a);
    k8.evaluate(apex, frame, ws, b);
    k1.evaluate(apex, frame, ws, c);
    ASSERT_TRUE(same(a, b));
    ASSERT_TRUE(same(a, c));
    ASSERT_EQ(a.rays_traced, c.rays_traced);
    traced += a.rays_traced;
  }
  EXPECT_GT(traced, 100000u);
}

TEST(Visibility, CullingKernelMatchesTheExhaustiveReference) {
  const Room room;
  // Both implementations of the loops; 1000 rays leave a part tile (padding lanes).
  for (const bool avx512 : {true, false}) {
    for (const std::size_t rays : {std::size_t{1024}, std::size_t{1000}}) {
      for (const bool occlusion : {true, false}) {
        VisibilitySettings s;
        s.occlusion = occlusion;
        s.rays = rays;
        const auto k = room.kernel(s, avx512);
        auto ws = k.makeWorkspace();
        auto a = k.makeResult(), b = k.makeResult();
        std::size_t equal = 0, n = 0;
        for (const auto& [apex, frame] : room.poses(rays == 1024 ? 2000 : 500, 13)) {
          k.evaluate(apex, frame, ws, a);
          k.evaluateExhaustive(apex, frame, ws, b);
          equal += same(a, b);
          ++n;
        }
        EXPECT_EQ(equal, n) << "occlusion " << occlusion << ", rays " << rays << ", AVX-512 "
                            << k.usesAvx512();
      }
    }
  }
}

// The AVX-512 loops (cull, tile overlaps, tile loop, tally) against the portable ones: the same
// answers and the same rays handed to Embree, bit for bit, over bundle sizes that leave part
// tiles or span several 64-tile words, region counts around the cull's vector width, every
// tracing width, occlusion on and off.
TEST(Visibility, Avx512AndPortableLoopsAgreeBitForBit) {
  if (!detail::cpuHasAvx512()) GTEST_SKIP() << "no AVX-512 on this CPU";
  const Room room;
  struct Case {
    std::size_t rays, regions;
    bool occlusion;
    RayTracing tracing;
  };
  const Case cases[] = {
      {1024, 12, true, RayTracing::Packet16}, {1024, 12, false, RayTracing::Packet16},
      {1024, 12, true, RayTracing::Packet8},  {1024, 12, true, RayTracing::Single},
      {1000, 9, true, RayTracing::Packet16},  {1000, 8, false, RayTracing::Packet16},
      {4096, 12, true, RayTracing::Packet16}, {4096, 1, true, RayTracing::Packet8},
      {100, 12, true, RayTracing::Packet16},  {16, 12, true, RayTracing::Packet16},
      {1024, 8, true, RayTracing::Packet16},  {1024, 1, true, RayTracing::Packet16},
  };
  std::size_t traced = 0, second_stage = 0;
  for (const Case& c : cases) {
    VisibilitySettings s;
    s.rays = c.rays;
    s.occlusion = c.occlusion;
    s.tracing = c.tracing;
    const auto fast = room.kernel(s, true, c.regions);
    const auto portable = room.kernel(s, false, c.regions);
    ASSERT_TRUE(fast.usesAvx512());
    ASSERT_FALSE(portable.usesAvx512());
    auto ws = fast.makeWorkspace();
    auto a = fast.makeResult(), b = fast.makeResult();
    RayBatch ra, rb;
    for (const auto& [apex, frame] : room.poses(c.rays >= 4096 ? 300 : 600, 17)) {
      ra.clear();
      rb.clear();
      fast.evaluateRecorded(apex, frame, ws, a, ra);
      portable.evaluateRecorded(apex, frame, ws, b, rb);
      ASSERT_TRUE(same(a, b)) << "rays " << c.rays << ", regions " << c.regions;
      ASSERT_EQ(a.rays_traced, b.rays_traced);
      ASSERT_TRUE(same(ra, rb)) << "rays " << c.rays << ", regions " << c.regions;
      // evaluate() takes the same path as evaluateRecorded().
      fast.evaluate(apex, frame, ws, b);
      ASSERT_TRUE(same(a, b));
      ASSERT_EQ(a.rays_traced, b.rays_traced);
      traced += a.rays_traced;
      for (const auto& call : ra.calls) second_stage += call.intersect ? call.count : 0;
    }
  }
  EXPECT_GT(traced, 100000u);
  EXPECT_GT(second_stage, 100u);  // the second stage was exercised too
}

// The cull at its edge: spheres that graze the sector (within a few ulps of touching it), with
// region counts that fill the cull's vectors partly, exactly and over several vectors.
TEST(Visibility, Avx512AndPortableCullsAgreeOnGrazingSpheres) {
  if (!detail::cpuHasAvx512()) GTEST_SKIP() << "no AVX-512 on this CPU";
  std::mt19937_64 rng(21);
  VisibilitySettings s;
  s.model = VisibilityModel::Analytic;
  s.rays = 16;
  std::size_t seen = 0, grazing = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const Eigen::Vector3d apex(uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, 0, 2));
    const Eigen::Matrix3d frame = randomFrame(rng);
    const Cone cone{apex, frame.col(2), kAlpha, kRange};
    RegionSpheres regions;
    const std::size_t count = 1 + rng() % 20;
    for (std::size_t i = 0; i < count; ++i) {
      // A point around the cone, and a radius equal to its distance from the sector up to a
      // relative 1e-15 either way (or a clear miss or hit).
      const Eigen::Vector3d p =
          apex + frame * Eigen::Vector3d(uniform(rng, -1.5, 1.5), uniform(rng, -1.5, 1.5),
                                         uniform(rng, -0.5, 3.0));
      const double d = distanceToSector(cone, p);
      const double scale[] = {1.0 - 1e-15, 1.0, 1.0 + 1e-15, 1.0 - 1e-12, 1.0 + 1e-12, 0.5, 2.0};
      regions.add(p, d * scale[rng() % 7]);
    }
    detail::allowAvx512(false);
    const VisibilityKernel portable(regions, kAlpha, kRange, s, nullptr);
    detail::allowAvx512(true);
    const VisibilityKernel fast(regions, kAlpha, kRange, s, nullptr);
    ASSERT_TRUE(fast.usesAvx512());
    auto ws = fast.makeWorkspace();
    auto a = fast.makeResult(), b = fast.makeResult();
    fast.evaluate(apex, frame, ws, a);
    portable.evaluate(apex, frame, ws, b);
    ASSERT_EQ(a.seen, b.seen) << "trial " << trial;
    seen += a.seen.size();
    for (std::size_t r = 0; r < regions.size(); ++r)
      grazing += std::abs(distanceToSector(cone, regions.center(r)) - regions.r[r]) <
                 1e-9 * (1.0 + regions.r[r]);
  }
  EXPECT_GT(seen, 100u);
  EXPECT_GT(grazing, 1000u);
}

// The first stage, against a straightforward double-precision reference: the rays listed are
// the bundle rays that enter a sphere, once each, in bundle order, rotated into the world, with
// tfar their nearest entry (up to float rounding; rays that only graze a sphere may go either
// way).
TEST(Visibility, FirstStageListsEveryEnteringRayOnceInBundleOrder) {
  const Room room;
  for (const bool avx512 : {true, false}) {
    const auto k = room.kernel(VisibilitySettings{}, avx512);
    const RayBundle& bundle = k.bundle();
    auto ws = k.makeWorkspace();
    auto out = k.makeResult();
    std::size_t checked = 0;
    for (const auto& [apex, frame] : room.poses(200, 18)) {
      RayBatch batch;
      k.evaluateRecorded(apex, frame, ws, out, batch);
      std::size_t next = 0;  // bundle index the next listed ray may be
      const std::size_t listed = batch.calls.empty() ? 0 : batch.calls[0].count;
      std::size_t j = 0;
      for (std::size_t i = 0; i < bundle.size(); ++i) {
        const Eigen::Vector3d u(bundle.x()[i], bundle.y()[i], bundle.z()[i]);
        const Eigen::Vector3d d = frame * u;
        // Nearest entry into a sphere, before the range and the floor (z = 0), and how clearly
        // the ray enters (how far inside the sphere its closest approach is, relative).
        double nearest = std::numeric_limits<double>::infinity(), depth = -1.0;
        for (std::size_t r = 0; r < room.regions.size(); ++r) {
          const Eigen::Vector3d c = room.regions.center(r) - apex;
          const double rho = room.regions.r[r];
          const double b = c.dot(d) / d.squaredNorm();
          const double miss2 = (c - b * d).squaredNorm() / d.squaredNorm();
          if (c.squaredNorm() <= rho * rho) {
            nearest = 0.0;
            depth = 1.0;
            continue;
          }
          if (b <= 0.0 || miss2 > rho * rho) continue;
          const double t = (b - std::sqrt(rho * rho - miss2)) * d.norm();
          if (t >= kRange || apex.z() + t * d.normalized().z() < 0.0) continue;
          if (t < nearest) {
            nearest = t;
            depth = 1.0 - std::sqrt(miss2) / rho;
          }
        }
        const bool enters = std::isfinite(nearest);
        const bool listed_here = j < listed && std::abs(batch.dx[j] - d.x()) < 1e-6 &&
                                 std::abs(batch.dy[j] - d.y()) < 1e-6 &&
                                 std::abs(batch.dz[j] - d.z()) < 1e-6;
        if (listed_here) {
          ASSERT_GE(i, next);
          EXPECT_EQ(batch.tnear[j], 0.0f);
          // A grazing ray's entry distance is ill-conditioned (it goes with sqrt(rho^2 - miss^2)),
          // so the kernel's float rounding moves it by about 1e-6 / sqrt(depth).
          if (enters) {
            EXPECT_NEAR(batch.tfar[j], nearest, 1e-4 + 1e-5 / std::sqrt(depth));
          }
          ++j;
          next = i + 1;
          ++checked;
        } else {
          // Not listed: it must not clearly enter (1e-3 of the radius is far beyond rounding,
          // and far from the range and the floor).
          EXPECT_FALSE(enters && depth > 1e-3 && nearest < kRange - 1e-3 &&
                       apex.z() + nearest * d.normalized().z() > 1e-3)
              << "bundle ray " << i << " enters a sphere but was not listed";
        }
      }
      EXPECT_EQ(j, listed) << "listed rays that are not bundle rays, or out of order";
    }
    EXPECT_GT(checked, 10000u);
  }
}

TEST(Visibility, OcclusionByWallsPostsBallsAndTheFloor) {
  auto device = std::make_shared<const EmbreeDevice>();
  RegionSpheres regions;
  regions.add({2.0 - 0.1, 0, 1.5}, 0.3);  // 0: straight ahead, partly inside the range
  regions.add({1.0, 0, 1.5}, 0.1);        // 1: in front of region 0
  auto run = [&](std::vector<Box> boxes, std::vector<Ball> balls, std::vector<Cylinder> cyls,
                 std::optional<double> floor,
                 const Eigen::Vector3d& from = Eigen::Vector3d(0, 0, 1.5)) {
    auto occ = std::make_shared<const OccluderScene>(device, std::span<const TriangleMesh>{}, boxes,
                                                     balls, cyls, floor);
    const VisibilityKernel k(regions, kAlpha, kRange, VisibilitySettings{}, occ);
    auto ws = k.makeWorkspace();
    auto out = k.makeResult();
    k.evaluate(from, lookAt(from, from + Eigen::Vector3d::UnitX()), ws, out);
    return out;
  };
  const auto open = run({}, {}, {}, std::nullopt);
  ASSERT_EQ(open.seen, (std::vector<std::uint32_t>{0, 1}));
  EXPECT_GT(open.exposure, 0.0);
  // A wall between the two regions: the near one seen, the far one hidden.
  const auto wall = run({box({1.3, 0, 1.5}, {0.02, 4, 4})}, {}, {}, std::nullopt);
  EXPECT_EQ(wall.seen, (std::vector<std::uint32_t>{1}));
  // A wall in front of both.
  EXPECT_TRUE(run({box({0.5, 0, 1.5}, {0.02, 4, 4})}, {}, {}, std::nullopt).seen.empty());
  // A ball hiding the small near region only (it covers the near sphere's disc, not the far one).
  const auto ball = run({}, {{{0.5, 0, 1.5}, 0.06}}, {}, std::nullopt);
  EXPECT_EQ(ball.seen, (std::vector<std::uint32_t>{0}));
  EXPECT_LT(ball.rays_seen[0], open.rays_seen[0]);
  // A post hiding part of the far region: still seen, with fewer rays.
  const auto post = run(
      {}, {}, {makeCylinder(Eigen::Isometry3d(Eigen::Translation3d(1.4, 0.12, 1.5)), 0.05, 3.0)},
      std::nullopt);
  ASSERT_FALSE(post.seen.empty());
  EXPECT_LT(post.rays_exposed, open.rays_exposed);
  // The floor: harmless above it, blinding below it.
  EXPECT_TRUE(same(run({}, {}, {}, 0.0), open));
  EXPECT_TRUE(run({}, {}, {}, 1.6).seen.empty());
  // With the camera farther back, region 0 is out of range (its near side at 2.5 m).
  EXPECT_EQ(run({}, {}, {}, std::nullopt, Eigen::Vector3d(-0.8, 0, 1.5)).seen,
            (std::vector<std::uint32_t>{1}));
}

TEST(Visibility, AnalyticModelReportsNoRays) {
  const Room room;
  VisibilitySettings s;
  s.model = VisibilityModel::Analytic;
  const auto k = room.kernel(s);
  auto ws = k.makeWorkspace();
  auto out = k.makeResult();
  const Eigen::Vector3d apex(0, 0, 1.5);
  const Eigen::Vector3d c = room.regions.center(0);
  k.evaluate(apex, lookAt(apex, c), ws, out);
  EXPECT_FALSE(out.seen.empty());
  EXPECT_TRUE(out.rays_seen.empty());
  EXPECT_EQ(out.exposure, 0.0);
  EXPECT_EQ(out.rays_traced, 0u);
}

TEST(Visibility, OneAndTwoThreadsGiveIdenticalResults) {
  const Room room;
  const auto k = room.kernel(VisibilitySettings{});
  const auto poses = room.poses(3000, 14);
  auto runAll = [&](int threads) {
    const tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
    std::vector<PoseVisibility> out(poses.size());
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, poses.size(), 64), [&](const auto& r) {
      auto ws = k.makeWorkspace();
      for (std::size_t i = r.begin(); i < r.end(); ++i) {
        out[i] = k.makeResult();
        k.evaluate(poses[i].first, poses[i].second, ws, out[i]);
      }
    });
    return out;
  };
  const auto one = runAll(1), two = runAll(2);
  for (std::size_t i = 0; i < poses.size(); ++i) ASSERT_TRUE(same(one[i], two[i])) << "pose " << i;
}

TEST(Visibility, EvaluateAllocatesNothing) {
  const Room room;
  for (const auto& [model, avx512] :
       {std::pair{VisibilityModel::Rays, true}, std::pair{VisibilityModel::Rays, false},
        std::pair{VisibilityModel::Analytic, true}, std::pair{VisibilityModel::Analytic, false}}) {
    VisibilitySettings s;
    s.model = model;
    const auto k = room.kernel(s, avx512);
    auto ws = k.makeWorkspace();
    auto out = k.makeResult();
    const std::size_t capacity = ws.capacity();
    const auto poses = room.poses(500, 15);
    std::size_t traced = 0;
    test::startCountingAllocations();
    for (const auto& [apex, frame] : poses) {
      k.evaluate(apex, frame, ws, out);
      traced += out.rays_traced;
    }
    EXPECT_EQ(test::stopCountingAllocations(), 0);
    EXPECT_EQ(ws.capacity(), capacity);
    EXPECT_LE(out.seen.capacity(), room.regions.size());
    if (model == VisibilityModel::Rays) {
      EXPECT_GT(traced, 0u);
    }
  }
}

TEST(Visibility, RecordedRaysReplayToTheSameHits) {
  const Room room;
  const auto k = room.kernel(VisibilitySettings{});
  auto ws = k.makeWorkspace();
  auto out = k.makeResult();
  RayBatch batch;
  std::size_t traced = 0;
  for (const auto& [apex, frame] : room.poses(300, 16)) {
    k.evaluateRecorded(apex, frame, ws, out, batch);
    traced += out.rays_traced;
  }
  EXPECT_EQ(batch.rayCount(), traced);
  const std::size_t h16 = traceRayBatch(*room.occluders, batch, RayTracing::Packet16);
  EXPECT_EQ(traceRayBatch(*room.occluders, batch, RayTracing::Single), h16);
  EXPECT_EQ(traceRayBatch(*room.occluders, batch, RayTracing::Packet8), h16);
  EXPECT_GT(h16, 0u);
  EXPECT_LT(h16, traced);
}

TEST(Visibility, RejectsBadSettings) {
  const Room room;
  VisibilitySettings s;
  s.rays = 0;
  EXPECT_THROW(room.kernel(s), std::invalid_argument);
  EXPECT_THROW(VisibilityKernel(room.regions, 0.0, kRange, VisibilitySettings{}, nullptr),
               std::invalid_argument);
  EXPECT_THROW(VisibilityKernel(room.regions, kAlpha, -1.0, VisibilitySettings{}, nullptr),
               std::invalid_argument);
}

}  // namespace
}  // namespace privmap::kernels
