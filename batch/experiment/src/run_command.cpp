#include "privmap/experiment/run_command.hpp"

#include <tbb/global_control.h>
#include <tbb/task_group.h>

#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

#include "privmap/foundation/atomic_file.hpp"
#include "privmap/labels/label_settings.hpp"
#include "privmap/experiment/python_scripts.hpp"
#include "privmap/experiment/run_manifest.hpp"
#include "privmap/experiment/run_report.hpp"
#include "privmap/foundation/stopwatch.hpp"
#include "privmap/foundation/thread_arena.hpp"
#include "privmap/foundation/text_format.hpp"
#include "privmap/foundation/input_error.hpp"
#include "privmap/scenes/scene_hash.hpp"
#include "run_jobs.hpp"

namespace privmap::batch {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using namespace run;

/// The output folder is ours: empty, new, or holding a run of this experiment.
void claimOutputFolder(const fs::path& folder, const std::string& experiment) {
  std::error_code ec;
  if (!fs::exists(folder, ec)) return;
  if (!fs::is_directory(folder, ec))
    throw InputError(folder.string() + ": exists and is not a folder");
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

/// Points studies/<name> at its current result folder (relative link, replaced atomically).
void linkStudy(const fs::path& root, const std::string& name, const fs::path& folder) {
  const fs::path link = root / "studies" / name;
  const fs::path temp = root / "studies" / ("." + name + ".link");
  std::error_code ec;
  fs::remove(temp, ec);
  fs::create_directory_symlink(fs::path("..") / fs::relative(folder, root), temp);
  fs::rename(temp, link);
}

/// Runs the jobs concurrently as TBB tasks (they share the pool with their own inner loops).
template <class Jobs, class Run>
void runAll(Jobs& jobs, Run&& run) {
  tbb::task_group tasks;
  for (auto& job : jobs) tasks.run([&job, &run] { run(job); });
  tasks.wait();
}

std::string titleOf(const Study& s) { return s.title.empty() ? s.name : s.title; }

/// One run of an experiment: plans the jobs of every stage (sharing equal ones between
/// studies), runs them stage by stage, then writes the report and run.json.
class ExperimentRun {
 public:
  ExperimentRun(const RunOptions& options, std::ostream& log)
      : options_(options),
        experiment_(loadExperiment(options.experiment)),
        root_(options.output.empty() ? fs::path("out") / experiment_.name : options.output),
        log_(log, options.cancelled) {
    claimOutputFolder(root_, experiment_.name);
    for (const char* sub :
         {"cache/roadmaps", "cache/labels", "cache/sweeps", "cache/crowds", "studies", "figures"})
      fs::create_directories(root_ / sub);
  }

  RunSummary run(std::ostream& out) {
    const auto start = Clock::now();
    runWithThreads(options_.threads, [&] {
      loadScenes();
      timed("roadmaps", [&] { roadmaps(); });
      timed("labels", [&] { labels(); });
      timed(crowds_planned() ? "sweeps and crowds" : "sweeps", [&] { studies(); });
      timed("figures", [&] { figures(); });
    });
    RunSummary summary = writeReportAndManifest(start);
    out << "run " << experiment_.name << ": " << summary.studies << " studies, "
        << summary.stages_run << " stages run, " << summary.stages_cached << " cached, "
        << fixed(summary.seconds, 1) << " s -> " << summary.report.string() << '\n';
    return summary;
  }

 private:
  template <class Stage>
  void timed(const char* name, Stage&& stage) {
    const auto t0 = Clock::now();
    stage();
    stage_seconds_.push_back({name, secondsSince(t0)});
  }

  bool crowds_planned() const {
    for (const Study& s : experiment_.studies)
      if (s.crowd) return true;
    return false;
  }

  void loadScenes() {
    for (const Study& s : experiment_.studies) {
      if (scenes_.count(s.scene)) continue;
      SceneEntry e{scenes::LoadedScene::load(s.scene), {}, s.scene.stem().string()};
      Hasher h;
      h.fileBytes(s.scene);
      e.file_hash = h.digest();
      scenes_.emplace(s.scene, std::move(e));
    }
  }

  /// One roadmap per distinct (scene validity, group, settings).
  void roadmaps() {
    for (const Study& s : experiment_.studies) {
      const SceneEntry& scene = scenes_.at(s.scene);
      roadmap::RoadmapSettings settings;
      settings.vertices = s.roadmap.vertices.value_or(roadmap::defaultVertexCount(s.group));
      settings.seed = s.roadmap.seed;
      settings.threads = options_.threads;
      Hasher h;
      h.string("privmap run roadmap v1").hash(scenes::validityHash(scene.loaded.scene, s.group));
      h.string(s.group).u64(settings.vertices).u64(settings.seed);
      h.u64(static_cast<std::uint64_t>(settings.builder)).f64(settings.resolution);
      const ContentHash key = h.digest();
      auto [it, fresh] = roadmaps_.try_emplace(key.hex());
      if (fresh) {
        RoadmapJob& job = it->second;
        job.scene = &scene;
        job.group = s.group;
        job.settings = settings;
        job.key = key;
        job.file =
            root_ / "cache/roadmaps" / (scene.stem + "_" + s.group + "_" + key16(key) + ".roadmap");
      }
      study_roadmap_.push_back(&it->second);
    }
    runAll(roadmaps_, [&](auto& entry) { runJob(entry.second, log_); });
  }

  /// One label file per distinct (roadmap, visibility, resolution); crowd studies label per
  /// crowd instead.
  void labels() {
    for (std::size_t i = 0; i < experiment_.studies.size(); ++i) {
      const Study& s = experiment_.studies[i];
      if (s.crowd) {
        study_labels_.push_back(nullptr);
        continue;
      }
      const RoadmapJob& r = *study_roadmap_[i];
      const double resolution = s.labels.resolution.value_or(r.settings.resolution);
      Hasher h;
      h.string("privmap run labels v1").hash(r.checksum);
      h.hash(scenes::visibilityHash(r.scene->loaded.scene, s.labels.visibility)).f64(resolution);
      const ContentHash key = h.digest();
      auto [it, fresh] = labels_.try_emplace(key.hex());
      if (fresh) {
        LabelJob& job = it->second;
        job.roadmap = &r;
        job.visibility = s.labels.visibility;
        job.resolution = s.labels.resolution;
        job.key = key;
        job.file = root_ / "cache/labels" /
                   (r.scene->stem + "_" + r.group + "_" + visibilityModelName(s.labels.visibility.model) + "_" +
                    key16(key) + ".labels");
      }
      study_labels_.push_back(&it->second);
    }
    runAll(labels_, [&](auto& entry) { runJob(entry.second, log_); });
  }

  /// A sweep per weight study, a crowd study per crowd study, all concurrently.
  void studies() {
    for (std::size_t i = 0; i < experiment_.studies.size(); ++i) {
      const Study& s = experiment_.studies[i];
      const std::string command = options_.command + "  # study " + s.name;
      if (s.crowd) {
        CrowdJob& job = crowds_.emplace_back();
        job.study = &s;
        job.scene = &scenes_.at(s.scene);
        job.roadmap = study_roadmap_[i];
        job.command = command;
        job.settings.spec = s.crowd->spec;
        job.settings.sizes = s.crowd->sizes;
        job.settings.seeds = s.crowd->seeds;
        CrowdInstanceSettings& c = job.settings.instance;
        c.rays = s.labels.visibility.rays;
        c.label_resolution = s.labels.resolution.value_or(job.roadmap->settings.resolution);
        c.weights = s.weights;
        c.queries = s.queries;
        c.query_seed = s.seed;
        c.threads = options_.threads;
        job.key = crowdStudyInputsHash(job.scene->file_hash, job.roadmap->checksum, job.settings);
        job.folder = root_ / "cache/crowds" / (s.name + "_" + key16(job.key));
        continue;
      }
      SweepJob& job = sweeps_.emplace_back();
      job.study = &s;
      job.labels = study_labels_[i];
      SweepOptions& o = job.options;
      o.scene = s.scene;
      o.roadmap = job.labels->roadmap->file;
      o.labels = job.labels->file;
      o.weights = s.weights;
      o.queries = s.queries;
      o.seed = s.seed;
      o.threads = options_.threads;
      o.command = command;
      job.key = sweepInputsHash(scenes_.at(s.scene).file_hash, job.labels->roadmap->checksum,
                                job.labels->checksum, o);
      o.output = root_ / "cache/sweeps" / (s.name + "_" + key16(job.key));
    }
    tbb::task_group tasks;
    for (SweepJob& job : sweeps_)
      tasks.run([&] { runJob(job, scenes_.at(job.study->scene), log_); });
    for (CrowdJob& job : crowds_) tasks.run([&] { runJob(job, log_); });
    tasks.wait();
    for (const SweepJob& job : sweeps_) linkStudy(root_, job.study->name, job.options.output);
    for (const CrowdJob& job : crowds_) linkStudy(root_, job.study->name, job.folder);
  }

  /// A figure per study and an overview of the weight studies, when Python can draw them.
  void figures() {
    plotting_ = options_.plots && plottingAvailable();
    if (!plotting_) {
      log_.line(options_.plots ? "[figure] skipped: " + pythonInterpreter().string() +
                                     " with matplotlib and pandas not found (scripts/setup "
                                     "installs them)"
                               : "[figure] skipped (--no-plots)");
      return;
    }
    const auto folderOf = [&](const Study& s) { return (root_ / "studies" / s.name).string(); };
    Hasher overview;
    overview.string("privmap run overview v1");
    FigureJob all{"overview", "plot_sweep.py", {}, {}};
    std::vector<std::string> names;
    for (const SweepJob& job : sweeps_) {
      Hasher h;
      h.string("privmap run figure v1").hash(job.key).string(titleOf(*job.study));
      figures_.push_back({job.study->name,
                          "plot_sweep.py",
                          {folderOf(*job.study), "--labels", titleOf(*job.study)},
                          h.digest()});
      all.args.push_back(folderOf(*job.study));
      names.push_back(job.study->name);
      overview.hash(job.key).string(job.study->name);
    }
    all.args.push_back("--labels");
    all.args.insert(all.args.end(), names.begin(), names.end());
    all.key = overview.digest();
    if (!sweeps_.empty()) figures_.push_back(std::move(all));
    for (const CrowdJob& job : crowds_) {
      Hasher h;
      h.string("privmap run crowd figure v1").hash(job.key).string(titleOf(*job.study));
      figures_.push_back({job.study->name,
                          "plot_crowds.py",
                          {folderOf(*job.study), "--title", titleOf(*job.study)},
                          h.digest()});
    }
    runAll(figures_, [&](FigureJob& f) { runJob(f, root_ / "figures", log_); });
    std::size_t cached = 0;
    for (const FigureJob& f : figures_) cached += f.cached;
    if (cached) log_.line("[figure] " + std::to_string(cached) + " figures cached");
  }

  std::string figureOf(const std::string& name) const {
    for (const FigureJob& f : figures_)
      if (f.name == name && f.drawn) return "figures/" + name + ".png";
    return {};
  }

  StudyOutcome outcome(const Study& s, const fs::path& folder) const {
    StudyOutcome o;
    o.name = s.name;
    o.title = s.title;
    o.scene = scenes_.at(s.scene).stem;
    o.group = s.group;
    o.regions = scenes_.at(s.scene).loaded.scene.regions.size();
    o.summary = json::parse(readFileOr(folder / "summary.json", "{}"));
    o.sweep_folder = "studies/" + s.name;
    o.figure = figureOf(s.name);
    return o;
  }

  static json stageJson(const fs::path& root, const fs::path& file, const ContentHash& id,
                        bool cached, double seconds) {
    return {{"file", fs::relative(file, root).string()},
            {"hash", id.hex()},
            {"cached", cached},
            {"seconds", seconds}};
  }

  /// report.md and run.json, rewritten every time (cheap, and they describe this run).
  RunSummary writeReportAndManifest(Clock::time_point start) {
    std::vector<StudyOutcome> outcomes;
    for (const SweepJob& job : sweeps_) {
      StudyOutcome& o = outcomes.emplace_back(outcome(*job.study, job.options.output));
      o.model = describeVisibility(job.study->labels.visibility);
    }
    for (const CrowdJob& job : crowds_) {
      StudyOutcome& o = outcomes.emplace_back(outcome(*job.study, job.folder));
      o.model =
          "rays " + std::to_string(job.study->labels.visibility.rays) + ", occlusion on and off";
      o.crowd = true;
    }
    Hasher experiment_hash;
    experiment_hash.fileBytes(options_.experiment);
    RunFacts facts;
    facts.experiment = experiment_.name + " (" + options_.experiment.string() + ")";
    facts.experiment_hash = experiment_hash.digest().hex();
    facts.git_revision = gitRevision();
    const json machine = machineInfo();
    facts.machine = machine["cpu"].get<std::string>() + ", " +
                    std::to_string(machine["logical_cores"].get<unsigned>()) + " cores";
    facts.created = utcNow();
    facts.wall_seconds = secondsSince(start);
    facts.stage_seconds = stage_seconds_;
    facts.overview_figure = figureOf("overview");
    writeFileAtomically(root_ / "report.md", runReport(facts, outcomes));

    RunSummary summary;
    summary.studies = experiment_.studies.size();
    json studies = json::array();
    for (const SweepJob& job : sweeps_) {
      const RoadmapJob& r = *job.labels->roadmap;
      studies.push_back(
          {{"name", job.study->name},
           {"description", describeStudy(*job.study)},
           {"roadmap", stageJson(root_, r.file, r.checksum, r.cached, r.seconds)},
           {"labels", stageJson(root_, job.labels->file, job.labels->checksum, job.labels->cached,
                                job.labels->seconds)},
           {"sweep", stageJson(root_, job.options.output, job.key, job.cached, job.seconds)}});
    }
    for (const CrowdJob& job : crowds_) {
      const RoadmapJob& r = *job.roadmap;
      studies.push_back(
          {{"name", job.study->name},
           {"description", describeStudy(*job.study)},
           {"roadmap", stageJson(root_, r.file, r.checksum, r.cached, r.seconds)},
           {"crowds", stageJson(root_, job.folder, job.key, job.cached, job.seconds)}});
    }
    // Every distinct stage once (studies share roadmaps and labels).
    const auto count = [&](bool cached) {
      (cached ? summary.stages_cached : summary.stages_run)++;
    };
    for (const auto& [hex, job] : roadmaps_) count(job.cached);
    for (const auto& [hex, job] : labels_) count(job.cached);
    for (const SweepJob& job : sweeps_) count(job.cached);
    for (const CrowdJob& job : crowds_) count(job.cached);

    json stages = json::object();
    for (const auto& [name, seconds] : stage_seconds_) stages[name] = seconds;
    summary.seconds = secondsSince(start);
    const json manifest = {{"format", "privmap-run"},
                           {"version", 1},
                           {"experiment_name", experiment_.name},
                           {"experiment", options_.experiment.string()},
                           {"experiment_hash", facts.experiment_hash},
                           {"command", options_.command},
                           {"created", facts.created},
                           {"wall_seconds", summary.seconds},
                           {"stage_seconds", stages},
                           {"studies", studies},
                           {"build", buildInfo()},
                           {"machine", machine}};
    writeFileAtomically(root_ / "run.json", manifest.dump(2) + "\n");
    summary.report = root_ / "report.md";
    return summary;
  }

  const RunOptions& options_;
  const Experiment experiment_;
  const fs::path root_;
  StageContext log_;
  std::map<fs::path, SceneEntry> scenes_;
  std::map<std::string, RoadmapJob> roadmaps_;  // by key
  std::map<std::string, LabelJob> labels_;      // by key
  std::vector<RoadmapJob*> study_roadmap_;      // per study
  std::vector<LabelJob*> study_labels_;         // per study; null for crowd studies
  std::vector<SweepJob> sweeps_;
  std::vector<CrowdJob> crowds_;
  std::vector<FigureJob> figures_;
  bool plotting_ = false;
  std::vector<std::pair<std::string, double>> stage_seconds_;
};

}  // namespace

RunSummary runExperiment(const RunOptions& options, std::ostream& out, std::ostream& log) {
  return ExperimentRun(options, log).run(out);
}

}  // namespace privmap::batch
