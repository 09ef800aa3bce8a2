#pragma once
// A crowd study in shards: each shard runs every size of some of the study's seeds (so each
// seed's crowd still grows from its smaller sizes, bit for bit as in the whole study) and
// keeps its instances exactly (every double by its bits) in a shard folder:
//   cache/crowd-shards/<study>_<key16>/shard-<j+1>-of-<n>/
//     manifest.json   {"format": "privmap-crowd-shard", "inputs_hash", "study",
//                      "study_inputs_hash", "shard", "shards", "seeds", "sizes", …}
//     instances.json  per instance its size, seed, statistics and runs
//     labels/…        the instances' label files, as the study folder names them
// The merge reads the study's shards, refuses any that belongs to another study or other
// inputs, to another sharding, or that lacks an instance, and writes the study folder that
// `privmap run` writes (writeCrowdStudyFolder): the same runs.csv, summary.json and labels.

#include <cstddef>
#include <filesystem>

#include "privmap/experiment/run_stage.hpp"

namespace privmap::workflow {

/// The folder of shard `shard` (0-based) of `shards` of the crowd study in `in`.
std::filesystem::path crowdShardFolder(const batch::CrowdStageInputs& in, std::size_t shard,
                                       std::size_t shards);

/// Runs the shard's seeds (every size) and writes its folder; cached when the folder holds
/// this shard already.
batch::RunStageOutput runCrowdShard(const batch::CrowdStageInputs& in, std::size_t shard,
                                    std::size_t shards);

/// Writes the study folder from its `shards` shards; cached when the folder is there already.
/// InputError "<shard file>: <field>: …" for a shard of another study, of other inputs or of
/// another sharding, or one that is missing or incomplete.
batch::RunStageOutput mergeCrowdShards(const batch::CrowdStageInputs& in, std::size_t shards);

}  // namespace privmap::workflow
