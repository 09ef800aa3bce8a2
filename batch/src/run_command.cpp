#include "privmap/batch/run_command.hpp"

#include <tbb/global_control.h>
#include <tbb/task_group.h>

#include <chrono>
#include <fstream>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <sstream>

#include "privmap/batch/atomic_file.hpp"
#include "privmap/batch/crowd_study.hpp"
#include "privmap/batch/edge_labeller.hpp"
#include "privmap/batch/experiment.hpp"
#include "privmap/batch/label_command.hpp"
#include "privmap/batch/label_file.hpp"
#include "privmap/batch/loaded_scene.hpp"
#include "privmap/batch/output_folder.hpp"
#include "privmap/batch/python_scripts.hpp"
#include "privmap/batch/roadmap_io.hpp"
#include "privmap/batch/run_manifest.hpp"
#include "privmap/batch/run_report.hpp"
#include "privmap/batch/stopwatch.hpp"
#include "privmap/batch/sweep_command.hpp"
#include "privmap/batch/text_format.hpp"
#include "privmap/roadmap/input_error.hpp"
#include "privmap/roadmap/roadmap_builder.hpp"
#include "privmap/scenes/occluders.hpp"
#include "privmap/scenes/scene_hash.hpp"

namespace privmap::batch {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;


std::string key16(const ContentHash& h) { return h.hex().substr(0, 16); }

/// Stage lines from concurrent tasks, one whole line at a time.
class StageLog {
 public:
  explicit StageLog(std::ostream& out) : out_(out) {}
  void line(const std::string& text) {
    const std::lock_guard lock(mutex_);
    out_ << text << '\n' << std::flush;
  }

 private:
  std::ostream& out_;
  std::mutex mutex_;
};

struct SceneEntry {
  LoadedScene loaded;
  ContentHash file_hash;
  std::string stem;
};

struct RoadmapJob {
  const SceneEntry* scene = nullptr;
  std::string group;
  roadmap::RoadmapSettings settings;
  ContentHash key;
  fs::path file;
  // Results.
  ContentHash checksum;
  bool cached = false;
  double seconds = 0.0;
  std::size_t vertices = 0, edges = 0;
};

struct LabelJob {
  const RoadmapJob* roadmap = nullptr;
  kernels::VisibilitySettings visibility;
  std::optional<double> resolution;
  ContentHash key;
  fs::path file;
  ContentHash checksum;
  bool cached = false;
  double seconds = 0.0;
};

struct SweepJob {
  const Study* study = nullptr;
  const LabelJob* labels = nullptr;
  SweepOptions options;
  ContentHash key;
  bool cached = false;
  double seconds = 0.0;
  std::string line;
};

struct CrowdJob {
  const Study* study = nullptr;
  const RoadmapJob* roadmap = nullptr;
  CrowdStudySettings settings;
  ContentHash key;
  fs::path folder;
  bool cached = false;
  double seconds = 0.0;
};

struct FigureJob {
  std::string name;  ///< figures/<name>.png|pdf
  std::string script;
  std::vector<std::string> args;
  ContentHash key;
  bool cached = false, drawn = false;
  double seconds = 0.0;
};

/// The output folder is ours: empty, new, or holding a run of this experiment.
void claimOutputFolder(const fs::path& folder, const std::string& experiment) {
  std::error_code ec;
  if (!fs::exists(folder, ec)) return;
  if (!fs::is_directory(folder, ec)) throw InputError(folder.string() + ": exists and is not a folder");
  if (fs::is_empty(folder, ec)) return;
  std::ifstream in(folder / "run.json");
  const json run = in ? json::parse(in, nullptr, false) : json();
  if (!run.is_object() || !run.contains("experiment_name"))
    throw InputError(folder.string() +
                     ": exists and is not a privmap run folder (no run.json); choose another -o");
  if (run["experiment_name"] != experiment)
    throw InputError(folder.string() + ": holds the run of experiment '" +
                     run["experiment_name"].get<std::string>() + "', not '" + experiment +
                     "'; choose another -o");
}

/// Points studies/<name> at its current sweep folder (relative link, replaced atomically).
void linkStudy(const fs::path& root, const std::string& name, const fs::path& sweep_folder) {
  const fs::path link = root / "studies" / name;
  const fs::path temp = root / "studies" / ("." + name + ".link");
  std::error_code ec;
  fs::remove(temp, ec);
  fs::create_directory_symlink(fs::path("..") / fs::relative(sweep_folder, root), temp);
  fs::rename(temp, link);
}

std::string readFileOr(const fs::path& file, const std::string& fallback) {
  std::ifstream in(file);
  if (!in) return fallback;
  return {std::istreambuf_iterator<char>(in), {}};
}

}  // namespace

RunSummary runExperiment(const RunOptions& options, std::ostream& out, std::ostream& log_stream) {
  const auto run_start = Clock::now();
  const Experiment experiment = loadExperiment(options.experiment);
  const fs::path root = options.output.empty() ? fs::path("out") / experiment.name : options.output;
  claimOutputFolder(root, experiment.name);
  for (const char* sub :
       {"cache/roadmaps", "cache/labels", "cache/sweeps", "cache/crowds", "studies", "figures"})
    fs::create_directories(root / sub);
  StageLog log(log_stream);
  std::optional<tbb::global_control> limit;
  if (options.threads)
    limit.emplace(tbb::global_control::max_allowed_parallelism, options.threads);
  std::vector<std::pair<std::string, double>> stage_seconds;
  RunSummary summary;
  summary.studies = experiment.studies.size();

  // Scenes, loaded once each.
  auto stage_start = Clock::now();
  std::map<fs::path, SceneEntry> scenes;
  for (const Study& s : experiment.studies) {
    if (scenes.count(s.scene)) continue;
    SceneEntry e{LoadedScene::load(s.scene), {}, s.scene.stem().string()};
    Hasher h;
    h.fileBytes(s.scene);
    e.file_hash = h.digest();
    scenes.emplace(s.scene, std::move(e));
  }

  // Stage 1: roadmaps, one per distinct (scene validity, group, settings).
  std::map<std::string, RoadmapJob> roadmaps;  // by key hex
  std::vector<RoadmapJob*> study_roadmap;
  for (const Study& s : experiment.studies) {
    const SceneEntry& scene = scenes.at(s.scene);
    roadmap::RoadmapSettings settings;
    settings.vertices = s.roadmap.vertices.value_or(roadmap::defaultVertexCount(s.group));
    settings.seed = s.roadmap.seed;
    settings.threads = options.threads;
    Hasher h;
    h.string("privmap run roadmap v1").hash(scenes::validityHash(scene.loaded.scene, s.group));
    h.string(s.group).u64(settings.vertices).u64(settings.seed);
    h.u64(static_cast<std::uint64_t>(settings.builder)).f64(settings.resolution);
    const ContentHash key = h.digest();
    auto [it, fresh] = roadmaps.try_emplace(key.hex());
    if (fresh) {
      RoadmapJob& job = it->second;
      job.scene = &scene;
      job.group = s.group;
      job.settings = settings;
      job.key = key;
      job.file = root / "cache/roadmaps" / (scene.stem + "_" + s.group + "_" + key16(key) + ".roadmap");
    }
    study_roadmap.push_back(&it->second);
  }
  {
    tbb::task_group tasks;
    for (auto& [hex, job] : roadmaps)
      tasks.run([&job, &log] {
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
      });
    tasks.wait();
  }
  stage_seconds.push_back({"roadmaps", secondsSince(stage_start)});

  // Stage 2: labels, one per distinct (roadmap, visibility, resolution).
  stage_start = Clock::now();
  std::map<std::string, LabelJob> label_jobs;
  std::vector<LabelJob*> study_labels;
  for (std::size_t i = 0; i < experiment.studies.size(); ++i) {
    const Study& s = experiment.studies[i];
    if (s.crowd) {  // labelled per crowd instance, in the crowd stage
      study_labels.push_back(nullptr);
      continue;
    }
    const RoadmapJob& r = *study_roadmap[i];
    const double resolution = s.labels.resolution.value_or(r.settings.resolution);
    Hasher h;
    h.string("privmap run labels v1").hash(r.checksum);
    h.hash(scenes::visibilityHash(r.scene->loaded.scene, s.labels.visibility)).f64(resolution);
    const ContentHash key = h.digest();
    auto [it, fresh] = label_jobs.try_emplace(key.hex());
    if (fresh) {
      LabelJob& job = it->second;
      job.roadmap = &r;
      job.visibility = s.labels.visibility;
      job.resolution = s.labels.resolution;
      job.key = key;
      const bool rays = s.labels.visibility.model == kernels::VisibilityModel::Rays;
      job.file = root / "cache/labels" /
                 (r.scene->stem + "_" + r.group + "_" + (rays ? "rays" : "analytic") + "_" +
                  key16(key) + ".labels");
    }
    study_labels.push_back(&it->second);
  }
  {
    tbb::task_group tasks;
    for (auto& [hex, job] : label_jobs)
      tasks.run([&job, &log] {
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
      });
    tasks.wait();
  }
  stage_seconds.push_back({"labels", secondsSince(stage_start)});

  // Stage 3: sweeps, one per study, and the crowd studies.
  stage_start = Clock::now();
  std::vector<SweepJob> sweeps;
  std::vector<CrowdJob> crowds;
  for (std::size_t i = 0; i < experiment.studies.size(); ++i) {
    const Study& s = experiment.studies[i];
    if (s.crowd) {
      CrowdJob& job = crowds.emplace_back();
      job.study = &s;
      job.roadmap = study_roadmap[i];
      job.settings.spec = s.crowd->spec;
      job.settings.sizes = s.crowd->sizes;
      job.settings.seeds = s.crowd->seeds;
      CrowdInstanceSettings& c = job.settings.instance;
      c.rays = s.labels.visibility.rays;
      c.label_resolution = s.labels.resolution.value_or(job.roadmap->settings.resolution);
      c.weights = s.weights;
      c.queries = s.queries;
      c.query_seed = s.seed;
      c.threads = options.threads;
      job.key = crowdStudyInputsHash(scenes.at(s.scene).file_hash, job.roadmap->checksum,
                                     job.settings);
      job.folder = root / "cache/crowds" / (s.name + "_" + key16(job.key));
      continue;
    }
    SweepJob& job = sweeps.emplace_back();
    job.study = &s;
    job.labels = study_labels[i];
    SweepOptions& o = job.options;
    o.scene = s.scene;
    o.roadmap = job.labels->roadmap->file;
    o.labels = job.labels->file;
    o.weights = s.weights;
    o.queries = s.queries;
    o.seed = s.seed;
    o.threads = options.threads;
    o.command = options.command + "  # study " + s.name;
    job.key = sweepInputsHash(scenes.at(s.scene).file_hash, job.labels->roadmap->checksum,
                              job.labels->checksum, o);
    o.output = root / "cache/sweeps" / (s.name + "_" + key16(job.key));
  }
  {
    tbb::task_group tasks;
    for (SweepJob& job : sweeps)
      tasks.run([&job, &log] {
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
      });
    for (CrowdJob& job : crowds)
      tasks.run([&job, &log, &scenes, &options] {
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
                               {"scene", scenes.at(job.study->scene).stem},
                               {"command", options.command + "  # study " + name}};
        const CrowdStudySummary summary = runCrowdStudy(
            scenes.at(job.study->scene).loaded, job.study->group, r, job.settings, job.folder,
            manifest, [&](const std::string& line) { log.line("[crowd] " + name + ": " + line); });
        job.seconds = secondsSince(t0);
        log.line("[crowd] " + name + ": " + std::to_string(summary.instances) + " crowds, " +
                 std::to_string(summary.solved) + "/" + std::to_string(summary.runs) +
                 " solved in " + fixed(job.seconds, 1) + " s");
      });
    tasks.wait();
  }
  for (const SweepJob& job : sweeps) linkStudy(root, job.study->name, job.options.output);
  for (const CrowdJob& job : crowds) linkStudy(root, job.study->name, job.folder);
  stage_seconds.push_back({crowds.empty() ? "sweeps" : "sweeps and crowds", secondsSince(stage_start)});

  // Stage 4: figures, when Python can draw them.
  stage_start = Clock::now();
  std::vector<FigureJob> figures;
  const bool plotting = options.plots && plottingAvailable();
  if (plotting) {
    Hasher overview;
    overview.string("privmap run overview v1");
    FigureJob all{"overview", "plot_sweep.py", {}, {}, false, false, 0.0};
    std::vector<std::string> labels;
    for (const SweepJob& job : sweeps) {
      const std::string folder = (root / "studies" / job.study->name).string();
      const std::string title = job.study->title.empty() ? job.study->name : job.study->title;
      Hasher h;
      h.string("privmap run figure v1").hash(job.key).string(title);
      figures.push_back({job.study->name, "plot_sweep.py", {folder, "--labels", title}, h.digest(),
                         false, false, 0.0});
      all.args.push_back(folder);
      labels.push_back(job.study->name);
      overview.hash(job.key).string(job.study->name);
    }
    all.args.push_back("--labels");
    all.args.insert(all.args.end(), labels.begin(), labels.end());
    all.key = overview.digest();
    if (!sweeps.empty()) figures.push_back(std::move(all));
    for (const CrowdJob& job : crowds) {
      const std::string folder = (root / "studies" / job.study->name).string();
      const std::string title = job.study->title.empty() ? job.study->name : job.study->title;
      Hasher h;
      h.string("privmap run crowd figure v1").hash(job.key).string(title);
      figures.push_back({job.study->name, "plot_crowds.py", {folder, "--title", title}, h.digest(),
                         false, false, 0.0});
    }
    tbb::task_group tasks;
    for (FigureJob& f : figures)
      tasks.run([&f, &root, &log] {
        const fs::path prefix = root / "figures" / f.name;
        const fs::path stamp = root / "figures" / ("." + f.name + ".key");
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
        log.line("[figure] " + f.name + (f.drawn ? ": drawn in " + fixed(f.seconds, 1) + " s"
                                                 : ": " + f.script + " failed (see above)"));
      });
    tasks.wait();
    std::size_t cached = 0;
    for (const FigureJob& f : figures) cached += f.cached;
    if (cached) log.line("[figure] " + std::to_string(cached) + " figures cached");
  } else {
    log.line(options.plots ? "[figure] skipped: " + pythonInterpreter().string() +
                                 " with matplotlib and pandas not found (scripts/setup installs them)"
                           : "[figure] skipped (--no-plots)");
  }
  stage_seconds.push_back({"figures", secondsSince(stage_start)});

  // The report and run.json, rewritten every time (cheap, and they describe this run).
  std::map<std::string, bool> drawn;
  for (const FigureJob& f : figures) drawn[f.name] = f.drawn;
  const auto figureOf = [&](const std::string& name) {
    return plotting && drawn[name] ? "figures/" + name + ".png" : std::string();
  };
  std::vector<StudyOutcome> outcomes;
  const auto outcome = [&](const Study& s, const fs::path& folder) {
    StudyOutcome o;
    o.name = s.name;
    o.title = s.title;
    o.scene = scenes.at(s.scene).stem;
    o.group = s.group;
    o.regions = scenes.at(s.scene).loaded.scene.regions.size();
    o.summary = json::parse(readFileOr(folder / "summary.json", "{}"));
    o.sweep_folder = "studies/" + s.name;
    o.figure = figureOf(s.name);
    return o;
  };
  for (const SweepJob& job : sweeps) {
    StudyOutcome& o = outcomes.emplace_back(outcome(*job.study, job.options.output));
    o.model = describeVisibility(job.study->labels.visibility);
  }
  for (const CrowdJob& job : crowds) {
    StudyOutcome& o = outcomes.emplace_back(outcome(*job.study, job.folder));
    o.model = "rays " + std::to_string(job.study->labels.visibility.rays) + ", occlusion on and off";
    o.crowd = true;
  }
  Hasher experiment_hash;
  experiment_hash.fileBytes(options.experiment);
  RunFacts facts;
  facts.experiment = experiment.name + " (" + options.experiment.string() + ")";
  facts.experiment_hash = experiment_hash.digest().hex();
  facts.git_revision = gitRevision();
  const json machine = machineInfo();
  facts.machine = machine["cpu"].get<std::string>() + ", " +
                  std::to_string(machine["logical_cores"].get<unsigned>()) + " cores";
  facts.created = utcNow();
  facts.wall_seconds = secondsSince(run_start);
  facts.stage_seconds = stage_seconds;
  facts.overview_figure = sweeps.empty() ? std::string() : figureOf("overview");
  writeFileAtomically(root / "report.md", runReport(facts, outcomes));

  json studies = json::array();
  for (std::size_t i = 0; i < sweeps.size(); ++i) {
    const SweepJob& job = sweeps[i];
    const RoadmapJob& r = *job.labels->roadmap;
    summary.stages_run += !job.cached;
    summary.stages_cached += job.cached;
    studies.push_back({{"name", job.study->name},
                       {"description", describeStudy(*job.study)},
                       {"roadmap", {{"file", fs::relative(r.file, root).string()},
                                    {"checksum", r.checksum.hex()},
                                    {"cached", r.cached},
                                    {"seconds", r.seconds}}},
                       {"labels", {{"file", fs::relative(job.labels->file, root).string()},
                                   {"checksum", job.labels->checksum.hex()},
                                   {"cached", job.labels->cached},
                                   {"seconds", job.labels->seconds}}},
                       {"sweep", {{"folder", fs::relative(job.options.output, root).string()},
                                  {"inputs_hash", job.key.hex()},
                                  {"cached", job.cached},
                                  {"seconds", job.seconds}}}});
  }
  for (const CrowdJob& job : crowds) {
    summary.stages_run += !job.cached;
    summary.stages_cached += job.cached;
    studies.push_back({{"name", job.study->name},
                       {"description", describeStudy(*job.study)},
                       {"roadmap", {{"file", fs::relative(job.roadmap->file, root).string()},
                                    {"checksum", job.roadmap->checksum.hex()},
                                    {"cached", job.roadmap->cached},
                                    {"seconds", job.roadmap->seconds}}},
                       {"crowds", {{"folder", fs::relative(job.folder, root).string()},
                                   {"inputs_hash", job.key.hex()},
                                   {"cached", job.cached},
                                   {"seconds", job.seconds}}}});
  }
  // Shared roadmaps and labels count once.
  for (const auto& [hex, job] : roadmaps) (job.cached ? summary.stages_cached : summary.stages_run)++;
  for (const auto& [hex, job] : label_jobs) (job.cached ? summary.stages_cached : summary.stages_run)++;
  json stages = json::object();
  for (const auto& [name, seconds] : stage_seconds) stages[name] = seconds;
  summary.seconds = secondsSince(run_start);
  const json manifest = {{"format", "privmap-run"},
                         {"version", 1},
                         {"experiment_name", experiment.name},
                         {"experiment", options.experiment.string()},
                         {"experiment_hash", facts.experiment_hash},
                         {"command", options.command},
                         {"created", facts.created},
                         {"wall_seconds", summary.seconds},
                         {"stage_seconds", stages},
                         {"studies", studies},
                         {"build", buildInfo()},
                         {"machine", machine}};
  writeFileAtomically(root / "run.json", manifest.dump(2) + "\n");
  summary.report = root / "report.md";

  out << "run " << experiment.name << ": " << summary.studies << " studies, "
      << summary.stages_run << " stages run, " << summary.stages_cached << " cached, "
      << fixed(summary.seconds, 1) << " s -> " << summary.report.string() << '\n';
  return summary;
}

}  // namespace privmap::batch
