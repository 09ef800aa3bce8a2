#pragma once
// The stages of `privmap run`, one job each: a job knows where its output lives (named by the
// hash of its inputs), finds it cached or computes it, and says which in one stage line. The
// runner (run_command.cpp) plans the jobs, shares them between studies and runs independent
// ones as TBB tasks.

#include <filesystem>
#include <functional>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "privmap/crowds/crowd_study.hpp"
#include "privmap/experiment/crowd_study_folder.hpp"
#include "privmap/experiment/experiment.hpp"
#include "privmap/experiment/sweep_folder.hpp"
#include "privmap/foundation/content_hash.hpp"
#include "privmap/foundation/progress.hpp"
#include "privmap/roadmap/roadmap_settings.hpp"
#include "privmap/scenes/loaded_scene.hpp"

namespace privmap::batch::run {

/// What every job shares: stage lines from concurrent tasks, one whole line at a time, and the
/// run's cancellation (polled by every stage).
class StageContext {
 public:
  StageContext(std::ostream& out, std::function<bool()> cancelled) : out_(out) {
    progress.cancelled = std::move(cancelled);
  }
  void line(const std::string& text) {
    const std::lock_guard lock(mutex_);
    out_ << text << '\n' << std::flush;
  }
  Progress progress;  ///< no bars (stage lines instead); cancellation only

 private:
  std::ostream& out_;
  std::mutex mutex_;
};

/// A scene the experiment names, loaded once.
struct SceneEntry {
  scenes::LoadedScene loaded;
  ContentHash file_hash;
  std::string stem;
};

struct RoadmapJob {
  const SceneEntry* scene = nullptr;
  std::string group;
  roadmap::RoadmapSettings settings;
  ContentHash key;
  std::filesystem::path file;
  // Results.
  std::shared_ptr<const roadmap::Roadmap> roadmap;  ///< the file's contents, kept for later stages
  ContentHash checksum;
  bool cached = false;
  double seconds = 0.0;
  std::size_t vertices = 0, edges = 0;
};

struct LabelJob {
  const RoadmapJob* roadmap = nullptr;
  kernels::VisibilitySettings visibility;
  std::optional<double> resolution;
  std::vector<std::string> cameras;  ///< by name; empty: the group's own camera
  bool allow_large = false;          ///< the experiment's allow_large (checked when planned)
  ContentHash key;
  std::filesystem::path file;
  std::shared_ptr<const LabelFile> labels;  ///< the file's contents, kept for the sweep
  ContentHash checksum;
  bool cached = false;
  double seconds = 0.0;
};

struct SweepJob {
  const Study* study = nullptr;
  const LabelJob* labels = nullptr;
  std::uint64_t roadmap_seed = 0, query_seed = 0;  ///< the replicate's (the study's own: its)
  SweepOptions options;
  ContentHash key;
  bool cached = false;
  double seconds = 0.0;
};

struct CrowdJob {
  const Study* study = nullptr;
  const SceneEntry* scene = nullptr;
  const RoadmapJob* roadmap = nullptr;
  CrowdStudySettings settings;
  std::string command;
  ContentHash key;
  std::filesystem::path folder;
  bool cached = false;
  double seconds = 0.0;
};

struct FigureJob {
  FigureJob(std::string name, std::string script, std::vector<std::string> args, ContentHash key)
      : name(std::move(name)), script(std::move(script)), args(std::move(args)), key(key) {}
  std::string name;    ///< figures/<name>.png|pdf
  std::string script;  ///< in scripts/
  std::vector<std::string> args;
  ContentHash key;
  bool cached = false, drawn = false;
  double seconds = 0.0;
};

/// Each finds its output cached (checked, not just present) or computes it.
void runJob(RoadmapJob& job, StageContext& log);
void runJob(LabelJob& job, StageContext& log);
void runJob(SweepJob& job, const SceneEntry& scene, StageContext& log);
void runJob(CrowdJob& job, StageContext& log);
/// What a crowd study's manifest.json says of the study beside its inputs (name, title, scene,
/// command).
nlohmann::json crowdManifestFields(const CrowdJob& job);
/// `figures`: the run's figures folder (the key is stamped beside the files).
/// Draws the figures not cached in `figures` (checked by their stamps) from one Python start-up
/// (scripts/plot_batch.py, `workers` processes drawing at once), stamping each one drawn; a
/// failed figure is logged, not thrown.
void runFigureJobs(std::vector<FigureJob>& jobs, const std::filesystem::path& figures,
                   std::size_t workers, StageContext& log);

/// The first 16 hex digits of a key: the name part of a cached output.
std::string key16(const ContentHash& h);

/// The whole file, or `fallback` when it cannot be read.
std::string readFileOr(const std::filesystem::path& file, const std::string& fallback);
/// A stage folder's summary.json, null when it is missing or unreadable.
nlohmann::json readStageSummary(const std::filesystem::path& folder);

}  // namespace privmap::batch::run
