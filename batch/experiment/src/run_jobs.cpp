#include "run_jobs.hpp"

#include <fstream>
#include <nlohmann/json.hpp>

#include "privmap/experiment/crowd_study_folder.hpp"
#include "privmap/experiment/python_scripts.hpp"
#include "privmap/foundation/atomic_file.hpp"
#include "privmap/foundation/input_error.hpp"
#include "privmap/foundation/output_folder.hpp"
#include "privmap/foundation/stopwatch.hpp"
#include "privmap/foundation/text_format.hpp"
#include "privmap/labels/label_file.hpp"
#include "privmap/labels/label_stage.hpp"
#include "privmap/roadmap/roadmap_builder.hpp"
#include "privmap/scenes/loaded_scene.hpp"
#include "privmap/scenes/scene_hash.hpp"

namespace privmap::batch::run {

namespace fs = std::filesystem;
using nlohmann::json;

std::string key16(const ContentHash& h) { return h.hex().substr(0, 16); }

std::string readFileOr(const fs::path& file, const std::string& fallback) {
  std::ifstream in(file);
  if (!in) return fallback;
  return {std::istreambuf_iterator<char>(in), {}};
}

nlohmann::json readStageSummary(const fs::path& folder) {
  const auto j = nlohmann::json::parse(readFileOr(folder / "summary.json", "null"), nullptr, false);
  return j.is_discarded() ? nlohmann::json() : j;
}

void runJob(RoadmapJob& job, StageContext& log) {
  const auto t0 = Clock::now();
  const std::string what = job.scene->stem + " " + job.group;
  const auto keep = [&](roadmap::Roadmap r) {
    job.checksum = r.checksum;
    job.vertices = r.graph.vertexCount();
    job.edges = r.graph.edgeCount();
    job.roadmap = std::make_shared<const roadmap::Roadmap>(std::move(r));
  };
  if (fs::exists(job.file)) {
    try {
      keep(scenes::loadRoadmapFor(job.file, job.scene->loaded, job.group));
      job.cached = true;
      log.line("[roadmap] " + what + ": cached (" + std::to_string(job.edges) + " edges)");
      return;
    } catch (const InputError& e) {
      log.line("[roadmap] " + what + ": cached file unusable (" + e.what() + "), rebuilding");
    }
  }
  const auto checker = job.scene->loaded.checker(job.group);
  const auto built =
      roadmap::buildRoadmap(checker, job.settings,
                            scenes::validityHash(job.scene->loaded.scene, job.group), log.progress);
  const std::string bytes = roadmap::serializeRoadmap(built.info, built.graph);
  writeFileAtomically(job.file, bytes);
  keep(roadmap::parseRoadmap(bytes, job.file.string()));  // what the file holds, checksum too
  job.seconds = secondsSince(t0);
  log.line("[roadmap] " + what + ": built " + std::to_string(job.vertices) + " vertices, " +
           std::to_string(job.edges) + " edges in " + fixed(job.seconds, 1) + " s");
}

void runJob(LabelJob& job, StageContext& log) {
  const auto t0 = Clock::now();
  const RoadmapJob& r = *job.roadmap;
  const scenes::LoadedScene& scene = r.scene->loaded;
  const std::string what =
      r.scene->stem + " " + r.group + " (" + describeVisibility(job.visibility) + ")";
  const auto keep = [&](LabelFile l) {
    job.checksum = l.checksum;
    job.labels = std::make_shared<const LabelFile>(std::move(l));
  };
  if (fs::exists(job.file)) {
    try {
      LabelFile l = loadLabels(job.file);
      requireLabelsForRoadmap(l, job.file.string(), *r.roadmap, r.file.string());
      requireLabelsForScene(
          l, job.file.string(),
          scenes::visibilityHash(scene.scene, job.visibility,
                                 scene.scene.labelCameras(r.group, job.cameras, "cameras")),
          scene.scene.file.string());
      keep(std::move(l));
      job.cached = true;
      log.line("[labels] " + what + ": cached");
      return;
    } catch (const InputError& e) {
      log.line("[labels] " + what + ": cached file unusable (" + e.what() + "), relabelling");
    }
  }
  LabelSettings settings;
  settings.visibility = job.visibility;
  settings.resolution = job.resolution;
  settings.cameras = job.cameras;
  settings.threads = r.settings.threads;
  settings.allow_large = job.allow_large;
  const LabelResult result = computeLabels(scene, *r.roadmap, settings, log.progress,
                                           scene.scene.file.string(), r.file.string());
  const std::string bytes = serializeLabels(result.info, result.labels);
  writeFileAtomically(job.file, bytes);
  keep(parseLabels(bytes, job.file.string()));
  job.seconds = secondsSince(t0);
  log.line("[labels] " + what + ": " +
           describeLabelling(result.stats, job.visibility, bytes.size()) + " -> " +
           job.file.string());
}

void runJob(SweepJob& job, const SceneEntry& scene, StageContext& log) {
  const auto t0 = Clock::now();
  if (recordedInputsHash(job.options.output) == job.key.hex()) {
    job.cached = true;
    log.line("[sweep] " + job.study->name + ": cached");
    return;
  }
  const RoadmapJob& r = *job.labels->roadmap;
  const StageFolderInputs inputs{scene.loaded, *r.roadmap, *job.labels->labels, scene.file_hash,
                                 job.key};
  OutputFolder folder(job.options.output, job.key);
  const SweepInputNames names{job.options.scene.string(), r.file.string(),
                              job.labels->file.string()};
  const SweepRun run = runSweepStage(scene.loaded, *r.roadmap, *job.labels->labels, job.options,
                                     log.progress, names);
  writeSweepFolder(folder, run, job.options, inputs);
  folder.commit();
  job.seconds = secondsSince(t0);
  log.line("[sweep] " + job.study->name + ": " + describeSweep(run) + " -> " +
           job.options.output.string());
}

json crowdManifestFields(const CrowdJob& job) {
  return {{"study", job.study->name},
          {"title", job.study->title},
          {"scene", job.scene->stem},
          {"command", job.command}};
}

void runJob(CrowdJob& job, StageContext& log) {
  const auto t0 = Clock::now();
  const std::string name = job.study->name;
  if (recordedInputsHash(job.folder) == job.key.hex()) {
    job.cached = true;
    log.line("[crowd] " + name + ": cached");
    return;
  }
  const CrowdStudySummary summary = writeCrowdStudy(
      job.scene->loaded, job.scene->file_hash, job.study->group, *job.roadmap->roadmap,
      job.settings, job.folder, crowdManifestFields(job),
      [&](const std::string& line) { log.line("[crowd] " + name + ": " + line); }, log.progress);
  job.seconds = secondsSince(t0);
  log.line("[crowd] " + name + ": " + std::to_string(summary.instances) + " crowds, " +
           std::to_string(summary.solved) + "/" + std::to_string(summary.runs) + " solved in " +
           fixed(job.seconds, 1) + " s");
}

namespace {

fs::path stampOf(const FigureJob& f, const fs::path& figures) {
  return figures / ("." + f.name + ".key");
}

/// The figure's PNG and PDF exist and were drawn from the same inputs (its stamp holds the key).
bool figureCached(const FigureJob& f, const fs::path& figures) {
  const std::string prefix = (figures / f.name).string();
  return fs::exists(prefix + ".png") && fs::exists(prefix + ".pdf") &&
         readFileOr(stampOf(f, figures), "") == f.key.hex();
}

/// plot_batch.py's results, one {"status", "seconds"} per job; empty when it left none.
json readBatchResults(const fs::path& file, std::size_t jobs) {
  const json results = json::parse(readFileOr(file, ""), nullptr, /*allow_exceptions=*/false);
  return results.is_array() && results.size() == jobs ? results : json::array();
}

}  // namespace

void runFigureJobs(std::vector<FigureJob>& figures_to_draw, const fs::path& figures,
                   std::size_t workers, StageContext& log) {
  std::vector<FigureJob*> pending;
  json jobs = json::array();
  for (FigureJob& f : figures_to_draw) {
    if (figureCached(f, figures)) {
      f.cached = f.drawn = true;
      continue;
    }
    std::vector<std::string> args = f.args;
    args.push_back("-o");
    args.push_back((figures / f.name).string());
    jobs.push_back({{"script", f.script}, {"args", std::move(args)}});
    pending.push_back(&f);
  }
  if (pending.empty()) return;

  const auto t0 = Clock::now();
  const fs::path jobs_file = figures / ".plot_jobs.json",
                 results_file = figures / ".plot_results.json";
  writeFileAtomically(jobs_file, jobs.dump(1) + "\n");
  fs::remove(results_file);
  runPythonScript("plot_batch.py",
                  {jobs_file.string(), results_file.string(), "--workers", std::to_string(workers)},
                  /*quiet_stdout=*/true);
  const json results = readBatchResults(results_file, pending.size());
  for (std::size_t i = 0; i < pending.size(); ++i) {
    FigureJob& f = *pending[i];
    f.drawn = !results.empty() && results[i].value("status", 1) == 0;
    f.seconds = results.empty() ? 0.0 : results[i].value("seconds", 0.0);
    if (f.drawn) writeFileAtomically(stampOf(f, figures), f.key.hex());
    log.line("[figure] " + f.name +
             (f.drawn ? ": drawn in " + fixed(f.seconds, 1) + " s"
                      : ": " + f.script + " failed (see above)"));
  }
  std::error_code ignored;
  fs::remove(jobs_file, ignored);
  fs::remove(results_file, ignored);
  log.line("[figure] " + std::to_string(pending.size()) + " figures from one Python start-up (" +
           std::to_string(workers) + " workers), " + fixed(secondsSince(t0), 1) + " s");
}

}  // namespace privmap::batch::run
