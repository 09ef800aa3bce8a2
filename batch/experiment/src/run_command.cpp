#include "privmap/experiment/run_command.hpp"

#include <tbb/task_group.h>

#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

#include "privmap/experiment/python_scripts.hpp"
#include "privmap/experiment/run_manifest.hpp"
#include "privmap/experiment/run_report.hpp"
#include "privmap/experiment/run_stage.hpp"
#include "privmap/foundation/atomic_file.hpp"
#include "privmap/foundation/folder_lock.hpp"
#include "privmap/foundation/input_error.hpp"
#include "privmap/foundation/output_path.hpp"
#include "privmap/foundation/stopwatch.hpp"
#include "privmap/foundation/text_format.hpp"
#include "privmap/foundation/thread_arena.hpp"
#include "privmap/labels/label_settings.hpp"
#include "privmap/scenes/scene_hash.hpp"
#include "run_state.hpp"

namespace privmap::batch {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using namespace run;

/// Names the experiment a run folder belongs to from the moment the run claims it, so a run
/// that is interrupted before it writes run.json can be resumed into the same folder.
constexpr const char* kRunMarker = ".privmap-run";

/// The experiment recorded in `file` ({"experiment_name": …}); empty when there is none.
std::string recordedExperiment(const fs::path& file) {
  std::ifstream in(file);
  const json record = in ? json::parse(in, nullptr, false) : json();
  if (!record.is_object() || !record.contains("experiment_name") ||
      !record["experiment_name"].is_string())
    return {};
  return record["experiment_name"].get<std::string>();
}

/// The folders of a run folder, made when it is claimed.
constexpr const char* kRunFolders[] = {"cache/roadmaps", "cache/labels",     "cache/sweeps",
                                       "cache/crowds",   "cache/replicates", "studies",
                                       "figures"};

/// Removes what a killed run left half-written in its own folder: the hidden temporary files
/// of atomic writes (".<name>.XXXXXX") and of study links. (Temporary sweep folders are
/// OutputFolder's to clean.) Only called while holding the run folder's lock.
void removeAbandonedTemporaries(const fs::path& root) {
  std::error_code ec;
  std::vector<fs::path> stale;
  for (auto it = fs::recursive_directory_iterator(root, ec); !ec && it != decltype(it)(); ++it) {
    const std::string name = it->path().filename().string();
    const bool hidden_temporary = name.size() > 8 && name[0] == '.' && name != kRunMarker &&
                                  (name[name.size() - 7] == '.' || name.ends_with(".link")) &&
                                  !it->is_directory(ec);
    if (hidden_temporary) stale.push_back(it->path());
    // Temporary folders are OutputFolder's; a workflow engine's own state is the engine's.
    if (it->is_directory(ec) &&
        (name.find(".partial-") != std::string::npos || name == ".snakemake"))
      it.disable_recursion_pending();
  }
  for (const fs::path& p : stale) fs::remove(p, ec);
}

/// The output folder is ours: empty, new, or holding a run of this experiment (finished, with
/// run.json, or interrupted, with the marker only), and no other run is writing into it.
/// Claims it by locking it (for as long as the returned lock lives) and writing the marker.
FolderLock claimOutputFolder(const fs::path& folder, const std::string& experiment) {
  std::error_code ec;
  if (fs::exists(folder, ec) && !fs::is_directory(folder, ec))
    throw InputError(folder.string() + ": exists and is not a folder");
  fs::create_directories(folder);
  std::optional<FolderLock> lock = FolderLock::tryExclusive(folder);
  if (!lock)
    throw InputError(folder.string() +
                     ": another privmap run is writing into this folder; wait for it to finish "
                     "or choose another -o");
  if (!fs::is_empty(folder, ec)) {
    std::string owner = recordedExperiment(folder / "run.json");
    if (owner.empty()) owner = recordedExperiment(folder / kRunMarker);
    if (owner.empty())
      throw InputError(folder.string() +
                       ": exists and is not a privmap run folder (no run.json); choose "
                       "another -o");
    if (owner != experiment)
      throw InputError(folder.string() + ": holds the run of experiment '" + owner + "', not '" +
                       experiment + "'; choose another -o");
  }
  removeAbandonedTemporaries(folder);
  writeFileAtomically(folder / kRunMarker, json{{"experiment_name", experiment}}.dump() + "\n");
  return std::move(*lock);
}

/// Runs a stage and records its wall time under `name`.
template <class Stage>
void timed(RunState& st, const char* name, Stage&& stage) {
  const auto t0 = Clock::now();
  stage(st);
  st.stage_seconds.push_back({name, secondsSince(t0)});
}

}  // namespace

std::string runFolderExperiment(const fs::path& folder) {
  const std::string owner = recordedExperiment(folder / "run.json");
  return owner.empty() ? recordedExperiment(folder / kRunMarker) : owner;
}

fs::path prepareRunFolder(const RunOptions& options) {
  const Experiment experiment = loadExperiment(options.experiment);
  fs::path root = options.output.empty() ? fs::path("out") / experiment.name : options.output;
  requireSafeOutput("-o", root, {{"experiment", options.experiment}});
  const FolderLock claim = claimOutputFolder(root, experiment.name);
  for (const char* sub : kRunFolders) fs::create_directories(root / sub);
  return root;
}

RunSummary runExperiment(const RunOptions& options, std::ostream& out, std::ostream& log) {
  const auto start = Clock::now();
  Experiment experiment = loadExperiment(options.experiment);
  fs::path root = options.output.empty() ? fs::path("out") / experiment.name : options.output;
  requireSafeOutput("-o", root, {{"experiment", options.experiment}});
  const FolderLock claim = claimOutputFolder(root, experiment.name);
  for (const char* sub : kRunFolders) fs::create_directories(root / sub);
  RunState st(options, std::move(experiment), std::move(root), log);
  runWithThreads(options.threads, [&] {
    loadScenes(st);
    timed(st, "roadmaps", runRoadmapStage);
    timed(st, "labels", runLabelStage);
    timed(st, hasCrowdStudies(st) ? "sweeps and crowds" : "sweeps", runStudyStage);
    if (!st.replicates.empty()) timed(st, "replicates", runReplicateStage);
    if (hasFrontStudies(st)) timed(st, "fronts", runTradeOffStage);
    if (hasPlannerStudies(st)) timed(st, "planners", runPlannerStage);
    if (hasSensorStudies(st)) timed(st, "sensors", runSensorStudies);
    timed(st, "figures", runFigureStage);
    runPictureStage(st);  // not a timed stage: run.json is the same with or without pictures
  });
  RunSummary summary = writeRunRecord(st, start);
  out << "run " << st.experiment.name << ": " << summary.studies << " studies, "
      << summary.stages_run << " stages run, " << summary.stages_cached << " cached, "
      << fixed(summary.seconds, 1) << " s -> " << summary.report.string() << '\n';
  return summary;
}

}  // namespace privmap::batch
