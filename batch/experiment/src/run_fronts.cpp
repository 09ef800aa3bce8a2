#include "run_fronts.hpp"

#include <tbb/task_group.h>

#include <algorithm>
#include <tuple>

#include "privmap/foundation/stopwatch.hpp"
#include "privmap/foundation/text_format.hpp"
#include "run_state.hpp"

namespace privmap::batch::run {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

/// The study's name in studies/ and figures/: a dot cannot be in a study's own name.
std::string frontsName(const Study& s) { return s.name + ".fronts"; }

const SweepJob* sweepOf(const RunState& st, const Study& s) {
  for (const SweepJob& job : st.sweeps)
    if (job.study == &s) return &job;
  return nullptr;
}

/// One job per study with fronts, on the study's labels and queries.
void planFronts(RunState& st) {
  for (std::size_t i = 0; i < st.experiment.studies.size(); ++i) {
    const Study& s = st.experiment.studies[i];
    if (!s.fronts || s.crowd) continue;
    FrontJob& job = st.fronts.emplace_back();
    job.study = &s;
    job.labels = st.study_labels[i];
    job.sweep = sweepOf(st, s);
    FrontOptions& o = job.options;
    static_cast<SweepSettings&>(o) = studySweepSettings(st, s);
    o.full = s.fronts->full;
    o.budgets = s.fronts->budgets;
    std::tie(o.scene, o.roadmap, o.labels) =
        std::tie(s.scene, job.labels->roadmap->file, job.labels->file);
    o.command = st.options.command + "  # study " + s.name + " fronts";
    job.key = frontInputsHash(st.scenes.at(s.scene).file_hash, job.labels->roadmap->checksum,
                              job.labels->checksum, o);
    o.output = st.root / "cache/fronts" / (s.name + "_" + key16(job.key));
  }
}

void runJob(FrontJob& job, const SceneEntry& scene, StageContext& log) {
  const auto t0 = Clock::now();
  const std::string& name = job.study->name;
  if (recordedInputsHash(job.options.output) == job.key.hex()) {
    job.cached = true;
    log.line("[fronts] " + name + ": cached");
    return;
  }
  const RoadmapJob& r = *job.labels->roadmap;
  const LabelFile& labels = *job.labels->labels;
  const StageFolderInputs inputs{scene.loaded, *r.roadmap, labels, scene.file_hash, job.key};
  OutputFolder folder(job.options.output, job.key);
  const SweepInputNames names{job.options.scene.string(), r.file.string(),
                              job.labels->file.string()};
  const FrontRun run =
      runFrontStage(scene.loaded, *r.roadmap, labels, job.options, log.progress, names);
  writeFrontFolder(folder, run, job.options, inputs);
  folder.commit();
  job.seconds = secondsSince(t0);
  log.line("[fronts] " + name + ": " + describeFronts(run) + " -> " + job.options.output.string());
}

/// One figure job for every study's fronts figure (its curves over w and its trade-offs, the
/// sweep's weights marked) and their overview: one Python start-up for all, drawn by the
/// figure stage.
void queueFigures(RunState& st) {
  Hasher key;
  key.string("privmap run fronts figures v1");
  std::vector<std::string> fronts, sweeps, titles, each;
  for (const FrontJob& job : st.fronts) {
    const Study& s = *job.study;
    fronts.push_back((st.root / "studies" / frontsName(s)).string());
    sweeps.push_back((st.root / "studies" / s.name).string());
    titles.push_back(s.name);
    each.push_back((st.root / "figures" / frontsName(s)).string());
    key.hash(job.key).string(s.name).hash(job.sweep ? job.sweep->key : ContentHash{});
  }
  std::vector<std::string> args = fronts;
  const auto add = [&](const char* option, const std::vector<std::string>& values) {
    args.push_back(option);
    args.insert(args.end(), values.begin(), values.end());
  };
  add("--labels", titles);
  add("--each", each);
  if (std::all_of(st.fronts.begin(), st.fronts.end(), [](const FrontJob& j) { return j.sweep; }))
    add("--sweeps", sweeps);
  st.figures.push_back({"fronts_overview", "plot_fronts.py", std::move(args), key.digest()});
}

}  // namespace

bool hasFrontStudies(const RunState& st) {
  for (const Study& s : st.experiment.studies)
    if (s.fronts && !s.crowd) return true;
  return false;
}

void runTradeOffStage(RunState& st) {
  fs::create_directories(st.root / "cache/fronts");
  planFronts(st);
  tbb::task_group tasks;
  for (FrontJob& job : st.fronts)
    tasks.run([&] { runJob(job, st.scenes.at(job.study->scene), st.log); });
  tasks.wait();
  for (const FrontJob& job : st.fronts)
    linkStudy(st.root, frontsName(*job.study), job.options.output);
  queueFigures(st);
}

void addFrontOutcomes(const RunState& st, std::vector<StudyOutcome>& outcomes, RunFacts& facts) {
  for (const FrontJob& job : st.fronts)
    for (StudyOutcome& o : outcomes)
      if (o.name == job.study->name) {
        o.fronts = readStageSummary(job.options.output);
        o.fronts_folder = "studies/" + frontsName(*job.study);
        // Drawn with the overview, by the same figure job.
        if (!figureOf(st, "fronts_overview").empty())
          o.fronts_figure = "figures/" + frontsName(*job.study) + ".png";
      }
  facts.fronts_overview_figure = figureOf(st, "fronts_overview");
}

json frontStageJson(const RunState& st, const Study& study) {
  for (const FrontJob& job : st.fronts)
    if (job.study == &study)
      return stageJson(st.root, job.options.output, job.key, job.cached, job.seconds);
  return nullptr;
}

void countFrontStages(const RunState& st, RunSummary& summary) {
  for (const FrontJob& job : st.fronts) (job.cached ? summary.stages_cached : summary.stages_run)++;
}

}  // namespace privmap::batch::run
