#include "privmap/bench/bench_visibility.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <limits>

#include "privmap/scenes/loaded_scene.hpp"
#include "privmap/kernels/cone.hpp"
#include "privmap/kernels/kinematic_tree.hpp"
#include "privmap/kernels/visibility.hpp"
#include "privmap/roadmap/sampling.hpp"
#include "privmap/roadmap/state_space.hpp"
#include "privmap/scenes/data_dir.hpp"
#include "privmap/scenes/occluders.hpp"
#include "bench_cases.hpp"

namespace privmap::batch {

namespace {

using nlohmann::json;
using Clock = std::chrono::steady_clock;
using kernels::RayTracing;
using kernels::VisibilityKernel;
using kernels::VisibilityModel;
using kernels::VisibilitySettings;

constexpr std::uint64_t kSeed = 2024;
constexpr std::uint64_t kStream = 0x5649;  // "VI": keeps these poses apart from other samplers

struct CameraPoses {
  std::vector<Eigen::Vector3d> apex;
  std::vector<Eigen::Matrix3d> frame;
  std::size_t size() const noexcept { return apex.size(); }
};

CameraPoses randomCameraPoses(const scenes::LoadedScene& s, const std::string& group, std::size_t n) {
  const auto checker = s.checker(group);
  const auto space = roadmap::GroupStateSpace::fromGroup(*s.scene.robot, checker.group());
  const roadmap::IndexedSampler sampler(space, kSeed, kStream);
  auto ws = checker.makeWorkspace();
  std::vector<double> q(space.dimension());
  CameraPoses poses;
  poses.apex.reserve(n);
  poses.frame.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    sampler.sample(i, q);
    checker.toFull(q, ws.full);
    kernels::forwardKinematics(s.scene.robot->tree(), ws.full.data(), ws.link_poses.data());
    const auto cam = roadmap::cameraPose(checker.group().camera, ws.link_poses.data());
    poses.apex.push_back(cam.position);
    poses.frame.push_back(cam.frame);
  }
  return poses;
}

bool sameAnswer(const kernels::PoseVisibility& a, const kernels::PoseVisibility& b) {
  return a.seen == b.seen && a.rays_seen == b.rays_seen && a.rays_exposed == b.rays_exposed;
}

struct AgreementCounts {
  std::size_t agree = 0;
  std::size_t rays_saw_more = 0;  // a region the rays saw and the analytic model did not
  std::size_t analytic_seen = 0;  // poses where the analytic model sees something
  double max_missed_depth = 0.0;  // metres of sphere inside the sector that no ray found

  AgreementCounts operator+(const AgreementCounts& o) const {
    return {agree + o.agree, rays_saw_more + o.rays_saw_more, analytic_seen + o.analytic_seen,
            std::max(max_missed_depth, o.max_missed_depth)};
  }
};

// Both models over all poses, on both cores (the answer does not depend on the split).
AgreementCounts agreement(const VisibilityKernel& rays, const VisibilityKernel& analytic,
                          const CameraPoses& poses) {
  return tbb::parallel_reduce(
      tbb::blocked_range<std::size_t>(0, poses.size(), 512), AgreementCounts{},
      [&](const tbb::blocked_range<std::size_t>& range, AgreementCounts acc) {
        auto ws_r = rays.makeWorkspace();
        auto ws_a = analytic.makeWorkspace();
        auto out_r = rays.makeResult();
        auto out_a = analytic.makeResult();
        for (std::size_t i = range.begin(); i < range.end(); ++i) {
          rays.evaluate(poses.apex[i], poses.frame[i], ws_r, out_r);
          analytic.evaluate(poses.apex[i], poses.frame[i], ws_a, out_a);
          acc.analytic_seen += out_a.seen.empty() ? 0 : 1;
          if (out_r.seen == out_a.seen) {
            ++acc.agree;
            continue;
          }
          if (!std::includes(out_a.seen.begin(), out_a.seen.end(), out_r.seen.begin(),
                             out_r.seen.end()))
            ++acc.rays_saw_more;
          const kernels::Cone cone{poses.apex[i], poses.frame[i].col(2), analytic.halfAngle(),
                                   analytic.range()};
          for (const std::uint32_t r : out_a.seen) {
            if (std::binary_search(out_r.seen.begin(), out_r.seen.end(), r)) continue;
            const auto& reg = analytic.regions();
            const double depth = reg.r[r] - kernels::distanceToSector(cone, reg.center(r));
            acc.max_missed_depth = std::max(acc.max_missed_depth, depth);
          }
        }
        return acc;
      },
      std::plus<>());
}

double seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

// CPU time of the calling thread: the speed measurements run on one thread, and on a shared
// machine its CPU time is what other load disturbs least.
double threadSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// Best-of-repetitions timer for one named measurement.
struct Best {
  double total = 0.0;  // this repetition
  double best = std::numeric_limits<double>::infinity();
  void endRepetition() {
    best = std::min(best, total);
    total = 0.0;
  }
};

json speed(const scenes::LoadedScene& s, const CameraPoses& all, std::size_t count, bool quick) {
  const std::size_t n = std::min(count, all.size());
  const auto device = s.device;
  const auto occluders = scenes::buildOccluders(s.scene, device);
  const auto regions = scenes::regionSpheres(s.scene);
  const double half = s.scene.camera.halfAngle();
  const double range = s.scene.camera.range;
  auto make = [&](VisibilityModel model, RayTracing tracing) {
    VisibilitySettings settings;
    settings.model = model;
    settings.tracing = tracing;
    return VisibilityKernel(regions, half, range, settings, occluders);
  };
  const VisibilityKernel k16 = make(VisibilityModel::Rays, RayTracing::Packet16);
  const VisibilityKernel k8 = make(VisibilityModel::Rays, RayTracing::Packet8);
  const VisibilityKernel k1 = make(VisibilityModel::Rays, RayTracing::Single);
  const VisibilityKernel analytic = make(VisibilityModel::Analytic, RayTracing::Packet16);
  const std::size_t bundle = k16.bundle().size();

  auto ws = k16.makeWorkspace();
  auto out = k16.makeResult();
  auto ref = k16.makeResult();

  // Equal answers: packets, 8-wide packets and single rays, and the exhaustive reference.
  std::size_t equal_exhaustive = 0, equal_single = 0, equal_packet8 = 0, culled = 0;
  std::size_t rays_traced = 0, second_stage_rays = 0, poses_traced = 0;
  for (std::size_t i = 0; i < n; ++i) {
    kernels::RayBatch batch;
    k16.evaluateRecorded(all.apex[i], all.frame[i], ws, out, batch);
    rays_traced += out.rays_traced;
    poses_traced += out.rays_traced > 0 ? 1 : 0;
    for (const auto& c : batch.calls) second_stage_rays += c.intersect ? c.count : 0;
    k16.evaluateExhaustive(all.apex[i], all.frame[i], ws, ref);
    equal_exhaustive += sameAnswer(out, ref) ? 1 : 0;
    k1.evaluate(all.apex[i], all.frame[i], ws, ref);
    equal_single += sameAnswer(out, ref) ? 1 : 0;
    k8.evaluate(all.apex[i], all.frame[i], ws, ref);
    equal_packet8 += sameAnswer(out, ref) ? 1 : 0;
    analytic.evaluate(all.apex[i], all.frame[i], ws, ref);
    culled += ref.seen.empty() ? 1 : 0;
  }

  // Timings, interleaved per chunk so that drift hits every measurement alike.
  constexpr std::size_t kChunk = 1000;
  const int repetitions = quick ? 1 : 3;
  Best kernel16, kernel8, kernel1, raw16, raw8, raw1, raw16_intersect, bound, analytic_time;
  std::size_t sink = 0;
  kernels::RayBatch recorded, intersect_only, all_rays;
  auto timeKernel = [&](const VisibilityKernel& k, std::size_t a, std::size_t b, Best& into) {
    const double t0 = threadSeconds();
    for (std::size_t i = a; i < b; ++i) {
      k.evaluate(all.apex[i], all.frame[i], ws, out);
      sink += out.seen.size();
    }
    into.total += threadSeconds() - t0;
  };
  auto timeRaw = [&](const kernels::RayBatch& batch, RayTracing tracing, Best& into) {
    const double t0 = threadSeconds();
    sink += kernels::traceRayBatch(*occluders, batch, tracing);
    into.total += threadSeconds() - t0;
  };
  for (int rep = 0; rep < repetitions; ++rep) {
    for (std::size_t a = 0; a < n; a += kChunk) {
      const std::size_t b = std::min(n, a + kChunk);
      recorded.clear();
      all_rays.clear();
      for (std::size_t i = a; i < b; ++i) {
        k16.evaluateRecorded(all.apex[i], all.frame[i], ws, out, recorded);
        k16.appendBundleRays(all.apex[i], all.frame[i], all_rays);
      }
      intersect_only = recorded;
      for (auto& c : intersect_only.calls) c.intersect = true;

      timeKernel(k16, a, b, kernel16);
      timeRaw(recorded, RayTracing::Packet16, raw16);
      timeKernel(k8, a, b, kernel8);
      timeRaw(recorded, RayTracing::Packet8, raw8);
      timeKernel(k1, a, b, kernel1);
      timeRaw(recorded, RayTracing::Single, raw1);
      timeRaw(intersect_only, RayTracing::Packet16, raw16_intersect);
      timeRaw(all_rays, RayTracing::Packet16, bound);
      timeKernel(analytic, a, b, analytic_time);
    }
    for (Best* m : {&kernel16, &kernel8, &kernel1, &raw16, &raw8, &raw1, &raw16_intersect, &bound,
                    &analytic_time})
      m->endRepetition();
  }

  device->throwIfError();
  const double poses = static_cast<double>(n);
  const double rays = static_cast<double>(rays_traced);
  auto tracingJson = [&](const Best& kernel, const Best& raw) {
    return json{{"kernel_poses_per_second", poses / kernel.best},
                {"kernel_rays_per_second", rays / kernel.best},
                {"raw_embree_rays_per_second", rays / raw.best},
                {"kernel_vs_raw", raw.best / kernel.best}};
  };
  return {
      {"poses", n},
      {"rays", bundle},
      {"repetitions", repetitions},
      {"occluder_triangles", occluders->triangleCount()},
      {"occluder_cylinders", occluders->cylinderCount()},
      {"poses_culled_by_analytic", culled / poses},
      {"poses_with_rays", poses_traced / poses},
      {"rays_traced_per_pose", rays / poses},
      {"second_stage_ray_share", rays > 0 ? second_stage_rays / rays : 0.0},
      {"a_kernel_vs_raw_embree_rays_per_second", raw16.best / kernel16.best},
      {"b_kernel_vs_all_rays_bound_poses_per_second", bound.best / kernel16.best},
      {"c_analytic_poses_per_second", poses / analytic_time.best},
      {"kernel_poses_per_second", poses / kernel16.best},
      {"kernel_rays_per_second", rays / kernel16.best},
      {"raw_embree_rays_per_second", rays / raw16.best},
      {"all_rays_bound",
       {{"poses_per_second", poses / bound.best},
        {"rays_per_second", poses * static_cast<double>(bundle) / bound.best}}},
      {"analytic_vs_kernel_poses_per_second", kernel16.best / analytic_time.best},
      {"tracing",
       {{"packet16", tracingJson(kernel16, raw16)},
        {"packet8", tracingJson(kernel8, raw8)},
        {"single", tracingJson(kernel1, raw1)}}},
      {"stage1_rtcIntersect16_vs_rtcOccluded16_time", raw16_intersect.best / raw16.best},
      {"answers_equal_exhaustive_reference", equal_exhaustive / poses},
      {"answers_equal_single_rays", equal_single / poses},
      {"answers_equal_packet8", equal_packet8 / poses},
      {"checksum", sink},
  };
}

}  // namespace

json benchVisibility(bool quick) {
  const std::size_t agreement_poses = quick ? 4000 : 100000;
  const std::size_t speed_poses = quick ? 1000 : 20000;
  json result = {{"seed", kSeed},
                 {"default_rays", kernels::kDefaultRayCount},
                 {"agreement_goal", 0.995},
                 {"goals", {{"a", ">= 0.8"}, {"b", ">= 2"}}}};
  for (const BenchCase& c : kGroupCases) {
    const scenes::LoadedScene s = scenes::LoadedScene::load(scenes::dataDirectory() / c.scene);
    const CameraPoses poses = randomCameraPoses(s, c.group, agreement_poses);

    VisibilitySettings analytic_settings;
    analytic_settings.model = VisibilityModel::Analytic;
    const VisibilityKernel analytic =
        scenes::visibilityKernel(s.scene, s.device, analytic_settings);
    json curve = json::array();
    double at_default = 0.0;
    std::size_t analytic_seen = 0;
    for (std::size_t n = 16; n <= 4096; n *= 2) {
      VisibilitySettings settings;
      settings.occlusion = false;
      settings.rays = n;
      const VisibilityKernel rays = scenes::visibilityKernel(s.scene, s.device, settings);
      const auto t0 = Clock::now();
      const AgreementCounts a = agreement(rays, analytic, poses);
      const double secs = seconds(t0, Clock::now());
      const double share = static_cast<double>(a.agree) / static_cast<double>(poses.size());
      if (n == kernels::kDefaultRayCount) at_default = share;
      analytic_seen = a.analytic_seen;
      curve.push_back({{"rays", n},
                       {"agreement", share},
                       {"disagreeing_poses", poses.size() - a.agree},
                       {"rays_saw_more", a.rays_saw_more},
                       {"max_missed_depth_m", a.max_missed_depth},
                       {"seconds_both_models", secs}});
    }
    result[c.group] = {{"scene", c.scene},
                       {"regions", s.scene.regions.size()},
                       {"agreement_poses", poses.size()},
                       {"poses_seeing_a_region_analytic",
                        static_cast<double>(analytic_seen) / static_cast<double>(poses.size())},
                       {"agreement", curve},
                       {"agreement_at_default", at_default},
                       {"speed", speed(s, poses, speed_poses, quick)}};
  }
  return result;
}

}  // namespace privmap::batch
