// The stages of `privmap run`, in order: each plans its jobs (sharing equal ones between
// studies, keyed by the hashes of their inputs) and runs them as concurrent TBB tasks.

#include <tbb/task_group.h>

#include <algorithm>
#include <thread>

#include "privmap/experiment/python_scripts.hpp"
#include "privmap/labels/label_settings.hpp"
#include "privmap/scenes/scene_hash.hpp"
#include "run_state.hpp"

namespace privmap::batch::run {

namespace {

namespace fs = std::filesystem;

/// "<experiment file>:<line>: study '<name>': <field>", for a problem found while planning.
std::string studyField(const RunState& st, const Study& s, const std::string& field) {
  return st.experiment.file.string() + ":" + std::to_string(s.line) + ": study '" + s.name +
         "': " + field;
}

/// Runs the jobs concurrently as TBB tasks (they share the pool with their own inner loops).
template <class Jobs, class Run>
void runAll(Jobs& jobs, Run&& run) {
  tbb::task_group tasks;
  for (auto& job : jobs) tasks.run([&job, &run] { run(job); });
  tasks.wait();
}

}  // namespace

void linkStudy(const fs::path& root, const std::string& name, const fs::path& folder) {
  const fs::path link = root / "studies" / name;
  const fs::path temp = root / "studies" / ("." + name + ".link");
  std::error_code ec;
  fs::remove(temp, ec);
  fs::create_directory_symlink(fs::path("..") / fs::relative(folder, root), temp);
  fs::rename(temp, link);
}

SweepSettings studySweepSettings(const RunState& st, const Study& s) {
  SweepSettings settings;
  settings.weights = s.weights;
  settings.queries = s.queries;
  settings.seed = s.seed;
  settings.threads = st.options.threads;
  settings.allow_large = st.experiment.allow_large;
  settings.intervals = st.experiment.intervals;
  settings.focus = s.focus;
  return settings;
}

ContentHash studyVisibilityHash(const scenes::Scene& scene, const Study& s) {
  const std::string field =
      s.scene.filename().string() + ": study '" + s.name + "': labels.cameras";
  return scenes::visibilityHash(scene, s.labels.visibility,
                                scene.labelCameras(s.group, s.labels.cameras, field));
}

void loadScenes(RunState& st) {
  for (const Study& s : st.experiment.studies) {
    if (st.scenes.count(s.scene)) continue;
    SceneEntry e{scenes::LoadedScene::load(s.scene), {}, s.scene.stem().string()};
    Hasher h;
    h.fileBytes(s.scene);
    e.file_hash = h.digest();
    st.scenes.emplace(s.scene, std::move(e));
  }
}

bool hasCrowdStudies(const RunState& st) {
  for (const Study& s : st.experiment.studies)
    if (s.crowd) return true;
  return false;
}

/// The roadmap job of the study with this PRM* seed, shared with any study asking the same.
RoadmapJob* planRoadmap(RunState& st, const Study& s, std::uint64_t seed) {
  const SceneEntry& scene = st.scenes.at(s.scene);
  roadmap::RoadmapSettings settings;
  settings.vertices = s.roadmap.vertices.value_or(roadmap::defaultVertexCount(s.group));
  settings.seed = seed;
  settings.threads = st.options.threads;
  settings.allow_large = st.experiment.allow_large;
  Hasher h;
  h.string("privmap run roadmap v1").hash(scenes::validityHash(scene.loaded.scene, s.group));
  h.string(s.group).u64(settings.vertices).u64(settings.seed);
  h.u64(static_cast<std::uint64_t>(settings.builder)).f64(settings.resolution);
  const ContentHash key = h.digest();
  auto [it, fresh] = st.roadmaps.try_emplace(key.hex());
  if (fresh) {
    RoadmapJob& job = it->second;
    job.scene = &scene;
    job.group = s.group;
    job.settings = settings;
    job.key = key;
    job.file =
        st.root / "cache/roadmaps" / (scene.stem + "_" + s.group + "_" + key16(key) + ".roadmap");
  }
  return &it->second;
}

/// One roadmap per distinct (scene validity, group, settings), a study's replicates included.
void planRoadmapStage(RunState& st) {
  for (const Study& s : st.experiment.studies) {
    std::vector<RoadmapJob*>& replicas = st.replicate_roadmaps.emplace_back();
    for (const std::uint64_t seed : replicateRoadmapSeeds(s))
      replicas.push_back(planRoadmap(st, s, seed));
    st.study_roadmap.push_back(replicas.front());
  }
}

void runRoadmapStage(RunState& st) {
  planRoadmapStage(st);
  runAll(st.roadmaps, [&](auto& entry) { runJob(entry.second, st.log); });
}

/// The label job of the study's labels on roadmap `r`, shared with any study asking the same.
LabelJob* planLabels(RunState& st, const Study& s, const RoadmapJob& r) {
  const double resolution = s.labels.resolution.value_or(r.settings.resolution);
  Hasher h;
  h.string("privmap run labels v2").hash(r.checksum);  // v2: label format 2
  h.hash(studyVisibilityHash(r.scene->loaded.scene, s)).f64(resolution);
  const ContentHash key = h.digest();
  auto [it, fresh] = st.labels.try_emplace(key.hex());
  if (fresh) {
    LabelJob& job = it->second;
    job.roadmap = &r;
    job.visibility = s.labels.visibility;
    job.resolution = s.labels.resolution;
    job.cameras = s.labels.cameras;
    job.allow_large = st.experiment.allow_large;
    job.key = key;
    job.file = st.root / "cache/labels" /
               (r.scene->stem + "_" + r.group + "_" +
                visibilityModelName(s.labels.visibility.model) + "_" + key16(key) + ".labels");
  }
  return &it->second;
}

/// One label file per distinct (roadmap, visibility, resolution), a study's replicates
/// included; crowd studies label per crowd instead. Either way the resolution is checked
/// against every roadmap before any labelling.
void planLabelStage(RunState& st) {
  for (std::size_t i = 0; i < st.experiment.studies.size(); ++i) {
    const Study& s = st.experiment.studies[i];
    std::vector<LabelJob*>& replicas = st.replicate_labels.emplace_back();
    for (const RoadmapJob* r : st.replicate_roadmaps[i]) {
      const double resolution = s.labels.resolution.value_or(r->settings.resolution);
      require(checkSegmentCount(r->roadmap->graph, resolution, st.experiment.allow_large),
              studyField(st, s, "labels.resolution"), kExperimentLiftHint);
      if (!s.crowd) replicas.push_back(planLabels(st, s, *r));
    }
    st.study_labels.push_back(s.crowd ? nullptr : replicas.front());
  }
}

void runLabelStage(RunState& st) {
  planLabelStage(st);
  runAll(st.labels, [&](auto& entry) { runJob(entry.second, st.log); });
}

/// A sweep per weight study (and per replicate), a crowd study per crowd study.
void planStudyStage(RunState& st) {
  for (std::size_t i = 0; i < st.experiment.studies.size(); ++i) {
    const Study& s = st.experiment.studies[i];
    const std::string command = st.options.command + "  # study " + s.name;
    if (s.crowd) {
      CrowdJob& job = st.crowds.emplace_back();
      job.study = &s;
      job.scene = &st.scenes.at(s.scene);
      job.roadmap = st.study_roadmap[i];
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
      c.threads = st.options.threads;
      job.key = crowdStudyInputsHash(job.scene->file_hash, job.roadmap->checksum, job.settings);
      job.folder = st.root / "cache/crowds" / (s.name + "_" + key16(job.key));
      continue;
    }
    SweepJob& job = st.sweeps.emplace_back();
    job.study = &s;
    job.labels = st.study_labels[i];
    job.roadmap_seed = s.roadmap.seed;
    job.query_seed = s.seed;
    SweepOptions& o = job.options;
    o.scene = s.scene;
    o.roadmap = job.labels->roadmap->file;
    o.labels = job.labels->file;
    static_cast<SweepSettings&>(o) = studySweepSettings(st, s);
    o.command = command;
    job.key = sweepInputsHash(st.scenes.at(s.scene).file_hash, job.labels->roadmap->checksum,
                              job.labels->checksum, o);
    o.output = st.root / "cache/sweeps" / (s.name + "_" + key16(job.key));
  }
  // Replicates last: st.sweeps is complete, so their base sweeps keep their addresses.
  for (std::size_t i = 0, k = 0; i < st.experiment.studies.size(); ++i)
    if (!st.experiment.studies[i].crowd) planReplicates(st, i, st.sweeps[k++]);
}

/// Every planned sweep and crowd study, all concurrently.
void runStudyStage(RunState& st) {
  planStudyStage(st);
  tbb::task_group tasks;
  forEachSweep(st, [&](SweepJob& job) {
    tasks.run([&] { runJob(job, st.scenes.at(job.study->scene), st.log); });
  });
  for (CrowdJob& job : st.crowds) tasks.run([&] { runJob(job, st.log); });
  tasks.wait();
  for (const SweepJob& job : st.sweeps)
    if (job.study->replicates.count() <= 1) linkStudy(st.root, job.study->name, job.options.output);
  for (const CrowdJob& job : st.crowds) linkStudy(st.root, job.study->name, job.folder);
}

/// A figure per study and an overview of the weight studies, when Python can draw them.
void runFigureStage(RunState& st) {
  st.plotting = st.options.plots && plottingAvailable();
  if (!st.plotting) {
    st.log.line(st.options.plots ? "[figure] skipped: " + pythonInterpreter().string() +
                                       " with matplotlib and pandas not found (scripts/setup "
                                       "installs them)"
                                 : "[figure] skipped (--no-plots)");
    return;
  }
  const auto folderOf = [&](const Study& s) { return (st.root / "studies" / s.name).string(); };
  Hasher overview;
  overview.string("privmap run overview v2");
  FigureJob all{"overview", "plot_sweep.py", {}, {}};
  std::vector<std::string> names;
  for (const SweepJob& job : st.sweeps) {
    Hasher h;
    h.string("privmap run figure v2").hash(studyResultKey(st, *job.study));
    h.string(titleOf(*job.study));
    st.figures.push_back({job.study->name,
                          "plot_sweep.py",
                          {folderOf(*job.study), "--labels", titleOf(*job.study)},
                          h.digest()});
    all.args.push_back(folderOf(*job.study));
    names.push_back(job.study->name);
    overview.hash(studyResultKey(st, *job.study)).string(job.study->name);
  }
  all.args.push_back("--labels");
  all.args.insert(all.args.end(), names.begin(), names.end());
  all.key = overview.digest();
  if (!st.sweeps.empty()) st.figures.push_back(std::move(all));
  for (const CrowdJob& job : st.crowds) {
    Hasher h;
    h.string("privmap run crowd figure v1").hash(job.key).string(titleOf(*job.study));
    st.figures.push_back({job.study->name,
                          "plot_crowds.py",
                          {folderOf(*job.study), "--title", titleOf(*job.study)},
                          h.digest()});
  }
  const std::size_t cores = std::max(1u, std::thread::hardware_concurrency());
  runFigureJobs(st.figures, st.root / "figures",
                st.options.threads ? std::min(st.options.threads, cores) : cores, st.log);
  std::size_t cached = 0;
  for (const FigureJob& f : st.figures) cached += f.cached;
  if (cached) st.log.line("[figure] " + std::to_string(cached) + " figures cached");
}

}  // namespace privmap::batch::run
