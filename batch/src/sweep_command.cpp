#include "privmap/batch/sweep_command.hpp"

#include <chrono>
#include <sstream>

#include "privmap/batch/label_file.hpp"
#include "privmap/batch/loaded_scene.hpp"
#include "privmap/batch/output_folder.hpp"
#include "privmap/batch/roadmap_io.hpp"
#include "privmap/batch/run_manifest.hpp"
#include "privmap/batch/stopwatch.hpp"
#include "privmap/batch/sweep_outputs.hpp"
#include "privmap/batch/text_format.hpp"
#include "privmap/roadmap/input_error.hpp"
#include "privmap/roadmap/privacy_cost.hpp"
#include "privmap/scenes/occluders.hpp"
#include "privmap/scenes/scene_hash.hpp"

namespace privmap::batch {

namespace {

using nlohmann::json;


}  // namespace

ContentHash sweepInputsHash(const ContentHash& scene_file, const ContentHash& roadmap_checksum,
                            const ContentHash& labels_checksum, const SweepOptions& o) {
  Hasher h;
  h.string("privmap sweep v2");  // bump when runs.csv or summary.json change
  h.hash(scene_file).hash(roadmap_checksum).hash(labels_checksum);
  h.f64s(o.weights).u64(o.queries).u64(o.seed).u64(o.query_vertices).u64(o.save_paths);
  return h.digest();
}

std::string SweepSummaryLine::line() const {
  std::ostringstream s;
  s << "sweep: " << queries << " queries x " << weights << " weights, " << solved << "/"
    << queries * weights << " solved (" << unattached << " queries unattached), queries "
    << fixed(query_seconds, 1) << " s (connected and labelled once), searches "
    << fixed(search_seconds, 2) << " s";
  if (!output.empty()) s << " -> " << output.string();
  return s.str();
}

SweepSummaryLine sweepCommand(const SweepOptions& options, std::ostream& out) {
  if (options.weights.empty()) throw InputError("--weights: at least one weight is needed");
  for (const double w : options.weights) roadmap::requireValidPrivacyWeight(w, "--weights");
  if (options.queries == 0) throw InputError("--queries: at least one query is needed");

  // Inputs, each checked against the others.
  const LoadedScene scene = LoadedScene::load(options.scene);
  const LabelFile labels = loadLabels(options.labels);
  const roadmap::Roadmap r = loadRoadmap(options.roadmap);
  roadmap::requireRoadmapMatches(r, options.roadmap.string(),
                                 scenes::validityHash(scene.scene, r.info.group),
                                 options.scene.string(), r.info.group);
  requireLabelsForRoadmap(labels, options.labels.string(), r, options.roadmap.string());
  const ContentHash visibility = scenes::visibilityHash(scene.scene, labels.info.visibility);
  requireLabelsForScene(labels, options.labels.string(), visibility, options.scene.string());

  Hasher scene_file;
  scene_file.fileBytes(options.scene);
  const ContentHash inputs = sweepInputsHash(scene_file.digest(), r.checksum, labels.checksum, options);
  OutputFolder folder(options.output, inputs);  // refuses a folder of other results up front

  // The queries, connected and labelled once with the labels' own settings.
  const auto query_start = Clock::now();
  const roadmap::ConfigurationChecker checker = scene.checker(r.info.group);
  const kernels::VisibilityKernel kernel =
      scenes::visibilityKernel(scene.scene, scene.device, labels.info.visibility);
  const EdgeLabeller labeller(checker, kernel, labels.info.resolution);
  QueryOptions q;
  q.count = options.queries;
  q.seed = options.seed;
  q.vertices = options.query_vertices;
  q.threads = options.threads;
  const std::vector<SweepQuery> queries = makeQueries(r.graph, labeller, r.info.resolution, q);
  const double query_seconds = secondsSince(query_start);

  const EdgeMeasures edges(r.graph, labels.labels, labels.info.bundleRays());
  // Labels of a crowd instance carry the edges its people block.
  const SweepResult result = runSweep(r.graph, edges, labels.info.regions.size(), queries,
                                      options.weights, options.threads, labels.labels.blocked);

  const bool has_exposure = labels.info.bundleRays() > 0;
  const json summary = sweepSummary(result, labels.info.regions, has_exposure);
  SweepSummaryLine line;
  line.queries = queries.size();
  line.weights = options.weights.size();
  for (const auto& query : queries)
    line.unattached += query.start.connections.empty() || query.goal.connections.empty();
  for (const auto& record : result.records) line.solved += record.solved;
  line.query_seconds = query_seconds;
  line.search_seconds = result.seconds;
  line.output = options.output;

  const bool rays = labels.info.visibility.model == kernels::VisibilityModel::Rays;
  json manifest = {
      {"format", "privmap-sweep"},
      {"version", 1},
      {"inputs_hash", inputs.hex()},
      {"command", options.command},
      {"created", utcNow()},
      {"scene", scene.scene.file.stem().string()},
      {"group", r.info.group},
      {"settings",
       {{"weights", options.weights},
        {"queries", options.queries},
        {"seed", options.seed},
        {"query_vertices", options.query_vertices},
        {"save_paths", options.save_paths},
        {"threads", options.threads}}},
      {"inputs",
       {{"scene",
         {{"path", options.scene.string()},
          {"file_hash", scene_file.digest().hex()},
          {"validity_hash", r.info.scene_hash.hex()},
          {"visibility_hash", visibility.hex()}}},
        {"roadmap",
         {{"path", options.roadmap.string()},
          {"checksum", r.checksum.hex()},
          {"vertices", r.graph.vertexCount()},
          {"edges", r.graph.edgeCount()},
          {"seed", r.info.seed},
          {"resolution", r.info.resolution}}},
        {"labels",
         {{"path", options.labels.string()},
          {"checksum", labels.checksum.hex()},
          {"model", rays ? "rays" : "analytic"},
          {"occlusion", rays && labels.info.visibility.occlusion},
          {"rays", rays ? json(labels.info.visibility.rays) : json(nullptr)},
          {"resolution", labels.info.resolution},
          {"regions", labels.info.regions}}}}},
      {"results",
       {{"solved", line.solved},
        {"unattached_queries", line.unattached},
        {"query_seconds", query_seconds},
        {"search_seconds", result.seconds}}},
      {"build", buildInfo()},
      {"machine", machineInfo()}};

  folder.write("runs.csv", runsCsv(result, labels.info.regions, has_exposure));
  folder.write("timings.csv", timingsCsv(result));
  folder.write("summary.json", summary.dump(2) + "\n");
  if (options.save_paths) folder.write("paths.jsonl", pathsJsonl(result, r.graph, queries));
  folder.write("manifest.json", manifest.dump(2) + "\n");
  folder.commit();

  out << line.line() << '\n';
  out << "  weight  solved  violation mean  median   length mean  ratio mean\n";
  for (const auto& w : summary["weights"]) {
    char row[160];
    const auto num = [](const json& v) { return v.is_null() ? std::nan("") : v.get<double>(); };
    std::snprintf(row, sizeof row, "  %6g  %3zu/%-3zu  %14.4f  %6.4f  %12.3f  %10.3f\n",
                  w["weight"].get<double>(), w["solved"].get<std::size_t>(),
                  w["queries"].get<std::size_t>(), num(w["violation_fraction"]["mean"]),
                  num(w["violation_fraction"]["median"]), num(w["length"]["mean"]),
                  num(w["length_ratio_mean"]));
    out << row;
  }
  return line;
}

}  // namespace privmap::batch
