#pragma once
// A weight study in shards by query: each shard draws the study's queries (every query's ends,
// which fix the draws of the later ones), connects and labels only its range's, and answers
// them at every weight, keeping the records exactly (every double by its bits):
//   cache/sweep-shards/<study>_<key16>/shard-<j+1>-of-<n>/
//     manifest.json  {"format": "privmap-sweep-shard", "inputs_hash", "study",
//                     "sweep_inputs_hash", "shard", "shards", "first_query", "queries", …}
//     records.json   per query its records at every weight, its agnostic record and ends in view
// The merge reads the study's shards, refuses any of another study, of other inputs or of
// another sharding, and writes the sweep folder `privmap run` writes (writeSweepFolder): the
// same runs.csv and summary.json. Sweeps that save their paths are not sharded.

#include <cstddef>
#include <filesystem>

#include "privmap/experiment/run_stage.hpp"

namespace privmap::workflow {

/// The folder of shard `shard` (0-based) of `shards` of the sweep in `in`.
std::filesystem::path sweepShardFolder(const batch::SweepStageInputs& in, std::size_t shard,
                                       std::size_t shards);

/// Answers the shard's queries and writes its folder; cached when the folder holds this shard.
batch::RunStageOutput runSweepShard(const batch::SweepStageInputs& in, std::size_t shard,
                                    std::size_t shards);

/// Writes the sweep folder from its `shards` shards; cached when the folder is there already.
/// InputError "<shard file>: <field>: …" for a shard of another study, of other inputs or of
/// another sharding, or one that is missing.
batch::RunStageOutput mergeSweepShards(const batch::SweepStageInputs& in, std::size_t shards);

}  // namespace privmap::workflow
