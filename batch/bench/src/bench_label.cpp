#include "privmap/bench/bench_label.hpp"

#include <ctime>

#include "bench_cases.hpp"
#include "privmap/kernels/embree_device.hpp"
#include "privmap/labels/edge_labeller.hpp"
#include "privmap/labels/label_file.hpp"
#include "privmap/roadmap/roadmap_builder.hpp"
#include "privmap/scenes/data_dir.hpp"
#include "privmap/scenes/loaded_scene.hpp"
#include "privmap/scenes/occluders.hpp"
#include "privmap/scenes/scene_hash.hpp"

namespace privmap::batch {

namespace {

using nlohmann::json;

constexpr std::size_t kReferenceRays = 4096;

// CPU time of the calling thread: what other load on a shared machine disturbs least.
double threadSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

json passJson(const LabelStats& s) {
  return {{"seconds", s.seconds},
          {"threads", s.threads},
          {"edges_per_second", static_cast<double>(s.edges) / s.seconds},
          {"segments_per_second", static_cast<double>(s.segments) / s.seconds},
          {"rays_traced", s.rays_traced},
          {"segments_needing_rays",
           static_cast<double>(s.segments_traced) / static_cast<double>(s.segments)},
          {"violating_length_fraction", s.violating_length / s.total_length}};
}

/// Every k-th edge, k chosen so the sample has about `segments` segments.
std::vector<std::size_t> sampleEdges(const roadmap::RoadmapGraph& g, const EdgeLabels& labels,
                                     std::size_t segments) {
  std::uint64_t total = 0;
  for (const auto n : labels.segments) total += n;
  const std::size_t stride = std::max<std::uint64_t>(1, total / std::max<std::size_t>(1, segments));
  std::vector<std::size_t> out;
  for (std::size_t e = 0; e < g.edgeCount(); e += stride) out.push_back(e);
  return out;
}

// Per-segment verdicts (sees someone) of the labeller and of the reference, and the
// labeller's midpoint camera poses, over the sampled edges.
struct SampledSegments {
  std::vector<bool> verdict, reference_verdict;
  std::vector<Eigen::Vector3d> apex;
  std::vector<Eigen::Matrix3d> frame;
};

SampledSegments sampleSegments(const roadmap::RoadmapGraph& g, const scenes::LoadedScene& scene,
                               const roadmap::ConfigurationChecker& checker,
                               const EdgeLabeller& labeller, const std::vector<std::size_t>& sample,
                               EdgeLabeller::Workspace& ws) {
  kernels::VisibilitySettings reference_settings = labeller.kernel().settings();
  reference_settings.rays = kReferenceRays;
  const kernels::VisibilityKernel reference_kernel =
      scenes::visibilityKernel(scene.scene, scene.device, reference_settings);
  const EdgeLabeller reference(checker, reference_kernel, labeller.resolution());
  auto reference_ws = reference.makeWorkspace();

  SampledSegments out;
  for (const std::size_t e : sample) {
    const auto a = g.state(g.source(e)), b = g.state(g.target(e));
    labeller.visitMidpoints(a, b, g.length(e), ws, [&](std::uint32_t, const SegmentSight& s) {
      out.verdict.push_back(!s.seen.empty());
      out.apex.push_back(s.cameras[0].position);
      out.frame.push_back(s.cameras[0].frame);
    });
    reference.visitMidpoints(a, b, g.length(e), reference_ws,
                             [&](std::uint32_t, const SegmentSight& s) {
                               out.reference_verdict.push_back(!s.seen.empty());
                             });
  }
  return out;
}

// Best-of-repetitions seconds, and a checksum that keeps the work.
struct SampleTimes {
  double labeller_best = 1e300, bound_best = 1e300;
  std::size_t sink = 0;
  std::uint64_t labeller_rays = 0;  ///< rays the labeller traced in one pass over the sample
};

// Raw Embree on the whole bundle of each midpoint (rays appended per block of poses, outside
// the timer); seconds.
double allRaysBound(const kernels::VisibilityKernel& kernel, const SampledSegments& segments,
                    kernels::RayBatch& block, std::size_t& sink) {
  constexpr std::size_t kBlock = 256;
  const auto& apex = segments.apex;
  double bound = 0.0;
  for (std::size_t first = 0; first < apex.size(); first += kBlock) {
    block.clear();
    for (std::size_t i = first; i < std::min(apex.size(), first + kBlock); ++i)
      kernel.appendBundleRays(apex[i], segments.frame[i], block);
    const double t1 = threadSeconds();
    sink += kernels::traceRayBatch(*kernel.occluders(), block, kernel.settings().tracing);
    bound += threadSeconds() - t1;
  }
  return bound;
}

// Timings, best of three: the labeller over the sampled edges, then the all-rays bound.
SampleTimes timeSample(const roadmap::RoadmapGraph& g, const EdgeLabeller& labeller,
                       const std::vector<std::size_t>& sample, const SampledSegments& segments,
                       EdgeLabeller::Workspace& ws, bool quick) {
  const int repetitions = quick ? 1 : 3;
  SampleTimes t;
  std::vector<RegionSeen> seen;
  kernels::RayBatch block;  // reused, as it keeps its capacity
  for (int rep = 0; rep < repetitions; ++rep) {
    const double t0 = threadSeconds();
    std::uint64_t rays = 0;
    for (const std::size_t e : sample) {
      seen.clear();
      const MotionTally tally =
          labeller.label(g.state(g.source(e)), g.state(g.target(e)), g.length(e), ws, seen);
      t.sink += tally.violating;
      rays += tally.rays_traced;
    }
    t.labeller_rays = rays;
    t.labeller_best = std::min(t.labeller_best, threadSeconds() - t0);
    t.bound_best = std::min(t.bound_best, allRaysBound(labeller.kernel(), segments, block, t.sink));
  }
  return t;
}

/// The labeller's time on the sample against raw Embree tracing every bundle ray of every
/// midpoint, and per-segment agreement with the 4,096-ray reference.
json sampleJson(const roadmap::RoadmapGraph& g, const scenes::LoadedScene& scene,
                const roadmap::ConfigurationChecker& checker, const EdgeLabeller& labeller,
                const std::vector<std::size_t>& sample, bool quick) {
  auto ws = labeller.makeWorkspace();
  const SampledSegments s = sampleSegments(g, scene, checker, labeller, sample, ws);
  std::size_t equal = 0, either = 0, both = 0;
  for (std::size_t i = 0; i < s.verdict.size(); ++i) {
    equal += s.verdict[i] == s.reference_verdict[i];
    either += s.verdict[i] || s.reference_verdict[i];
    both += s.verdict[i] && s.reference_verdict[i];
  }
  const SampleTimes t = timeSample(g, labeller, sample, s, ws, quick);
  labeller.kernel().occluders()->device().throwIfError();

  const double segments = static_cast<double>(s.verdict.size());
  // Raw Embree's rate on the bundle rays of every midpoint, applied to the rays the labeller
  // traced: what tracing those rays alone costs on one core.
  const double bundle_rays = segments * static_cast<double>(labeller.kernel().bundle().size());
  const double raw_seconds_of_its_rays =
      static_cast<double>(t.labeller_rays) * t.bound_best / bundle_rays;
  return {{"edges", sample.size()},
          {"segments", s.verdict.size()},
          {"labeller_seconds", t.labeller_best},
          {"all_rays_bound_seconds", t.bound_best},
          {"speedup_over_all_rays_bound", t.bound_best / t.labeller_best},
          {"labeller_rays_traced", t.labeller_rays},
          {"raw_embree_rays_per_second", bundle_rays / t.bound_best},
          {"raw_embree_seconds_of_its_rays", raw_seconds_of_its_rays},
          {"labeller_over_raw_embree_of_its_rays", t.labeller_best / raw_seconds_of_its_rays},
          {"reference_rays", kReferenceRays},
          {"segment_agreement_with_reference", static_cast<double>(equal) / segments},
          {"violating_segments_agreement",
           either ? static_cast<double>(both) / static_cast<double>(either) : 1.0},
          {"violating_segments", std::count(s.verdict.begin(), s.verdict.end(), true)},
          {"reference_violating_segments",
           std::count(s.reference_verdict.begin(), s.reference_verdict.end(), true)},
          {"checksum", t.sink}};
}

}  // namespace

json benchLabel(bool quick, std::size_t threads) {
  json out = json::object();
  for (const BenchCase& c : kPaperCases) {
    const scenes::LoadedScene scene = scenes::LoadedScene::load(scenes::dataDirectory() / c.scene);
    const auto checker = scene.checker(c.group);
    roadmap::RoadmapSettings settings;
    settings.vertices = quick ? 300 : roadmap::defaultVertexCount(c.group);
    settings.threads = threads;
    const auto built =
        roadmap::buildRoadmap(checker, settings, scenes::validityHash(scene.scene, c.group));
    const auto& g = built.graph;

    auto pass = [&](const kernels::VisibilitySettings& v, std::size_t t, LabelStats& stats) {
      const auto kernel = scenes::visibilityKernel(scene.scene, scene.device, v);
      return labelRoadmap(g, EdgeLabeller(checker, kernel, settings.resolution), t, {}, &stats);
    };
    const kernels::VisibilitySettings rays;
    kernels::VisibilitySettings no_occlusion;
    no_occlusion.occlusion = false;
    kernels::VisibilitySettings analytic;
    analytic.model = kernels::VisibilityModel::Analytic;

    LabelStats parallel, serial, off, exact;
    const EdgeLabels labels = pass(rays, threads, parallel);
    const EdgeLabels serial_labels = pass(rays, 1, serial);
    pass(no_occlusion, threads, off);
    pass(analytic, threads, exact);
    LabelInfo info;
    info.visibility = rays;
    info.resolution = settings.resolution;
    const std::size_t bytes = serializeLabels(info, labels).size();

    const auto kernel = scenes::visibilityKernel(scene.scene, scene.device, rays);
    const EdgeLabeller labeller(checker, kernel, settings.resolution);
    const auto sample = sampleEdges(g, labels, quick ? 6000 : 60000);

    out[c.scene] = {
        {"group", c.group},
        {"vertices", g.vertexCount()},
        {"edges", g.edgeCount()},
        {"segments", parallel.segments},
        {"resolution", settings.resolution},
        {"rays", passJson(parallel)},
        {"rays_1_thread", passJson(serial)},
        {"speedup_threads_over_1", serial.seconds / parallel.seconds},
        {"identical_labels_threads_vs_1", labels == serial_labels},
        {"occlusion_off", passJson(off)},
        {"analytic", passJson(exact)},
        {"file_bytes_per_edge",
         static_cast<double>(bytes) / static_cast<double>(std::max<std::size_t>(1, g.edgeCount()))},
        {"sample", sampleJson(g, scene, checker, labeller, sample, quick)}};
  }
  return out;
}

}  // namespace privmap::batch
