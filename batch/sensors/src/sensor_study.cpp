#include "privmap/sensors/sensor_study.hpp"

#include <cmath>
#include <sstream>

#include "privmap/foundation/input_error.hpp"
#include "privmap/foundation/stopwatch.hpp"
#include "privmap/foundation/text_format.hpp"
#include "privmap/sweep/sweep_focus.hpp"

namespace privmap::batch {

namespace {

double fractionOf(double part, double length) { return length > 0.0 ? part / length : 0.0; }

/// The labels' cameras one at a time, then all of them together (the empty focus).
std::vector<std::vector<std::string>> cameraViews(const std::vector<std::string>& cameras) {
  std::vector<std::vector<std::string>> views;
  for (const std::string& c : cameras) views.push_back({c});
  views.push_back({});
  return views;
}

std::string viewName(const std::vector<std::string>& view, const std::vector<std::string>& all) {
  const std::vector<std::string>& names = view.empty() ? all : view;
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : "+") + n;
  return out;
}

}  // namespace

SensorRun runSensorStage(const scenes::LoadedScene& scene, const roadmap::Roadmap& roadmap,
                         const LabelFile& labels, const SweepSettings& settings,
                         const Progress& progress, const SweepInputNames& names) {
  requireValidSweepSettings(settings);
  if (!settings.focus.whole())
    throw InputError(
        "sensors: the cameras study chooses its own cameras and targets; leave the "
        "study's focus out");
  const LabelInfo& info = labels.info;
  if (info.cameras.size() < 2)
    throw InputError(names.labels +
                     ": cameras: the cameras study needs labels of two or more "
                     "cameras, the file has " +
                     std::to_string(info.cameras.size()));
  requireSightings(labels, names.labels, "the cameras study");

  SensorRun run;
  static_cast<StageQueries&>(run) =
      drawStageQueries(scene, roadmap, labels, settings, progress, names);
  const auto start = Clock::now();
  run.cameras = info.cameras;
  run.people = info.regions;
  run.weights = settings.weights;
  for (const double w : settings.weights)
    if (w < -1.0) run.violating_weights.push_back(w);
  const roadmap::RoadmapGraph& graph = roadmap.graph;
  const std::size_t regions = info.regions.size(), queries = run.queries.size();
  const auto sweep = [&](const FocusedSweep& f, std::span<const double> weights) {
    return runSweep(graph, *f.edges, regions, f.queries, weights, settings.threads,
                    labels.labels.blocked);
  };

  // Every view of the same queries, and the paths each view plans.
  std::vector<FocusedSweep> views;
  std::vector<SweepResult> plans;
  for (const auto& cameras : cameraViews(info.cameras)) {
    views.push_back(
        focusSweep(graph, labels, names.labels, run.queries, {cameras, {}, 1.0}, "sensors"));
    run.views.push_back(viewName(cameras, info.cameras));
    plans.push_back(sweep(views.back(), settings.weights));
    progress.throwIfCancelled();
  }
  for (std::size_t q = 0; q < queries; ++q)
    for (std::size_t w = 0; w < settings.weights.size(); ++w)
      for (std::size_t p = 0; p < plans.size(); ++p) {
        const PathRecord& path = plans[p].at(q, w);
        CameraRecord& r = run.camera_records.emplace_back();
        r.query = q, r.weight = w, r.plan = p, r.solved = path.solved;
        if (!path.solved) continue;
        r.length = path.length;
        r.length_ratio = plans[p].lengthRatio(q, w);
        for (std::size_t v = 0; v < views.size(); ++v)
          r.fraction.push_back(fractionOf(
              measurePath(path, *views[v].edges, views[v].queries[q]).violation, path.length));
      }

  // Targeted double agents through each view, each person in turn, the others ignored (one
  // sweep of the violating weights) or avoided as strongly as the target is sought.
  const std::size_t nv = run.violating_weights.size(), nviews = views.size();
  const auto views_of = cameraViews(info.cameras);
  std::vector<SweepResult> ignoring(nviews * regions), avoiding(nviews * regions * nv);
  for (std::size_t v = 0; v < nviews && nv; ++v)
    for (std::size_t person = 0; person < regions; ++person) {
      const std::vector<std::string> target{info.regions[person]};
      const std::size_t at = v * regions + person;
      ignoring[at] = sweep(focusSweep(graph, labels, names.labels, run.queries,
                                      {views_of[v], target, 1.0}, "sensors"),
                           run.violating_weights);
      for (std::size_t k = 0; k < nv; ++k) {
        const double w = run.violating_weights[k];
        avoiding[at * nv + k] = sweep(focusSweep(graph, labels, names.labels, run.queries,
                                                 {views_of[v], target, -w}, "sensors"),
                                      std::span<const double>(&run.violating_weights[k], 1));
      }
      progress.throwIfCancelled();
    }
  for (std::size_t q = 0; q < queries; ++q)
    for (std::size_t k = 0; k < nv; ++k) {
      std::size_t w = 0;
      while (settings.weights[w] != run.violating_weights[k]) ++w;
      for (std::size_t v = 0; v < nviews; ++v) {
        const FocusedSweep& view = views[v];
        const PathRecord& plain = plans[v].at(q, w);
        const double agnostic = plans[v].agnostic[q].solved ? plans[v].agnostic[q].length : 0.0;
        for (std::size_t person = 0; person < regions; ++person)
          for (const bool avoids : {false, true}) {
            const std::size_t at = v * regions + person;
            const PathRecord& path =
                avoids ? avoiding[at * nv + k].at(q, 0) : ignoring[at].at(q, k);
            TargetRecord& r = run.target_records.emplace_back();
            r.query = q, r.weight = w, r.view = v, r.person = person, r.avoids_others = avoids;
            r.solved = path.solved && plain.solved && agnostic > 0.0;
            if (!r.solved) continue;
            const double anyone = measurePath(path, *view.edges, view.queries[q]).violation;
            r.target_fraction = fractionOf(path.violation, path.length);
            r.others_fraction = fractionOf(anyone - path.violation, path.length);
            r.length_ratio = path.length / agnostic;
            r.untargeted_target_fraction = fractionOf(plain.seen[person], plain.length);
            r.untargeted_length_ratio = plain.length / agnostic;
          }
      }
    }
  run.seconds = secondsSince(start);
  return run;
}

std::string describeSensors(const SensorRun& run) {
  std::ostringstream s;
  s << run.cameras.size() << " cameras, " << run.people.size() << " people, " << run.queries.size()
    << " queries x " << run.weights.size() << " weights";
  // The agnostic paths (or the first weight's) through each view, as a quick look.
  std::size_t w = 0;
  while (w + 1 < run.weights.size() && std::abs(run.weights[w]) != 1.0) ++w;
  const std::size_t all = run.views.size() - 1;
  std::vector<double> sum(run.views.size(), 0.0);
  std::size_t n = 0;
  for (const CameraRecord& r : run.camera_records)
    if (r.solved && r.weight == w && r.plan == all) {
      for (std::size_t v = 0; v < r.fraction.size(); ++v) sum[v] += r.fraction[v];
      ++n;
    }
  s << "; at w = " << numberText(run.weights[w]) << " the paths violate";
  for (std::size_t v = 0; v < run.views.size(); ++v)
    s << (v ? ", " : " ") << fixed(n ? 100.0 * sum[v] / static_cast<double>(n) : 0.0, 2) << "% ("
      << run.views[v] << ")";
  s << ", " << fixed(run.seconds, 1) << " s";
  return s.str();
}

}  // namespace privmap::batch
