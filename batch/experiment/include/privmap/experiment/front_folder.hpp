#pragma once
// The trade-off fronts of a study written as a folder (files documented in docs/fronts.md):
// fronts.csv, hull_paths.jsonl, curves.csv, timings.csv, summary.json, budgets.csv (with the
// full front), paths.jsonl (with save_paths) and manifest.json, which records the hash of
// everything the results are computed from ("inputs_hash"), the inputs' own hashes, the
// settings, the build and the machine. `privmap front` and `privmap run` write fronts this way;
// `privmap sweep --from-front` reads one back.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "privmap/experiment/stage_inputs.hpp"
#include "privmap/foundation/content_hash.hpp"
#include "privmap/foundation/output_folder.hpp"
#include "privmap/fronts/front_stage.hpp"

namespace privmap::batch {

/// A front stage of files: its settings, the files it reads and the folder it writes.
struct FrontOptions : FrontSettings, StageFiles {};

/// The "inputs_hash" a front folder records: the scene file's bytes, the roadmap and label
/// checksums and every setting that changes its files (not the thread count).
ContentHash frontInputsHash(const ContentHash& scene_file, const ContentHash& roadmap_checksum,
                            const ContentHash& labels_checksum, const FrontOptions& options);

/// Writes every file of the folder into `folder` (commit() is the caller's) from the run, its
/// options and its inputs (in.inputs: frontInputsHash); returns the summary.json it wrote.
nlohmann::json writeFrontFolder(OutputFolder& folder, const FrontRun& run,
                                const FrontOptions& options, const StageFolderInputs& in);

/// What `privmap sweep --from-front` needs of a front folder: the queries it answered, the
/// checksums of the roadmap and labels it was computed on, its hull paths.
struct FrontFolderRecord {
  std::filesystem::path folder;
  std::size_t queries = 0;
  std::uint64_t seed = 0;
  bool query_vertices = false;
  std::string roadmap_checksum, labels_checksum, inputs_hash;
  std::string hull_paths;  ///< hull_paths.jsonl's text
};

/// Reads DIR/manifest.json and DIR/hull_paths.jsonl; InputError naming the file and the field
/// for a folder that is no front folder or a manifest without what is needed.
FrontFolderRecord readFrontFolder(const std::filesystem::path& folder);

}  // namespace privmap::batch
