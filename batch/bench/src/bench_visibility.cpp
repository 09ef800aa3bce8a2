#include "privmap/bench/bench_visibility.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <limits>

#include "bench_cases.hpp"
#include "privmap/kernels/cone.hpp"
#include "privmap/kernels/kinematic_tree.hpp"
#include "privmap/kernels/visibility.hpp"
#include "privmap/roadmap/sampling.hpp"
#include "privmap/roadmap/state_space.hpp"
#include "privmap/scenes/data_dir.hpp"
#include "privmap/scenes/loaded_scene.hpp"
#include "privmap/scenes/occluders.hpp"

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

CameraPoses randomCameraPoses(const scenes::LoadedScene& s, const std::string& group,
                              std::size_t n) {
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

// The four kernels the speed measurements compare, over one set of occluders: rays with
// 16-wide packets (the default), 8-wide packets and single rays, and the analytic model.
struct SpeedKernels {
  std::shared_ptr<const kernels::OccluderScene> occluders;
  VisibilityKernel k16, k8, k1, analytic;
};

SpeedKernels speedKernels(const scenes::LoadedScene& s) {
  auto occluders = scenes::buildOccluders(s.scene, s.device);
  const auto regions = scenes::regionSpheres(s.scene);
  const double half = s.scene.camera.halfAngle();
  const double range = s.scene.camera.range;
  auto make = [&](VisibilityModel model, RayTracing tracing) {
    VisibilitySettings settings;
    settings.model = model;
    settings.tracing = tracing;
    return VisibilityKernel(regions, half, range, settings, occluders);
  };
  // Braced initialisation runs left to right: the kernels are built in this order.
  return {occluders, make(VisibilityModel::Rays, RayTracing::Packet16),
          make(VisibilityModel::Rays, RayTracing::Packet8),
          make(VisibilityModel::Rays, RayTracing::Single),
          make(VisibilityModel::Analytic, RayTracing::Packet16)};
}

// One workspace and two results, shared by every kernel of both passes.
struct SpeedScratch {
  VisibilityKernel::Workspace ws;
  kernels::PoseVisibility out, ref;
  explicit SpeedScratch(const VisibilityKernel& k)
      : ws(k.makeWorkspace()), out(k.makeResult()), ref(k.makeResult()) {}
};

// What the untimed pass counts: equal answers and the work the default kernel does.
struct EqualAnswers {
  std::size_t exhaustive = 0, single = 0, packet8 = 0, culled = 0;
  std::size_t rays_traced = 0, second_stage_rays = 0, poses_traced = 0;
};

// Equal answers: packets, 8-wide packets and single rays, and the exhaustive reference.
EqualAnswers equalAnswers(const SpeedKernels& k, const CameraPoses& all, std::size_t n,
                          SpeedScratch& s) {
  EqualAnswers e;
  for (std::size_t i = 0; i < n; ++i) {
    kernels::RayBatch batch;
    k.k16.evaluateRecorded(all.apex[i], all.frame[i], s.ws, s.out, batch);
    e.rays_traced += s.out.rays_traced;
    e.poses_traced += s.out.rays_traced > 0 ? 1 : 0;
    for (const auto& c : batch.calls) e.second_stage_rays += c.intersect ? c.count : 0;
    k.k16.evaluateExhaustive(all.apex[i], all.frame[i], s.ws, s.ref);
    e.exhaustive += sameAnswer(s.out, s.ref) ? 1 : 0;
    k.k1.evaluate(all.apex[i], all.frame[i], s.ws, s.ref);
    e.single += sameAnswer(s.out, s.ref) ? 1 : 0;
    k.k8.evaluate(all.apex[i], all.frame[i], s.ws, s.ref);
    e.packet8 += sameAnswer(s.out, s.ref) ? 1 : 0;
    k.analytic.evaluate(all.apex[i], all.frame[i], s.ws, s.ref);
    e.culled += s.ref.seen.empty() ? 1 : 0;
  }
  return e;
}

// Best-of-repetitions times of every speed measurement, and a checksum that keeps the work.
struct SpeedTimes {
  Best kernel16, kernel8, kernel1, raw16, raw8, raw1, raw16_intersect, bound, analytic;
  std::size_t sink = 0;

  void endRepetition() {
    for (Best* m :
         {&kernel16, &kernel8, &kernel1, &raw16, &raw8, &raw1, &raw16_intersect, &bound, &analytic})
      m->endRepetition();
  }
};

// The rays of one chunk, recorded outside the timers for the raw-Embree measurements.
struct ChunkRays {
  kernels::RayBatch recorded, intersect_only, all_rays;
};

void recordChunk(const SpeedKernels& k, const CameraPoses& all, std::size_t a, std::size_t b,
                 SpeedScratch& s, ChunkRays& rays) {
  rays.recorded.clear();
  rays.all_rays.clear();
  for (std::size_t i = a; i < b; ++i) {
    k.k16.evaluateRecorded(all.apex[i], all.frame[i], s.ws, s.out, rays.recorded);
    k.k16.appendBundleRays(all.apex[i], all.frame[i], rays.all_rays);
  }
  rays.intersect_only = rays.recorded;
  for (auto& c : rays.intersect_only.calls) c.intersect = true;
}

void timeKernel(const VisibilityKernel& k, const CameraPoses& all, std::size_t a, std::size_t b,
                SpeedScratch& s, Best& into, std::size_t& sink) {
  const double t0 = threadSeconds();
  for (std::size_t i = a; i < b; ++i) {
    k.evaluate(all.apex[i], all.frame[i], s.ws, s.out);
    sink += s.out.seen.size();
  }
  into.total += threadSeconds() - t0;
}

void timeRaw(const kernels::OccluderScene& occluders, const kernels::RayBatch& batch,
             RayTracing tracing, Best& into, std::size_t& sink) {
  const double t0 = threadSeconds();
  sink += kernels::traceRayBatch(occluders, batch, tracing);
  into.total += threadSeconds() - t0;
}

// Every measurement once over poses [a, b), one after the other.
void timeChunk(const SpeedKernels& k, const CameraPoses& all, std::size_t a, std::size_t b,
               SpeedScratch& s, const ChunkRays& rays, SpeedTimes& t) {
  const kernels::OccluderScene& occ = *k.occluders;
  timeKernel(k.k16, all, a, b, s, t.kernel16, t.sink);
  timeRaw(occ, rays.recorded, RayTracing::Packet16, t.raw16, t.sink);
  timeKernel(k.k8, all, a, b, s, t.kernel8, t.sink);
  timeRaw(occ, rays.recorded, RayTracing::Packet8, t.raw8, t.sink);
  timeKernel(k.k1, all, a, b, s, t.kernel1, t.sink);
  timeRaw(occ, rays.recorded, RayTracing::Single, t.raw1, t.sink);
  timeRaw(occ, rays.intersect_only, RayTracing::Packet16, t.raw16_intersect, t.sink);
  timeRaw(occ, rays.all_rays, RayTracing::Packet16, t.bound, t.sink);
  timeKernel(k.analytic, all, a, b, s, t.analytic, t.sink);
}

// Timings, interleaved per chunk so that drift hits every measurement alike.
SpeedTimes timingPass(const SpeedKernels& k, const CameraPoses& all, std::size_t n, int repetitions,
                      SpeedScratch& s) {
  constexpr std::size_t kChunk = 1000;
  SpeedTimes t;
  ChunkRays rays;  // reused across chunks, as the buffers keep their capacity
  for (int rep = 0; rep < repetitions; ++rep) {
    for (std::size_t a = 0; a < n; a += kChunk) {
      const std::size_t b = std::min(n, a + kChunk);
      recordChunk(k, all, a, b, s, rays);
      timeChunk(k, all, a, b, s, rays, t);
    }
    t.endRepetition();
  }
  return t;
}

json tracingJson(double poses, double rays, const Best& kernel, const Best& raw) {
  return json{{"kernel_poses_per_second", poses / kernel.best},
              {"kernel_rays_per_second", rays / kernel.best},
              {"raw_embree_rays_per_second", rays / raw.best},
              {"kernel_vs_raw", raw.best / kernel.best}};
}

json speedJson(const SpeedKernels& k, std::size_t n, int repetitions, const EqualAnswers& e,
               const SpeedTimes& t) {
  const std::size_t bundle = k.k16.bundle().size();
  const double poses = static_cast<double>(n);
  const double rays = static_cast<double>(e.rays_traced);
  return {
      {"poses", n},
      {"rays", bundle},
      {"repetitions", repetitions},
      {"occluder_triangles", k.occluders->triangleCount()},
      {"occluder_cylinders", k.occluders->cylinderCount()},
      {"poses_culled_by_analytic", e.culled / poses},
      {"poses_with_rays", e.poses_traced / poses},
      {"rays_traced_per_pose", rays / poses},
      {"second_stage_ray_share", rays > 0 ? e.second_stage_rays / rays : 0.0},
      {"a_kernel_vs_raw_embree_rays_per_second", t.raw16.best / t.kernel16.best},
      {"b_kernel_vs_all_rays_bound_poses_per_second", t.bound.best / t.kernel16.best},
      {"c_analytic_poses_per_second", poses / t.analytic.best},
      {"kernel_poses_per_second", poses / t.kernel16.best},
      {"kernel_rays_per_second", rays / t.kernel16.best},
      {"raw_embree_rays_per_second", rays / t.raw16.best},
      {"all_rays_bound",
       {{"poses_per_second", poses / t.bound.best},
        {"rays_per_second", poses * static_cast<double>(bundle) / t.bound.best}}},
      {"analytic_vs_kernel_poses_per_second", t.kernel16.best / t.analytic.best},
      {"tracing",
       {{"packet16", tracingJson(poses, rays, t.kernel16, t.raw16)},
        {"packet8", tracingJson(poses, rays, t.kernel8, t.raw8)},
        {"single", tracingJson(poses, rays, t.kernel1, t.raw1)}}},
      {"stage1_rtcIntersect16_vs_rtcOccluded16_time", t.raw16_intersect.best / t.raw16.best},
      {"answers_equal_exhaustive_reference", e.exhaustive / poses},
      {"answers_equal_single_rays", e.single / poses},
      {"answers_equal_packet8", e.packet8 / poses},
      {"checksum", t.sink},
  };
}

// The kernels on the first `count` poses: equal answers first, then the timings.
json speed(const scenes::LoadedScene& s, const CameraPoses& all, std::size_t count, bool quick) {
  const std::size_t n = std::min(count, all.size());
  const SpeedKernels kernels = speedKernels(s);
  SpeedScratch scratch(kernels.k16);
  const EqualAnswers answers = equalAnswers(kernels, all, n, scratch);
  const int repetitions = quick ? 1 : 3;
  const SpeedTimes times = timingPass(kernels, all, n, repetitions, scratch);
  s.device->throwIfError();
  return speedJson(kernels, n, repetitions, answers, times);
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
