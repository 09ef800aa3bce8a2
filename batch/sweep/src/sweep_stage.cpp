#include "privmap/sweep/sweep_stage.hpp"

#include <sstream>

#include "privmap/foundation/input_error.hpp"
#include "privmap/foundation/stopwatch.hpp"
#include "privmap/foundation/text_format.hpp"
#include "privmap/labels/label_rig.hpp"
#include "privmap/scenes/occluders.hpp"
#include "privmap/scenes/scene_hash.hpp"

namespace privmap::batch {

SettingCheck checkQueryCount(double queries, bool allow_large) {
  return checkSize(queries, {1, 1e5, 1e8, "queries"}, allow_large);
}

SettingCheck checkWeightCount(double weights, bool allow_large) {
  return checkSize(weights, {1, 1e4, 1e6, "weights"}, allow_large);
}

void requireValidSweepSettings(const SweepSettings& settings, std::string_view lift_hint) {
  require(checkWeightCount(static_cast<double>(settings.weights.size()), settings.allow_large),
          "--weights", lift_hint);
  for (const double w : settings.weights) requireValidPrivacyWeight(w, "--weights");
  require(checkQueryCount(static_cast<double>(settings.queries), settings.allow_large), "--queries",
          lift_hint);
}

void requireSweepInputsMatch(const scenes::LoadedScene& scene, const roadmap::Roadmap& roadmap,
                             const LabelFile& labels, const SweepInputNames& names) {
  roadmap::requireRoadmapMatches(roadmap, names.roadmap,
                                 scenes::validityHash(scene.scene, roadmap.info.group), names.scene,
                                 roadmap.info.group);
  requireLabelsForRoadmap(labels, names.labels, roadmap, names.roadmap);
  const auto cameras = scene.scene.labelCameras(roadmap.info.group, labels.info.cameras,
                                                names.labels + ": camera names");
  requireLabelsForScene(labels, names.labels,
                        scenes::visibilityHash(scene.scene, labels.info.visibility, cameras),
                        names.scene);
}

StageQueries drawStageQueries(const scenes::LoadedScene& scene, const roadmap::Roadmap& roadmap,
                              const LabelFile& labels, const SweepSettings& settings,
                              const Progress& progress, const SweepInputNames& names) {
  requireSweepInputsMatch(scene, roadmap, labels, names);
  const auto start = Clock::now();
  const roadmap::ConfigurationChecker checker = scene.checker(roadmap.info.group);
  const LabelRig rig(scene, checker, labels.info.visibility, labels.info.cameras,
                     labels.info.resolution, names.labels + ": camera names");
  const EdgeLabeller& labeller = rig.labeller();
  QueryOptions options;
  options.count = settings.queries;
  options.seed = settings.seed;
  options.vertices = settings.query_vertices;
  options.threads = settings.threads;
  options.first = settings.first_query;
  options.only = settings.query_count;
  StageQueries drawn;
  drawn.queries = makeQueries(roadmap.graph, labeller, roadmap.info.resolution, options);
  drawn.query_seconds = secondsSince(start);
  for (const SweepQuery& query : drawn.queries)
    drawn.unattached += query.start.connections.empty() || query.goal.connections.empty();
  progress.throwIfCancelled();
  return drawn;
}

SweepRun runSweepStage(const scenes::LoadedScene& scene, const roadmap::Roadmap& roadmap,
                       const LabelFile& labels, const SweepSettings& settings,
                       const Progress& progress, const SweepInputNames& names) {
  requireValidSweepSettings(settings);
  // The queries, connected and labelled once with the labels' own settings.
  SweepRun run;
  static_cast<StageQueries&>(run) =
      drawStageQueries(scene, roadmap, labels, settings, progress, names);

  // What the weights see: the labels' cameras and people the settings choose.
  FocusedSweep focused = focusSweep(roadmap.graph, labels, names.labels, run.queries,
                                    settings.focus, settings.focus_field);
  run.queries = std::move(focused.queries);
  // Labels of a crowd instance carry the edges its people block.
  run.result = runSweep(roadmap.graph, *focused.edges, labels.info.regions.size(), run.queries,
                        settings.weights, settings.threads, labels.labels.blocked);
  for (const auto& record : run.result.records) run.solved += record.solved;
  return run;
}

std::string describeSweep(const SweepRun& run) {
  const std::size_t queries = run.queries.size(), weights = run.result.weights.size();
  std::ostringstream s;
  s << queries << " queries x " << weights << " weights, " << run.solved << "/" << queries * weights
    << " solved (" << run.unattached << " queries unattached), queries "
    << fixed(run.query_seconds, 1) << " s (connected and labelled once), searches "
    << fixed(run.result.seconds, 2) << " s";
  return s.str();
}

}  // namespace privmap::batch
