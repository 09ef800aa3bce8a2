#include "privmap/bench/bench_scale.hpp"

#include <sys/resource.h>

#include <cmath>
#include <vector>

#include "privmap/foundation/stopwatch.hpp"
#include "privmap/labels/label_stage.hpp"
#include "privmap/roadmap/roadmap_builder.hpp"
#include "privmap/scenes/data_dir.hpp"
#include "privmap/scenes/loaded_scene.hpp"
#include "privmap/scenes/scene_hash.hpp"
#include "privmap/sweep/sweep_stage.hpp"

namespace privmap::batch {

namespace {

using nlohmann::json;

double peakMegabytes() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / 1024.0;  // ru_maxrss is in kB on Linux
}

}  // namespace

double growthExponent(const std::vector<double>& x, const std::vector<double>& y) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0, n = 0;
  for (std::size_t i = 0; i < x.size() && i < y.size(); ++i) {
    if (!(x[i] > 0.0 && y[i] > 0.0)) continue;
    const double lx = std::log(x[i]), ly = std::log(y[i]);
    sx += lx;
    sy += ly;
    sxx += lx * lx;
    sxy += lx * ly;
    ++n;
  }
  const double den = n * sxx - sx * sx;
  return n >= 2 && den > 0.0 ? (n * sxy - sx * sy) / den : std::nan("");
}

json benchScale(bool quick, bool large, std::size_t threads) {
  const char* scene_file = "manipulation_3.yaml";
  const char* group = "arm_torso";
  const scenes::LoadedScene scene = scenes::LoadedScene::load(scenes::dataDirectory() / scene_file);
  const auto checker = scene.checker(group);
  const ContentHash hash = scenes::validityHash(scene.scene, group);

  std::vector<std::size_t> sizes =
      quick ? std::vector<std::size_t>{300, 600} : std::vector<std::size_t>{1000, 4000, 16000};
  if (large && !quick) sizes.push_back(64000);

  json rows = json::array();
  std::vector<double> n, build, label, sweep;
  for (const std::size_t vertices : sizes) {
    roadmap::RoadmapSettings rs;
    rs.vertices = vertices;
    rs.seed = 1;
    rs.threads = threads;
    const roadmap::BuildResult built = roadmap::buildRoadmap(checker, rs, hash);
    const roadmap::Roadmap r =
        roadmap::parseRoadmap(roadmap::serializeRoadmap(built.info, built.graph), "roadmap");

    LabelSettings ls;
    ls.threads = threads;
    const LabelResult labelled = computeLabels(scene, r, ls);
    const LabelFile labels = parseLabels(serializeLabels(labelled.info, labelled.labels), "labels");

    SweepSettings ss;
    ss.queries = 100;
    ss.threads = threads;
    const auto t = Clock::now();
    const SweepRun run = runSweepStage(scene, r, labels, ss);
    const double sweep_seconds = secondsSince(t);

    n.push_back(static_cast<double>(vertices));
    build.push_back(built.stats.seconds);
    label.push_back(labelled.stats.seconds);
    sweep.push_back(sweep_seconds);
    rows.push_back({{"vertices", vertices},
                    {"edges", r.graph.edgeCount()},
                    {"build_seconds", built.stats.seconds},
                    {"label_seconds", labelled.stats.seconds},
                    {"rays_traced", labelled.stats.rays_traced},
                    {"sweep_seconds", sweep_seconds},
                    {"sweep_query_seconds", run.query_seconds},
                    {"sweep_solved", run.solved},
                    {"peak_memory_mb", peakMegabytes()}});
  }
  return {{"scene", scene_file},
          {"group", group},
          {"threads", threads},
          {"queries", 100},
          {"weights", SweepSettings{}.weights.size()},
          {"sizes", rows},
          {"growth_exponent",
           {{"build", growthExponent(n, build)},
            {"label", growthExponent(n, label)},
            {"sweep", growthExponent(n, sweep)}}}};
}

}  // namespace privmap::batch
