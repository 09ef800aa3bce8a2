#include "run_jobs.hpp"

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "privmap/batch/atomic_file.hpp"
#include "privmap/batch/label_command.hpp"
#include "privmap/batch/label_file.hpp"
#include "privmap/batch/output_folder.hpp"
#include "privmap/batch/python_scripts.hpp"
#include "privmap/batch/roadmap_io.hpp"
#include "privmap/batch/stopwatch.hpp"
#include "privmap/batch/text_format.hpp"
#include "privmap/roadmap/input_error.hpp"
#include "privmap/roadmap/roadmap_builder.hpp"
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

void runJob(RoadmapJob& job, StageLog& log) {
  const auto t0 = Clock::now();
  const std::string what = job.scene->stem + " " + job.group;
  if (fs::exists(job.file)) {
    try {
      const roadmap::Roadmap r = loadRoadmapFor(job.file, job.scene->loaded, job.group);
      job.checksum = r.checksum;
      job.vertices = r.graph.vertexCount();
      job.edges = r.graph.edgeCount();
      job.cached = true;
      log.line("[roadmap] " + what + ": cached (" + std::to_string(job.edges) + " edges)");
      return;
    } catch (const InputError& e) {
      log.line("[roadmap] " + what + ": cached file unusable (" + e.what() + "), rebuilding");
    }
  }
  const auto checker = job.scene->loaded.checker(job.group);
  const auto built = roadmap::buildRoadmap(
      checker, job.settings, scenes::validityHash(job.scene->loaded.scene, job.group));
  saveRoadmap(job.file, built.info, built.graph);
  job.checksum = loadRoadmap(job.file).checksum;
  job.vertices = built.graph.vertexCount();
  job.edges = built.graph.edgeCount();
  job.seconds = secondsSince(t0);
  log.line("[roadmap] " + what + ": built " + std::to_string(job.vertices) + " vertices, " +
           std::to_string(job.edges) + " edges in " + fixed(job.seconds, 1) + " s");
}

void runJob(LabelJob& job, StageLog& log) {
  const auto t0 = Clock::now();
  const RoadmapJob& r = *job.roadmap;
  const std::string what =
      r.scene->stem + " " + r.group + " (" + describeVisibility(job.visibility) + ")";
  if (fs::exists(job.file)) {
    try {
      const LabelFile l = loadLabels(job.file);
      requireLabelsForRoadmap(l, job.file.string(), loadRoadmap(r.file), r.file.string());
      requireLabelsForScene(l, job.file.string(),
                            scenes::visibilityHash(r.scene->loaded.scene, job.visibility),
                            r.scene->loaded.scene.file.string());
      job.checksum = l.checksum;
      job.cached = true;
      log.line("[labels] " + what + ": cached");
      return;
    } catch (const InputError& e) {
      log.line("[labels] " + what + ": cached file unusable (" + e.what() + "), relabelling");
    }
  }
  LabelCommandOptions o;
  o.scene = r.scene->loaded.scene.file;
  o.roadmap = r.file;
  o.output = job.file;
  o.visibility = job.visibility;
  o.resolution = job.resolution;
  o.threads = r.settings.threads;
  o.quiet = true;
  std::ostringstream line;
  labelCommand(o, line);
  job.checksum = loadLabels(job.file).checksum;
  job.seconds = secondsSince(t0);
  std::string text = line.str();
  if (!text.empty() && text.back() == '\n') text.pop_back();
  log.line("[labels] " + what + ": " + text.substr(text.find(':') + 2));
}

void runJob(SweepJob& job, StageLog& log) {
  const auto t0 = Clock::now();
  if (recordedInputsHash(job.options.output) == job.key.hex()) {
    job.cached = true;
    log.line("[sweep] " + job.study->name + ": cached");
    return;
  }
  std::ostringstream text;
  sweepCommand(job.options, text);
  job.seconds = secondsSince(t0);
  std::string first = text.str().substr(0, text.str().find('\n'));
  log.line("[sweep] " + job.study->name + ": " + first.substr(first.find(':') + 2));
}

void runJob(CrowdJob& job, StageLog& log) {
  const auto t0 = Clock::now();
  const std::string name = job.study->name;
  if (recordedInputsHash(job.folder) == job.key.hex()) {
    job.cached = true;
    log.line("[crowd] " + name + ": cached");
    return;
  }
  const roadmap::Roadmap r = loadRoadmap(job.roadmap->file);
  const json manifest = {{"study", name},
                         {"title", job.study->title},
                         {"scene", job.scene->stem},
                         {"command", job.command}};
  const CrowdStudySummary summary =
      runCrowdStudy(job.scene->loaded, job.study->group, r, job.settings, job.folder, manifest,
                    [&](const std::string& line) { log.line("[crowd] " + name + ": " + line); });
  job.seconds = secondsSince(t0);
  log.line("[crowd] " + name + ": " + std::to_string(summary.instances) + " crowds, " +
           std::to_string(summary.solved) + "/" + std::to_string(summary.runs) + " solved in " +
           fixed(job.seconds, 1) + " s");
}

void runJob(FigureJob& f, const fs::path& figures, StageLog& log) {
  const fs::path prefix = figures / f.name;
  const fs::path stamp = figures / ("." + f.name + ".key");
  if (fs::exists(prefix.string() + ".png") && fs::exists(prefix.string() + ".pdf") &&
      readFileOr(stamp, "") == f.key.hex()) {
    f.cached = f.drawn = true;
    return;
  }
  const auto t0 = Clock::now();
  std::vector<std::string> args = f.args;
  args.push_back("-o");
  args.push_back(prefix.string());
  f.drawn = runPythonScript(f.script, args, /*quiet_stdout=*/true) == 0;
  f.seconds = secondsSince(t0);
  if (f.drawn) writeFileAtomically(stamp, f.key.hex());
  log.line("[figure] " + f.name +
           (f.drawn ? ": drawn in " + fixed(f.seconds, 1) + " s"
                    : ": " + f.script + " failed (see above)"));
}

}  // namespace privmap::batch::run
