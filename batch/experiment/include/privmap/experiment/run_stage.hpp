#pragma once
// The stages of `privmap run` one at a time, for workflow engines: batch/workflow runs each as
// a Snakemake job, on this machine or on any node that shares the run folder. The stages and
// their ids are known from the experiment and its scenes before anything runs:
//   roadmap-<scene>_<group>_<key16>          one per distinct roadmap (privmap run's own key)
//   labels-<scene>_<group>_<model>_<key16>   one per distinct labelling (its roadmap's key, the
//                                            scene's visibility hash, the resolution)
//   sweep-<study>_<key16>, crowd-<study>_<key16>   one per weight or crowd study (the
//                                            experiment file, the scene file, the stage it reads)
// An id changes whenever what its stage computes may change, so a workflow engine that keeps
// finished stages by id never keeps a stale one.
//
// A stage computes exactly the output `privmap run` computes for it, with the same code, into
// the run folder's cache/ (atomically: a file or folder appears whole or not at all); it reads
// the outputs of the stages it needs from the cache and refuses to run without them. `privmap
// run` over the finished cache then finds every stage cached and writes the report, so the
// results are the same bytes whichever way the stages ran. Trade-off fronts, planner studies,
// figures and pictures are not stages here: that final run computes them.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <nlohmann/json_fwd.hpp>
#include <ostream>
#include <string>
#include <vector>

#include "privmap/crowds/crowd_study.hpp"
#include "privmap/experiment/experiment.hpp"
#include "privmap/experiment/run_command.hpp"
#include "privmap/experiment/sweep_folder.hpp"
#include "privmap/foundation/content_hash.hpp"

namespace privmap::batch {

enum class RunStageKind { roadmap, labels, sweep, crowd };

/// "roadmap", "labels", "sweep", "crowd".
const char* runStageKindName(RunStageKind kind);

struct RunStage {
  std::string id;
  RunStageKind kind = RunStageKind::roadmap;
  std::vector<std::string> needs;          ///< ids of the stages whose outputs it reads
  std::string study;                       ///< sweep and crowd stages: the study's name
  std::vector<std::uint64_t> crowd_seeds;  ///< crowd stages: the study's seeds, in order
  std::size_t crowd_sizes = 0;             ///< crowd stages: how many sizes each seed runs
  std::size_t queries = 0;                 ///< sweep stages: the study's queries
};

struct RunPlan {
  std::string experiment_name;
  std::vector<RunStage> stages;  ///< each after the stages it needs
};

/// Loads the experiment and its scenes and lists its stages. InputError as `privmap run`'s
/// for an experiment or scene that does not load.
RunPlan planRun(const std::filesystem::path& experiment);

/// Claims `options.output` (out/<name> when empty) for the experiment as `privmap run` does:
/// refuses a folder of another experiment or one that a live run holds, removes what a killed
/// run left half-written, writes the marker and the cache folders; then lets go of it. Returns
/// the folder. Call it once before a workflow's stages run (never while they run).
std::filesystem::path prepareRunFolder(const RunOptions& options);

/// The name of the experiment a run folder was claimed for (its marker or run.json); empty
/// when it was claimed for none.
std::string runFolderExperiment(const std::filesystem::path& folder);

/// What a crowd stage hands to its runner: the study's inputs, as `privmap run` holds them.
struct CrowdStageInputs {
  const scenes::LoadedScene& environment;
  const ContentHash& environment_file;  ///< the hash of the scene file's bytes
  const std::string& group;
  const roadmap::Roadmap& roadmap;
  const CrowdStudySettings& settings;
  const ContentHash& key;               ///< the study folder's inputs_hash
  const std::filesystem::path& root;    ///< the run folder
  const std::filesystem::path& folder;  ///< where privmap run keeps the study (cache/crowds/…)
  const nlohmann::json& manifest;       ///< the study's fields of manifest.json
  const std::function<void(const std::string&)>& log;  ///< one line at a time
  const Progress& progress;                            ///< cancellation
};

/// What a sweep stage hands to its runner: the sweep's inputs and options, as `privmap run`
/// holds them (options.output: where privmap run keeps the sweep folder, cache/sweeps/…).
struct SweepStageInputs {
  const StageFolderInputs& inputs;  ///< scene, roadmap, labels, scene file hash, the folder's key
  const SweepOptions& options;
  const SweepInputNames& names;
  const std::filesystem::path& root;  ///< the run folder
  const std::string& study;
  const std::function<void(const std::string&)>& log;  ///< one line at a time
  const Progress& progress;                            ///< cancellation
};

/// What a stage wrote: the file or folder and whether it found it already there.
struct RunStageOutput {
  std::filesystem::path path;  ///< the output, in the run folder
  ContentHash key;             ///< what it is named or stamped by
  bool cached = false;
};

/// Runs crowd or sweep stages their own way (the workflow's shards and merges); an empty one
/// runs the stage as `privmap run` does.
struct RunStageRunners {
  std::function<RunStageOutput(const CrowdStageInputs&)> crowd;
  std::function<RunStageOutput(const SweepStageInputs&)> sweep;
};

/// Runs the stage `id` of the experiment's plan into `options.output` (claimed for this
/// experiment by prepareRunFolder; InputError otherwise, and for an id not in the plan or a
/// needed stage whose output is not in the cache). A crowd or sweep stage runs its whole study,
/// as `privmap run` does, unless `runners` has one for it. Holds no lock on the run folder, so
/// stages run concurrently (each writes only its own output); Cancelled when
/// options.cancelled says so.
RunStageOutput runStage(const RunOptions& options, const std::string& id, std::ostream& log,
                        const RunStageRunners& runners = {});

}  // namespace privmap::batch
