// What a finished run leaves beside its results: report.md and run.json, rewritten every
// time (cheap, and they describe this run).

#include <nlohmann/json.hpp>

#include "privmap/experiment/run_manifest.hpp"
#include "privmap/experiment/run_report.hpp"
#include "privmap/foundation/atomic_file.hpp"
#include "privmap/labels/label_settings.hpp"
#include "run_comparisons.hpp"
#include "run_state.hpp"

namespace privmap::batch::run {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

StudyOutcome outcome(const RunState& st, const Study& s, const fs::path& folder) {
  StudyOutcome o;
  o.name = s.name;
  o.title = s.title;
  o.scene = st.scenes.at(s.scene).stem;
  o.group = s.group;
  o.regions = st.scenes.at(s.scene).loaded.scene.regions.size();
  o.summary = json::parse(readFileOr(folder / "summary.json", "{}"));
  o.sweep_folder = "studies/" + s.name;
  o.figure = figureOf(st, s.name);
  return o;
}

}  // namespace

std::string figureOf(const RunState& st, const std::string& name) {
  for (const FigureJob& f : st.figures)
    if (f.name == name && f.drawn) return "figures/" + name + ".png";
  return {};
}

json stageJson(const fs::path& root, const fs::path& file, const ContentHash& id, bool cached,
               double seconds) {
  return {{"file", fs::relative(file, root).string()},
          {"hash", id.hex()},
          {"cached", cached},
          {"seconds", seconds}};
}

/// report.md and run.json, rewritten every time (cheap, and they describe this run).
RunSummary writeRunRecord(const RunState& st, Clock::time_point start) {
  std::vector<StudyOutcome> outcomes;
  for (const SweepJob& job : st.sweeps) {
    StudyOutcome& o =
        outcomes.emplace_back(outcome(st, *job.study, studyResultFolder(st, *job.study)));
    o.model = describeVisibility(job.study->labels.visibility);
  }
  for (const CrowdJob& job : st.crowds) {
    StudyOutcome& o = outcomes.emplace_back(outcome(st, *job.study, job.folder));
    o.model =
        "rays " + std::to_string(job.study->labels.visibility.rays) + ", occlusion on and off";
    o.crowd = true;
  }
  Hasher experiment_hash;
  experiment_hash.fileBytes(st.options.experiment);
  RunFacts facts;
  facts.experiment = st.experiment.name + " (" + st.options.experiment.string() + ")";
  facts.experiment_hash = experiment_hash.digest().hex();
  facts.git_revision = gitRevision();
  const json machine = machineInfo();
  facts.machine = machine["cpu"].get<std::string>() + ", " +
                  std::to_string(machine["logical_cores"].get<unsigned>()) + " cores";
  facts.created = utcNow();
  facts.wall_seconds = secondsSince(start);
  facts.stage_seconds = st.stage_seconds;
  facts.overview_figure = figureOf(st, "overview");
  addFrontOutcomes(st, outcomes, facts);
  addPlannerOutcomes(st, outcomes);
  addSensorOutcomes(st, outcomes);
  facts.comparisons = compareRunStudies(st);
  writeFileAtomically(st.root / "comparisons.json", facts.comparisons.dump(2) + "\n");
  writeFileAtomically(st.root / "report.md", runReport(facts, outcomes) + picturesReport(st));

  RunSummary summary;
  summary.studies = st.experiment.studies.size();
  json studies = json::array();
  for (const SweepJob& job : st.sweeps) {
    const RoadmapJob& r = *job.labels->roadmap;
    studies.push_back(
        {{"name", job.study->name},
         {"description", describeStudy(*job.study)},
         {"roadmap", stageJson(st.root, r.file, r.checksum, r.cached, r.seconds)},
         {"labels", stageJson(st.root, job.labels->file, job.labels->checksum, job.labels->cached,
                              job.labels->seconds)},
         {"sweep", stageJson(st.root, job.options.output, job.key, job.cached, job.seconds)}});
    if (const json fronts = frontStageJson(st, *job.study); !fronts.is_null())
      studies.back()["fronts"] = fronts;
    if (const json planners = plannerStageJson(st, *job.study); !planners.is_null())
      studies.back()["planners"] = planners;
    if (const json sensors = sensorStageJson(st, *job.study); !sensors.is_null())
      studies.back()["sensors"] = sensors;
    if (const json replicates = replicateStageJson(st, *job.study); !replicates.is_null())
      studies.back()["replicates"] = replicates;
  }
  for (const CrowdJob& job : st.crowds) {
    const RoadmapJob& r = *job.roadmap;
    studies.push_back(
        {{"name", job.study->name},
         {"description", describeStudy(*job.study)},
         {"roadmap", stageJson(st.root, r.file, r.checksum, r.cached, r.seconds)},
         {"crowds", stageJson(st.root, job.folder, job.key, job.cached, job.seconds)}});
  }
  // Every distinct stage once (studies share roadmaps and labels).
  const auto count = [&](bool cached) { (cached ? summary.stages_cached : summary.stages_run)++; };
  for (const auto& [hex, job] : st.roadmaps) count(job.cached);
  for (const auto& [hex, job] : st.labels) count(job.cached);
  for (const SweepJob& job : st.sweeps) count(job.cached);
  for (const CrowdJob& job : st.crowds) count(job.cached);
  countFrontStages(st, summary);
  countPlannerStages(st, summary);
  countSensorStages(st, summary);
  countReplicateStages(st, summary);

  json stages = json::object();
  for (const auto& [name, seconds] : st.stage_seconds) stages[name] = seconds;
  summary.seconds = secondsSince(start);
  json manifest = manifestHeader("privmap-run", 1);
  manifest.update({{"experiment_name", st.experiment.name},
                   {"experiment", st.options.experiment.string()},
                   {"experiment_hash", facts.experiment_hash},
                   {"command", st.options.command},
                   {"created", facts.created},  // the report's own time
                   {"wall_seconds", summary.seconds},
                   {"stage_seconds", stages},
                   {"studies", studies}});
  writeFileAtomically(st.root / "run.json", manifest.dump(2) + "\n");
  summary.report = st.root / "report.md";
  return summary;
}

}  // namespace privmap::batch::run
