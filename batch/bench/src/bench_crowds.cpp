#include "privmap/bench/bench_crowds.hpp"

#include <chrono>

#include "privmap/crowds/crowd_instance.hpp"
#include "privmap/crowds/nested_crowd.hpp"
#include "privmap/foundation/stopwatch.hpp"
#include "privmap/labels/edge_labeller.hpp"
#include "privmap/roadmap/roadmap_builder.hpp"
#include "privmap/scenes/data_dir.hpp"
#include "privmap/scenes/occluders.hpp"
#include "privmap/scenes/scene_hash.hpp"

namespace privmap::batch {

namespace {

using nlohmann::json;

constexpr const char* kGroup = "base_head";

/// What a user without crowd instances does: labels every edge with occlusion on and off,
/// FK at every midpoint; seconds. `segments` gets the segments labelled per pass.
double labelEverything(const roadmap::RoadmapGraph& g, const scenes::LoadedScene& scene,
                       const roadmap::ConfigurationChecker& checker, double resolution,
                       std::size_t threads, std::uint64_t& segments) {
  const auto t0 = Clock::now();
  for (const bool occlusion : {true, false}) {
    kernels::VisibilitySettings v;
    v.occlusion = occlusion;
    const auto kernel = scenes::visibilityKernel(scene.scene, scene.device, v);
    LabelStats stats;
    labelRoadmap(g, EdgeLabeller(checker, kernel, resolution), threads, {}, &stats);
    segments = stats.segments;
  }
  return secondsSince(t0);
}

// The crowds placed on the work floor (the count is set per size). At 0.55 m apart the region
// (7.2 m x 5.2 m) takes 64 people drawn at random; at crowds.yaml's 0.9 m it fills at about 40.
scenes::CrowdSpec workFloorCrowd() {
  scenes::CrowdSpec spec;
  spec.region = {-3.6, 3.6, -2.6, 2.6};
  spec.min_spacing = 0.55;
  spec.height_min = 1.6;
  spec.height_max = 1.9;
  spec.mesh = scenes::shippedHumanMesh();
  spec.seed = 1;
  return spec;
}

// The roadmap built once in the empty environment, and its edges' envelopes.
struct CrowdRoadmap {
  const roadmap::RoadmapSettings& settings;
  const roadmap::Roadmap& roadmap;
  const EdgeEnvelopes& envelopes;
};

struct InstanceRun {
  std::size_t blocked_edges = 0, checked_edges = 0, labelled_edges = 0;
  std::uint64_t labelled_segments = 0;
  double mask_seconds = 0.0, label_seconds = 0.0;
};

// The instance as a crowd study runs it (runCrowdInstance: mask, then label what is in
// someone's reach), grown from `layer`'s smaller crowd of the same seed when it holds one; its
// queries (one, agnostic) are not timed.
InstanceRun runInstance(const CrowdRoadmap& r, const scenes::LoadedScene& environment,
                        const scenes::CrowdSpec& spec, std::size_t threads, CrowdLayer* layer) {
  CrowdInstanceSettings settings;
  settings.label_resolution = r.settings.resolution;
  settings.weights = {1.0};
  settings.queries = 1;
  settings.threads = threads;
  CrowdInstanceStats stats;
  runCrowdInstance(environment, kGroup, r.roadmap, r.envelopes, spec, settings, stats, nullptr,
                   layer);
  return {stats.blocked_edges, stats.checked_edges, stats.labelled_edges,
          stats.segments,      stats.mask_seconds,  stats.label_seconds};
}

struct RebuildRun {
  double build_seconds = 0.0, relabel_seconds = 0.0;
  std::uint64_t segments = 0;
};

// The full rebuild among the same people: roadmap, then every edge labelled.
RebuildRun runRebuild(const CrowdRoadmap& r, const scenes::LoadedScene& crowd,
                      const roadmap::ConfigurationChecker& crowd_checker, std::size_t threads) {
  RebuildRun out;
  const auto t0 = Clock::now();
  const auto rebuilt =
      roadmap::buildRoadmap(crowd_checker, r.settings, scenes::validityHash(crowd.scene, kGroup));
  out.build_seconds = secondsSince(t0);
  out.relabel_seconds = labelEverything(rebuilt.graph, crowd, crowd_checker, r.settings.resolution,
                                        threads, out.segments);
  return out;
}

json sizeJson(std::size_t n, const InstanceRun& i, const InstanceRun& grown, const RebuildRun& b,
              std::size_t roadmap_segments) {
  const double instance = i.mask_seconds + i.label_seconds;
  const double grown_instance = grown.mask_seconds + grown.label_seconds;
  const double rebuild = b.build_seconds + b.relabel_seconds;
  return {{"people", n},
          {"blocked_edges", i.blocked_edges},
          {"motion_checked_edges", i.checked_edges},
          {"labelled_segments", i.labelled_segments},
          {"mask_seconds", i.mask_seconds},
          {"label_seconds", i.label_seconds},
          {"instance_seconds", instance},
          {"label_microseconds_per_labelled_segment",
           i.labelled_segments ? 1e6 * i.label_seconds / static_cast<double>(i.labelled_segments)
                               : 0.0},
          {"label_microseconds_per_roadmap_segment",
           1e6 * i.label_seconds / static_cast<double>(roadmap_segments)},
          {"grown_motion_checked_edges", grown.checked_edges},
          {"grown_labelled_edges", grown.labelled_edges},
          {"grown_instance_seconds", grown_instance},
          {"rebuild_roadmap_seconds", b.build_seconds},
          {"rebuild_label_seconds", b.relabel_seconds},
          {"rebuild_seconds", rebuild},
          {"rebuild_label_microseconds_per_segment",
           1e6 * b.relabel_seconds / static_cast<double>(std::max<std::uint64_t>(1, b.segments))},
          {"speedup_instance_over_rebuild", rebuild / instance},
          {"speedup_grown_instance_over_rebuild", rebuild / grown_instance}};
}

}  // namespace

json benchCrowds(bool quick, std::size_t threads) {
  scenes::LoadedScene environment =
      scenes::LoadedScene::load(scenes::dataDirectory() / "workfloor.yaml");
  const auto checker = environment.checker(kGroup);
  roadmap::RoadmapSettings settings;
  settings.vertices = quick ? 300 : roadmap::defaultVertexCount(kGroup);
  settings.threads = threads;
  const auto built =
      roadmap::buildRoadmap(checker, settings, scenes::validityHash(environment.scene, kGroup));
  const roadmap::Roadmap built_roadmap{built.info, built.graph, {}};
  const auto& g = built_roadmap.graph;
  const auto t0 = Clock::now();
  const EdgeEnvelopes envelopes =
      edgeEnvelopes(g, checker, settings.resolution, settings.resolution, threads);
  const double envelope_seconds = secondsSince(t0);
  const CrowdRoadmap r{settings, built_roadmap, envelopes};

  scenes::CrowdSpec spec = workFloorCrowd();
  json sizes = json::array();
  const std::vector<std::size_t> counts =
      quick ? std::vector<std::size_t>{1, 8} : std::vector<std::size_t>{1, 2, 4, 8, 16, 32, 64};
  // Each size also grown from the one before (nested crowds: the same labels, less work).
  CrowdLayer layer;
  for (const std::size_t n : counts) {
    spec.count = n;
    const InstanceRun instance = runInstance(r, environment, spec, threads, nullptr);
    const InstanceRun grown = runInstance(r, environment, spec, threads, &layer);
    const scenes::LoadedScene crowd =
        scenes::LoadedScene::fromScene(sceneWithCrowd(environment.scene, spec), environment.device);
    const RebuildRun rebuild = runRebuild(r, crowd, crowd.checker(kGroup), threads);
    sizes.push_back(sizeJson(n, instance, grown, rebuild, envelopes.midpoints.apex.size()));
  }
  return {{"scene", "workfloor.yaml"},   {"group", kGroup},
          {"vertices", g.vertexCount()}, {"edges", g.edgeCount()},
          {"threads", threads},          {"envelopes_seconds_once_per_roadmap", envelope_seconds},
          {"crowds", std::move(sizes)}};
}

}  // namespace privmap::batch
