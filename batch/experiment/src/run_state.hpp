#pragma once
// One run of `privmap run` as data: the experiment, its output folder, and the jobs of every
// stage, shared between studies (by key) and filled in as the stages run. The stages
// (run_stages.cpp) plan and run jobs into it; the record (run_record.cpp) describes it.

#include <deque>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "privmap/experiment/run_command.hpp"
#include "privmap/foundation/stopwatch.hpp"
#include "run_fronts.hpp"
#include "run_jobs.hpp"
#include "run_pictures.hpp"
#include "run_planners.hpp"
#include "run_replicates.hpp"
#include "run_sensors.hpp"

namespace privmap::batch::run {

struct RunState {
  RunState(const RunOptions& options, Experiment experiment, std::filesystem::path root,
           std::ostream& log)
      : options(options),
        experiment(std::move(experiment)),
        root(std::move(root)),
        log(log, options.cancelled) {}

  const RunOptions& options;
  const Experiment experiment;
  const std::filesystem::path root;
  StageContext log;
  std::map<std::filesystem::path, SceneEntry> scenes;
  std::map<std::string, RoadmapJob> roadmaps;  ///< by key
  std::map<std::string, LabelJob> labels;      ///< by key
  std::vector<RoadmapJob*> study_roadmap;      ///< per study
  std::vector<LabelJob*> study_labels;         ///< per study; null for crowd studies
  /// Per study, per roadmap replicate i (seed roadmap.seed + i); [0] is study_roadmap's.
  std::vector<std::vector<RoadmapJob*>> replicate_roadmaps;
  std::vector<std::vector<LabelJob*>> replicate_labels;  ///< the same; empty for crowd studies
  std::vector<SweepJob> sweeps;                          ///< per weight study: replicate (0, 0)
  std::deque<SweepJob> replicate_sweeps;  ///< every other replicate's (stable addresses)
  std::vector<ReplicateJob> replicates;   ///< per study with more than one replicate
  std::vector<CrowdJob> crowds;
  std::vector<FrontJob> fronts;
  std::vector<PlannerJob> planners;
  std::vector<SensorJob> sensors;
  std::vector<FigureJob> figures;  ///< queued by the stages, drawn by the figure stage
  bool plotting = false;
  std::vector<PictureJob> pictures;  ///< per weight study, when the run draws pictures
  std::string picture_note;          ///< why the run draws no pictures (no Chromium)
  std::vector<std::pair<std::string, double>> stage_seconds;  ///< stage name, seconds
};

/// Every sweep of the run: the studies' own, then their other replicates'.
template <class Visit>
void forEachSweep(RunState& st, Visit&& visit) {
  for (SweepJob& job : st.sweeps) visit(job);
  for (SweepJob& job : st.replicate_sweeps) visit(job);
}

/// A study's title for figures and the report (its name when it has none).
inline std::string titleOf(const Study& s) { return s.title.empty() ? s.name : s.title; }

/// A weight study's sweep settings (its fronts and planner studies draw the same queries).
SweepSettings studySweepSettings(const RunState& st, const Study& s);
/// scenes::visibilityHash of the study's labels: its visibility settings and cameras (an
/// unknown camera is an InputError naming the study's labels.cameras).
ContentHash studyVisibilityHash(const scenes::Scene& scene, const Study& s);

/// Every scene the experiment names, loaded once, with the hash of its file.
void loadScenes(RunState& st);
bool hasCrowdStudies(const RunState& st);
/// One roadmap per distinct (scene validity, group, settings): planned (jobs keyed, nothing
/// read), then run.
void planRoadmapStage(RunState& st);
void runRoadmapStage(RunState& st);
/// One label file per distinct (roadmap, visibility, resolution); crowd studies label per crowd.
/// Planning needs the roadmaps (their checksums name the labels), and checks the resolution
/// against each before any labelling.
void planLabelStage(RunState& st);
void runLabelStage(RunState& st);
/// A sweep per weight study, a crowd study per crowd study, all concurrently; then each
/// studies/<name> links to its folder. Planning needs the labels.
void planStudyStage(RunState& st);
void runStudyStage(RunState& st);
/// A figure per study and an overview of the weight studies, when Python can draw them.
void runFigureStage(RunState& st);
/// Writes report.md and run.json; returns the run's summary.
RunSummary writeRunRecord(const RunState& st, Clock::time_point start);

/// Points studies/<name> at its current result folder (relative link, replaced atomically).
void linkStudy(const std::filesystem::path& root, const std::string& name,
               const std::filesystem::path& folder);
/// "figures/<name>.png" when that figure was drawn, else empty.
std::string figureOf(const RunState& st, const std::string& name);
/// A stage as run.json records it: {file (relative to root), hash, cached, seconds}.
nlohmann::json stageJson(const std::filesystem::path& root, const std::filesystem::path& file,
                         const ContentHash& id, bool cached, double seconds);

}  // namespace privmap::batch::run
