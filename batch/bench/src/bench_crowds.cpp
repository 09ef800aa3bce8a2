#include "privmap/bench/bench_crowds.hpp"

#include <chrono>

#include "privmap/crowds/crowd_instance.hpp"
#include "privmap/labels/edge_labeller.hpp"
#include "privmap/foundation/stopwatch.hpp"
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

}  // namespace

json benchCrowds(bool quick, std::size_t threads) {
  scenes::LoadedScene environment = scenes::LoadedScene::load(scenes::dataDirectory() / "workfloor.yaml");
  const auto checker = environment.checker(kGroup);
  roadmap::RoadmapSettings settings;
  settings.vertices = quick ? 300 : roadmap::defaultVertexCount(kGroup);
  settings.threads = threads;
  const auto built =
      roadmap::buildRoadmap(checker, settings, scenes::validityHash(environment.scene, kGroup));
  const auto& g = built.graph;
  auto t0 = Clock::now();
  const EdgeEnvelopes envelopes =
      edgeEnvelopes(g, checker, settings.resolution, settings.resolution, threads);
  const double envelope_seconds = secondsSince(t0);

  scenes::CrowdSpec spec;
  spec.region = {-3.6, 3.6, -2.6, 2.6};
  spec.min_spacing = 0.9;
  spec.height_min = 1.6;
  spec.height_max = 1.9;
  spec.mesh = scenes::shippedHumanMesh();
  spec.seed = 1;

  json sizes = json::array();
  const std::vector<std::size_t> counts =
      quick ? std::vector<std::size_t>{1, 8} : std::vector<std::size_t>{1, 2, 4, 8, 16, 32};
  for (const std::size_t n : counts) {
    spec.count = n;
    const scenes::LoadedScene crowd =
        scenes::LoadedScene::fromScene(sceneWithCrowd(environment.scene, spec), environment.device);
    const std::vector<scenes::Human> people(crowd.scene.humans.begin(), crowd.scene.humans.end());
    const auto crowd_checker = crowd.checker(kGroup);

    // The instance: mask, then label what is in someone's reach.
    t0 = Clock::now();
    const CrowdMask mask = maskCrowd(g, envelopes, crowd_checker, people, settings.resolution, threads);
    const double mask_seconds = secondsSince(t0);
    const auto active = edgesInReach(envelopes, mask, crowd.scene);
    kernels::VisibilitySettings with, without;
    without.occlusion = false;
    const auto k_with = scenes::visibilityKernel(crowd.scene, crowd.device, with);
    const auto k_without = scenes::visibilityKernel(crowd.scene, crowd.device, without);
    labelCrowd(g, envelopes, active, EdgeLabeller(crowd_checker, k_with, settings.resolution),
               EdgeLabeller(crowd_checker, k_without, settings.resolution), threads);
    const double label_seconds = secondsSince(t0) - mask_seconds;
    std::uint64_t labelled_segments = 0;
    for (std::size_t e = 0; e < g.edgeCount(); ++e)
      if (active[e]) labelled_segments += envelopes.midpoints.offsets[e + 1] - envelopes.midpoints.offsets[e];
    const double instance = mask_seconds + label_seconds;

    // The full rebuild among the same people: roadmap, then every edge labelled.
    t0 = Clock::now();
    const auto rebuilt =
        roadmap::buildRoadmap(crowd_checker, settings, scenes::validityHash(crowd.scene, kGroup));
    const double build_seconds = secondsSince(t0);
    std::uint64_t all_segments = 0;
    const double relabel_seconds = labelEverything(rebuilt.graph, crowd, crowd_checker,
                                                   settings.resolution, threads, all_segments);
    const double rebuild = build_seconds + relabel_seconds;

    sizes.push_back({{"people", n},
                     {"blocked_edges", mask.blocked_edges},
                     {"motion_checked_edges", mask.checked_edges},
                     {"labelled_segments", labelled_segments},
                     {"mask_seconds", mask_seconds},
                     {"label_seconds", label_seconds},
                     {"instance_seconds", instance},
                     {"label_microseconds_per_labelled_segment",
                      labelled_segments ? 1e6 * label_seconds / static_cast<double>(labelled_segments)
                                        : 0.0},
                     {"label_microseconds_per_roadmap_segment",
                      1e6 * label_seconds / static_cast<double>(envelopes.midpoints.apex.size())},
                     {"rebuild_roadmap_seconds", build_seconds},
                     {"rebuild_label_seconds", relabel_seconds},
                     {"rebuild_seconds", rebuild},
                     {"rebuild_label_microseconds_per_segment",
                      1e6 * relabel_seconds / static_cast<double>(std::max<std::uint64_t>(1, all_segments))},
                     {"speedup_instance_over_rebuild", rebuild / instance}});
  }
  return {{"scene", "workfloor.yaml"},
          {"group", kGroup},
          {"vertices", g.vertexCount()},
          {"edges", g.edgeCount()},
          {"threads", threads},
          {"envelopes_seconds_once_per_roadmap", envelope_seconds},
          {"crowds", std::move(sizes)}};
}

}  // namespace privmap::batch
