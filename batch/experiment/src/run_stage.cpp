// One stage of `privmap run` at a time (run_stage.hpp): the run's own planning and jobs, on an
// experiment narrowed to the studies the stage serves, with every needed stage read from the
// cache.

#include "privmap/experiment/run_stage.hpp"

#include <algorithm>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "privmap/foundation/input_error.hpp"
#include "privmap/foundation/thread_arena.hpp"
#include "privmap/labels/label_settings.hpp"
#include "privmap/scenes/scene_hash.hpp"
#include "run_state.hpp"

namespace privmap::batch {

namespace {

namespace fs = std::filesystem;
using namespace run;

/// The ids of every study's stages, from the run's planned roadmap jobs (nothing read yet).
struct StudyIds {
  std::string roadmap, labels, study;  ///< labels: empty for a crowd study
};

ContentHash experimentFileHash(const Experiment& e) {
  Hasher h;
  h.fileBytes(e.file);
  return h.digest();
}

std::vector<StudyIds> studyIds(const RunState& st) {
  const ContentHash experiment_file = experimentFileHash(st.experiment);
  std::vector<StudyIds> ids;
  for (std::size_t i = 0; i < st.experiment.studies.size(); ++i) {
    const Study& s = st.experiment.studies[i];
    const RoadmapJob& r = *st.study_roadmap[i];
    const SceneEntry& scene = *r.scene;
    StudyIds& id = ids.emplace_back();
    id.roadmap = "roadmap-" + scene.stem + "_" + r.group + "_" + key16(r.key);
    Hasher study;
    study.string("privmap stage study v1").hash(experiment_file).hash(scene.file_hash);
    study.string(s.name).string(id.roadmap);
    if (!s.crowd) {
      Hasher h;
      h.string("privmap stage labels v2").hash(r.key);
      h.hash(studyVisibilityHash(scene.loaded.scene, s));
      h.f64(s.labels.resolution.value_or(r.settings.resolution));
      id.labels = "labels-" + scene.stem + "_" + r.group + "_" +
                  visibilityModelName(s.labels.visibility.model) + "_" + key16(h.digest());
      study.string(id.labels);
    }
    id.study = std::string(s.crowd ? "crowd-" : "sweep-") + s.name + "_" + key16(study.digest());
  }
  return ids;
}

/// The experiment's scenes loaded and its roadmaps planned, as `privmap run` starts.
struct Planning {
  RunOptions options;
  std::ostringstream quiet;
  RunState state;
  std::vector<StudyIds> ids;

  Planning(const RunOptions& o, fs::path root)
      : options(o), state(options, loadExperiment(o.experiment), std::move(root), quiet) {
    loadScenes(state);
    planRoadmapStage(state);
    ids = studyIds(state);
  }
};

void requireInCache(const fs::path& file, const std::string& stage, const std::string& needed) {
  if (!fs::exists(file))
    throw InputError("stage " + stage + ": needs " + file.string() + " (stage " + needed +
                     "), which is not in the cache; run that stage first");
}

}  // namespace

const char* runStageKindName(RunStageKind kind) {
  switch (kind) {
    case RunStageKind::roadmap:
      return "roadmap";
    case RunStageKind::labels:
      return "labels";
    case RunStageKind::sweep:
      return "sweep";
    case RunStageKind::crowd:
      return "crowd";
  }
  return "?";
}

RunPlan planRun(const fs::path& experiment) {
  RunOptions options;
  options.experiment = experiment;
  const Planning p(options, {});
  RunPlan plan;
  plan.experiment_name = p.state.experiment.name;
  const auto add = [&](RunStage stage) {
    const bool known = std::any_of(plan.stages.begin(), plan.stages.end(),
                                   [&](const RunStage& s) { return s.id == stage.id; });
    if (!known) plan.stages.push_back(std::move(stage));
  };
  for (std::size_t i = 0; i < p.ids.size(); ++i) {
    const Study& s = p.state.experiment.studies[i];
    const StudyIds& id = p.ids[i];
    add({id.roadmap, RunStageKind::roadmap, {}, {}, {}, 0});
    if (s.crowd) {
      add({id.study,
           RunStageKind::crowd,
           {id.roadmap},
           s.name,
           s.crowd->seeds,
           s.crowd->sizes.size()});
      continue;
    }
    add({id.labels, RunStageKind::labels, {id.roadmap}, {}, {}, 0});
    add({id.study, RunStageKind::sweep, {id.labels}, s.name, {}, 0, s.queries});
  }
  return plan;
}

RunStageOutput runStage(const RunOptions& options, const std::string& id, std::ostream& log,
                        const RunStageRunners& runners) {
  fs::path root = options.output;
  RunOptions planning_options = options;
  Planning p(planning_options, {});
  if (root.empty()) root = fs::path("out") / p.state.experiment.name;
  if (runFolderExperiment(root) != p.state.experiment.name)
    throw InputError(root.string() + ": not prepared for experiment '" + p.state.experiment.name +
                     "' (privmap plan " + options.experiment.string() + " -o " + root.string() +
                     " prepares it)");

  // The studies the stage serves, and what kind of stage it is.
  Experiment narrowed = p.state.experiment;
  narrowed.studies.clear();
  std::optional<RunStageKind> kind;
  for (std::size_t i = 0; i < p.ids.size(); ++i) {
    const Study& s = p.state.experiment.studies[i];
    const StudyIds& ids = p.ids[i];
    std::optional<RunStageKind> k;
    if (ids.roadmap == id) k = RunStageKind::roadmap;
    if (!ids.labels.empty() && ids.labels == id) k = RunStageKind::labels;
    if (ids.study == id) k = s.crowd ? RunStageKind::crowd : RunStageKind::sweep;
    if (!k) continue;
    kind = k;
    // A stage computes the study's own roadmap, labels or sweep, replicate (0, 0); the other
    // replicates are not stages of their own yet: the report stage computes them.
    narrowed.studies.emplace_back(s).replicates = StudyReplicates{};
  }
  if (!kind)
    throw InputError("--stage: '" + id + "' is not a stage of experiment '" +
                     p.state.experiment.name + "' (" + options.experiment.string() +
                     "); privmap plan lists its stages");

  RunState st(options, std::move(narrowed), root, log);
  st.scenes = std::move(p.state.scenes);  // the loaded scenes; their nodes keep their addresses
  RunStageOutput output;
  runWithThreads(options.threads, [&] {
    planRoadmapStage(st);
    RoadmapJob& r = *st.study_roadmap.front();
    if (*kind == RunStageKind::roadmap) {
      runJob(r, st.log);
      output = {r.file, r.key, r.cached};
      return;
    }
    const StudyIds roadmap_ids = studyIds(st).front();
    requireInCache(r.file, id, roadmap_ids.roadmap);
    runJob(r, st.log);
    planLabelStage(st);
    if (*kind == RunStageKind::labels) {
      LabelJob& l = *st.study_labels.front();
      runJob(l, st.log);
      output = {l.file, l.key, l.cached};
      return;
    }
    if (*kind == RunStageKind::sweep) {
      LabelJob& l = *st.study_labels.front();
      requireInCache(l.file, id, roadmap_ids.labels);
      runJob(l, st.log);
      planStudyStage(st);
      SweepJob& job = st.sweeps.front();
      const SceneEntry& scene = st.scenes.at(job.study->scene);
      if (!runners.sweep) {
        runJob(job, scene, st.log);
        output = {job.options.output, job.key, job.cached};
        return;
      }
      const StageFolderInputs inputs{scene.loaded, *r.roadmap, *l.labels, scene.file_hash, job.key};
      const SweepInputNames names{job.options.scene.string(), r.file.string(), l.file.string()};
      const std::string& name = job.study->name;
      const std::function<void(const std::string&)> line = [&](const std::string& text) {
        st.log.line("[sweep] " + name + ": " + text);
      };
      output = runners.sweep({inputs, job.options, names, st.root, name, line, st.log.progress});
      return;
    }
    planStudyStage(st);
    CrowdJob& job = st.crowds.front();
    if (!runners.crowd) {
      runJob(job, st.log);
      output = {job.folder, job.key, job.cached};
      return;
    }
    const nlohmann::json manifest = crowdManifestFields(job);
    const std::string name = job.study->name;
    const std::function<void(const std::string&)> line = [&](const std::string& text) {
      st.log.line("[crowd] " + name + ": " + text);
    };
    output = runners.crowd({job.scene->loaded, job.scene->file_hash, job.study->group,
                            *job.roadmap->roadmap, job.settings, job.key, st.root, job.folder,
                            manifest, line, st.log.progress});
  });
  return output;
}

}  // namespace privmap::batch
