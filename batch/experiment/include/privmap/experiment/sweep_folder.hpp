#pragma once
// A sweep written as a folder (columns and fields documented in the README): runs.csv,
// timings.csv, summary.json, paths.jsonl (with save_paths) and manifest.json, which records
// the hash of everything the results are computed from ("inputs_hash"), the inputs' own
// hashes, the settings, the build and the machine. `privmap sweep` and `privmap run` write
// their sweeps this way.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "privmap/experiment/stage_inputs.hpp"
#include "privmap/foundation/content_hash.hpp"
#include "privmap/foundation/output_folder.hpp"
#include "privmap/sweep/sweep_stage.hpp"

namespace privmap::batch {

/// A sweep of files: the stage's settings, the files it reads and the folder it writes.
struct SweepOptions : SweepSettings, StageFiles {};

/// The "inputs_hash" a sweep folder records: the scene file's bytes, the roadmap and label
/// checksums and every setting that changes runs.csv or summary.json (not the thread count).
ContentHash sweepInputsHash(const ContentHash& scene_file, const ContentHash& roadmap_checksum,
                            const ContentHash& labels_checksum, const SweepOptions& options);

/// The summary.json of the run (also what the report reads).
nlohmann::json sweepFolderSummary(const SweepRun& run, const LabelFile& labels,
                                  const stats::BootstrapSettings& intervals = {});

/// Writes every file of the folder into `folder` (commit() is the caller's) from the run, its
/// options and its inputs (in.inputs: sweepInputsHash); returns the summary.json it wrote.
nlohmann::json writeSweepFolder(OutputFolder& folder, const SweepRun& run,
                                const SweepOptions& options, const StageFolderInputs& in);

}  // namespace privmap::batch
