#include "run_planners.hpp"

#include "privmap/foundation/output_folder.hpp"
#include "privmap/foundation/stopwatch.hpp"
#include "privmap/foundation/text_format.hpp"
#include "privmap/planners/planner_stage.hpp"
#include "run_state.hpp"

namespace privmap::batch::run {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

/// The study's name in studies/ and figures/: a dot cannot be in a study's own name.
std::string plannersName(const Study& s) { return s.name + ".planners"; }

/// Everything a planner study's files depend on (not the thread count).
ContentHash plannerKey(const RunState& st, const Study& s, const LabelJob& labels,
                       const PlannerStudySettings& p) {
  Hasher h;
  h.string("privmap run planners v1");  // bump when a planner study's files change
  h.hash(st.scenes.at(s.scene).file_hash).hash(labels.roadmap->checksum).hash(labels.checksum);
  for (const auto* list : {&p.agnostic_planners, &p.privacy_planners}) {
    h.u64(list->size());
    for (const std::string& name : *list) h.string(name);
  }
  h.f64s(p.weights).f64(p.time_budget).f64(p.memory_limit).u64(p.queries).u64(p.seed);
  h.u64(p.planner_seed).u64(p.simplify).u64(p.runs);
  return h.digest();
}

void plan(RunState& st) {
  for (std::size_t i = 0; i < st.experiment.studies.size(); ++i) {
    const Study& s = st.experiment.studies[i];
    if (!s.planners || s.crowd) continue;
    PlannerJob& job = st.planners.emplace_back();
    job.study = &s;
    job.labels = st.study_labels[i];
    job.settings = *s.planners;
    job.settings.threads = st.options.threads;
    job.key = plannerKey(st, s, *job.labels, job.settings);
    job.folder = st.root / "cache/planners" / (s.name + "_" + key16(job.key));
  }
}

void runJob(PlannerJob& job, const SceneEntry& scene, StageContext& log) {
  const auto t0 = Clock::now();
  const std::string& name = job.study->name;
  if (recordedInputsHash(job.folder) == job.key.hex()) {
    job.cached = true;
    log.line("[planners] " + name + ": cached");
    return;
  }
  const RoadmapJob& r = *job.labels->roadmap;
  const SweepInputNames names{job.study->scene.string(), r.file.string(),
                              job.labels->file.string()};
  const PlannerStudyResult result =
      runPlannerStage(scene.loaded, *r.roadmap, *job.labels->labels, job.settings,
                      {job.folder, job.key}, log.progress, names);
  job.seconds = secondsSince(t0);
  log.line("[planners] " + name + ": " + std::to_string(result.runs.size()) + " solves (" +
           std::to_string(job.settings.queries) + " queries, " +
           general(job.settings.time_budget, 3) + " s each) in " + fixed(job.seconds, 1) +
           " s -> " + job.folder.string());
}

void queueFigures(RunState& st) {
  for (const PlannerJob& job : st.planners) {
    Hasher h;
    h.string("privmap run planners figure v2").hash(job.key).string(titleOf(*job.study));
    st.figures.push_back({plannersName(*job.study),
                          "plot_planners.py",
                          {(st.root / "studies" / plannersName(*job.study)).string(), "--labels",
                           job.study->name, "--title", titleOf(*job.study) + ": OMPL planners"},
                          h.digest()});
  }
}

}  // namespace

bool hasPlannerStudies(const RunState& st) {
  for (const Study& s : st.experiment.studies)
    if (s.planners && !s.crowd) return true;
  return false;
}

void runPlannerStage(RunState& st) {
  fs::create_directories(st.root / "cache/planners");
  plan(st);
  for (PlannerJob& job : st.planners) runJob(job, st.scenes.at(job.study->scene), st.log);
  for (const PlannerJob& job : st.planners)
    linkStudy(st.root, plannersName(*job.study), job.folder);
  queueFigures(st);
}

void addPlannerOutcomes(const RunState& st, std::vector<StudyOutcome>& outcomes) {
  for (const PlannerJob& job : st.planners)
    for (StudyOutcome& o : outcomes)
      if (o.name == job.study->name) {
        const json j = json::parse(readFileOr(job.folder / "summary.json", "null"), nullptr, false);
        o.planners = j.is_discarded() ? json() : j;
        o.planners_folder = "studies/" + plannersName(*job.study);
        if (const std::string f = figureOf(st, plannersName(*job.study)); !f.empty())
          o.planners_figure = f;
      }
}

json plannerStageJson(const RunState& st, const Study& study) {
  for (const PlannerJob& job : st.planners)
    if (job.study == &study)
      return stageJson(st.root, job.folder, job.key, job.cached, job.seconds);
  return nullptr;
}

void countPlannerStages(const RunState& st, RunSummary& summary) {
  for (const PlannerJob& job : st.planners)
    (job.cached ? summary.stages_cached : summary.stages_run)++;
}

}  // namespace privmap::batch::run
