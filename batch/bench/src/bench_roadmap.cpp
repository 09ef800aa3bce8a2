#include "privmap/bench/bench_roadmap.hpp"

#include <sys/resource.h>

#include <functional>

#include "bench_cases.hpp"
#include "privmap/kernels/lane_collision.hpp"
#include "privmap/roadmap/roadmap_builder.hpp"
#include "privmap/roadmap/roadmap_file.hpp"
#include "privmap/roadmap/roadmap_queries.hpp"
#include "privmap/scenes/data_dir.hpp"
#include "privmap/scenes/loaded_scene.hpp"
#include "privmap/scenes/scene_hash.hpp"

namespace privmap::batch {

namespace {

using nlohmann::json;

/// This process's CPU time (all threads), seconds.
double cpuSeconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

/// Runs a build and records its CPU time: on a shared machine wall time alone cannot tell a
/// slow builder from a starved one.
roadmap::BuildResult timedBuild(const std::function<roadmap::BuildResult()>& build, double& cpu) {
  const double before = cpuSeconds();
  roadmap::BuildResult r = build();
  cpu = cpuSeconds() - before;
  return r;
}

json buildJson(const roadmap::BuildResult& r, double cpu) {
  const auto& s = r.stats;
  return {{"seconds", s.seconds},
          {"cpu_seconds", cpu},
          {"cores_used", cpu / s.seconds},
          {"threads", s.threads},
          {"vertices", r.graph.vertexCount()},
          {"edges", r.graph.edgeCount()},
          {"candidate_edges", s.candidate_edges},
          {"motion_states_checked", s.states_checked},
          {"edges_validated_per_second", s.candidate_edges / s.seconds}};
}

}  // namespace

json benchRoadmap(bool quick, std::size_t threads) {
  json out = json::object();
  for (const BenchCase& c : kGroupCases) {
    const std::size_t n = quick ? 300 : roadmap::defaultVertexCount(c.group);
    const scenes::LoadedScene scene = scenes::LoadedScene::load(scenes::dataDirectory() / c.scene);
    const auto checker = scene.checker(c.group);
    const ContentHash hash = scenes::validityHash(scene.scene, c.group);

    roadmap::RoadmapSettings settings;
    settings.vertices = n;
    settings.seed = 1;
    double ompl_cpu = 0.0, scalar_ompl_cpu = 0.0, parallel_cpu = 0.0, serial_cpu = 0.0;
    settings.builder = roadmap::BuilderKind::Ompl;
    const auto ompl =
        timedBuild([&] { return roadmap::buildRoadmap(checker, settings, hash); }, ompl_cpu);
    // OMPL's PRMstar as it ran before the lanes: every motion checked by the scalar checker
    // (the goal's baseline). Its samples differ from the first build's, OMPL seeding its random
    // numbers once per process, so only the times compare; `privmap roadmap --builder ompl`
    // writes the same bytes with PRIVMAP_LANES=off and on.
    const kernels::LaneIsa lanes = kernels::laneIsa();
    kernels::setLaneIsa(kernels::LaneIsa::Off);
    const auto scalar_ompl =
        timedBuild([&] { return roadmap::buildRoadmap(checker, settings, hash); }, scalar_ompl_cpu);
    kernels::setLaneIsa(lanes);
    settings.builder = roadmap::BuilderKind::Parallel;
    settings.threads = threads;
    const auto parallel =
        timedBuild([&] { return roadmap::buildRoadmap(checker, settings, hash); }, parallel_cpu);
    settings.threads = 1;
    const auto serial =
        timedBuild([&] { return roadmap::buildRoadmap(checker, settings, hash); }, serial_cpu);

    const std::string bytes = roadmap::serializeRoadmap(parallel.info, parallel.graph);
    const auto queries =
        roadmap::measureQueryConnectivity(parallel.graph, checker, settings.resolution, 100);
    json p = buildJson(parallel, parallel_cpu);
    p["sampling_seconds"] = parallel.stats.sampling_seconds;
    p["neighbor_seconds"] = parallel.stats.neighbor_seconds;
    p["validation_seconds"] = parallel.stats.validation_seconds;
    p["edges_validated_per_second"] =
        static_cast<double>(parallel.stats.candidate_edges) / parallel.stats.validation_seconds;
    p["k"] = parallel.stats.k;
    out[c.group] = {
        {"scene", c.scene},
        {"vertices", n},
        {"resolution", settings.resolution},
        {"lanes", kernels::laneIsaName(lanes)},
        {"ompl_prmstar", buildJson(ompl, ompl_cpu)},
        {"ompl_prmstar_scalar_checker", buildJson(scalar_ompl, scalar_ompl_cpu)},
        {"parallel", p},
        {"parallel_1_thread_seconds", serial.stats.seconds},
        {"speedup_parallel_over_ompl", ompl.stats.seconds / parallel.stats.seconds},
        {"speedup_threads_over_1", serial.stats.seconds / parallel.stats.seconds},
        {"cpu_ratio_ompl_over_parallel", ompl_cpu / parallel_cpu},
        {"speedup_parallel_over_scalar_ompl", scalar_ompl.stats.seconds / parallel.stats.seconds},
        {"identical_bytes_threads_vs_1",
         bytes == roadmap::serializeRoadmap(serial.info, serial.graph)},
        {"file_bytes", bytes.size()},
        {"file_bytes_per_edge",
         static_cast<double>(bytes.size()) /
             static_cast<double>(std::max<std::size_t>(1, parallel.graph.edgeCount()))},
        {"query_connectivity", queries.fraction()},
        {"queries", queries.queries}};
  }
  return out;
}

}  // namespace privmap::batch
