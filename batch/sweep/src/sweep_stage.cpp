#include "privmap/sweep/sweep_stage.hpp"

#include <sstream>

#include "privmap/foundation/input_error.hpp"
#include "privmap/foundation/stopwatch.hpp"
#include "privmap/foundation/text_format.hpp"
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
  requireLabelsForScene(labels, names.labels,
                        scenes::visibilityHash(scene.scene, labels.info.visibility), names.scene);
}

std::vector<SweepQuery> drawStageQueries(const scenes::LoadedScene& scene,
                                         const roadmap::Roadmap& roadmap, const LabelFile& labels,
                                         const QueryOptions& options) {
  const roadmap::ConfigurationChecker checker = scene.checker(roadmap.info.group);
  const kernels::VisibilityKernel kernel =
      scenes::visibilityKernel(scene.scene, scene.device, labels.info.visibility);
  const EdgeLabeller labeller(checker, kernel, labels.info.resolution);
  return makeQueries(roadmap.graph, labeller, roadmap.info.resolution, options);
}

SweepRun runSweepStage(const scenes::LoadedScene& scene, const roadmap::Roadmap& roadmap,
                       const LabelFile& labels, const SweepSettings& settings,
                       const Progress& progress, const SweepInputNames& names) {
  requireValidSweepSettings(settings);
  requireSweepInputsMatch(scene, roadmap, labels, names);

  // The queries, connected and labelled once with the labels' own settings.
  SweepRun run;
  const auto query_start = Clock::now();
  QueryOptions q;
  q.count = settings.queries;
  q.seed = settings.seed;
  q.vertices = settings.query_vertices;
  q.threads = settings.threads;
  run.queries = drawStageQueries(scene, roadmap, labels, q);
  run.query_seconds = secondsSince(query_start);
  progress.throwIfCancelled();

  const EdgeMeasures edges(roadmap.graph, labels.labels, labels.info.bundleRays());
  // Labels of a crowd instance carry the edges its people block.
  run.result = runSweep(roadmap.graph, edges, labels.info.regions.size(), run.queries,
                        settings.weights, settings.threads, labels.labels.blocked);
  for (const auto& query : run.queries)
    run.unattached += query.start.connections.empty() || query.goal.connections.empty();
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
