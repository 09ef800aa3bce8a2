#include "run_sensors.hpp"

#include "privmap/foundation/output_folder.hpp"
#include "privmap/foundation/stopwatch.hpp"
#include "privmap/sensors/sensor_outputs.hpp"
#include "run_state.hpp"

namespace privmap::batch::run {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

/// The study's name in studies/ and figures/: a dot cannot be in a study's own name.
std::string sensorsName(const Study& s) { return s.name + ".sensors"; }

ContentHash sensorInputsHash(const ContentHash& scene_file, const LabelJob& labels,
                             const SweepSettings& o) {
  Hasher h;
  h.string("privmap sensors v2");  // bump when the folder's files change
  h.hash(scene_file).hash(labels.roadmap->checksum).hash(labels.checksum);
  h.f64s(o.weights).u64(o.queries).u64(o.seed);
  h.u64(o.intervals.resamples).f64(o.intervals.confidence).u64(o.intervals.seed);
  return h.digest();
}

void planSensors(RunState& st) {
  for (std::size_t i = 0; i < st.experiment.studies.size(); ++i) {
    const Study& s = st.experiment.studies[i];
    if (!s.sensors || s.crowd) continue;
    SensorJob& job = st.sensors.emplace_back();
    job.study = &s;
    job.labels = st.study_labels[i];
    job.settings = studySweepSettings(st, s);
    job.settings.focus = {};  // the study chooses its own views
    job.key = sensorInputsHash(st.scenes.at(s.scene).file_hash, *job.labels, job.settings);
    job.files = {s.scene,
                 job.labels->roadmap->file,
                 job.labels->file,
                 st.root / "cache/sensors" / (s.name + "_" + key16(job.key)),
                 false,
                 st.options.command + "  # study " + s.name + " sensors"};
  }
}

void runJob(SensorJob& job, const SceneEntry& scene, StageContext& log) {
  const auto t0 = Clock::now();
  const std::string& name = job.study->name;
  if (recordedInputsHash(job.files.output) == job.key.hex()) {
    job.cached = true;
    log.line("[sensors] " + name + ": cached");
    return;
  }
  const RoadmapJob& r = *job.labels->roadmap;
  const LabelFile& labels = *job.labels->labels;
  const SweepInputNames names{job.files.scene.string(), r.file.string(), job.labels->file.string()};
  const SensorRun run =
      runSensorStage(scene.loaded, *r.roadmap, labels, job.settings, log.progress, names);
  OutputFolder folder(job.files.output, job.key);
  folder.write("cameras.csv", camerasCsv(run));
  folder.write("targets.csv", targetsCsv(run));
  folder.write("summary.json", sensorSummary(run, job.settings.intervals).dump(2) + "\n");
  const StageFolderInputs inputs{scene.loaded, *r.roadmap, labels, scene.file_hash, job.key};
  const json manifest = stageManifest("privmap-sensors", 1, job.files, inputs,
                                      {{"weights", job.settings.weights},
                                       {"queries", job.settings.queries},
                                       {"seed", job.settings.seed},
                                       {"threads", job.settings.threads}},
                                      {{"unattached_queries", run.unattached},
                                       {"query_seconds", run.query_seconds},
                                       {"study_seconds", run.seconds}});
  folder.write("manifest.json", manifest.dump(2) + "\n");
  folder.commit();
  job.seconds = secondsSince(t0);
  log.line("[sensors] " + name + ": " + describeSensors(run) + " -> " + job.files.output.string());
}

}  // namespace

bool hasSensorStudies(const RunState& st) {
  for (const Study& s : st.experiment.studies)
    if (s.sensors && !s.crowd) return true;
  return false;
}

void runSensorStudies(RunState& st) {
  fs::create_directories(st.root / "cache/sensors");
  planSensors(st);
  // One at a time: each stage's sweeps already use every thread.
  for (SensorJob& job : st.sensors) runJob(job, st.scenes.at(job.study->scene), st.log);
  for (SensorJob& job : st.sensors) {
    linkStudy(st.root, sensorsName(*job.study), job.files.output);
    Hasher key;
    key.string("privmap run sensors figure v1").hash(job.key);
    st.figures.push_back(
        {sensorsName(*job.study),
         "plot_sensors.py",
         {(st.root / "studies" / sensorsName(*job.study)).string(), "--title", job.study->name},
         key.digest()});
  }
}

void addSensorOutcomes(const RunState& st, std::vector<StudyOutcome>& outcomes) {
  for (const SensorJob& job : st.sensors)
    for (StudyOutcome& o : outcomes)
      if (o.name == job.study->name) {
        o.sensors = readStageSummary(job.files.output);
        o.sensors_folder = "studies/" + sensorsName(*job.study);
        o.sensors_figure = figureOf(st, sensorsName(*job.study));
      }
}

json sensorStageJson(const RunState& st, const Study& study) {
  for (const SensorJob& job : st.sensors)
    if (job.study == &study)
      return stageJson(st.root, job.files.output, job.key, job.cached, job.seconds);
  return nullptr;
}

void countSensorStages(const RunState& st, RunSummary& summary) {
  for (const SensorJob& job : st.sensors)
    (job.cached ? summary.stages_cached : summary.stages_run)++;
}

}  // namespace privmap::batch::run
