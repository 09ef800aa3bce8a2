#pragma once
// The runs of a study's replicates read back from their sweep folders: each replicate's
// runs.csv joined into one table (rows grouped by roadmap, the query replicates of a roadmap
// one after another) for the pooled summary, and the pooled runs.csv that keeps every row with
// its replicate's seeds as the first two columns.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "privmap/sweep/run_table.hpp"

namespace privmap::batch {

/// One replicate's sweep: its runs.csv and the seeds it was made with.
struct ReplicateRuns {
  std::filesystem::path runs_csv;
  std::uint64_t roadmap_seed = 0;  ///< the PRM* roadmap's seed
  std::uint64_t query_seed = 0;    ///< the queries' seed
};

/// The table of the replicates, in the given order, which must list each roadmap's query
/// replicates together (one cluster per distinct roadmap seed, in order of appearance).
/// `weights`: the sweep's, in its order; `regions`: the region names (the "seen:<name>"
/// columns). Throws InputError naming the file when a runs.csv cannot be read, lacks a column
/// or holds another weight list.
RunTable readReplicateRuns(const std::vector<ReplicateRuns>& replicates,
                           const std::vector<double>& weights,
                           const std::vector<std::string>& regions);

/// The replicates' runs.csv files as one: "roadmap_seed,query_seed," before the sweep's own
/// header, then every replicate's rows in order with its seeds in front.
std::string pooledRunsCsv(const std::vector<ReplicateRuns>& replicates);

}  // namespace privmap::batch
