#pragma once
// `privmap sweep`: the paper's experiment on cached labels. Loads a scene, its roadmap and
// the roadmap's labels (each checked against the others), draws and connects the queries once,
// answers them for every weight and writes the sweep folder whole (runs.csv, timings.csv,
// summary.json, manifest.json, paths.jsonl with save_paths).

#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include "privmap/batch/sweep.hpp"
#include "privmap/roadmap/content_hash.hpp"

namespace privmap::batch {

inline constexpr const char* kPaperWeights = "1,2,5,10,-2,-5,-10";

struct SweepOptions {
  std::filesystem::path scene, roadmap, labels, output;
  std::vector<double> weights{1, 2, 5, 10, -2, -5, -10};
  std::size_t queries = 100;
  std::uint64_t seed = 1;
  bool query_vertices = false;
  bool save_paths = false;
  std::size_t threads = 0;  ///< 0: all cores
  std::string command;      ///< the command line, for the manifest
};

struct SweepSummaryLine {
  std::size_t queries = 0, weights = 0, unattached = 0, solved = 0;
  double query_seconds = 0.0, search_seconds = 0.0;
  std::filesystem::path output;
  /// "sweep: 100 queries x 7 weights, 700/700 solved (0 queries unattached), queries 1.2 s
  ///  (connected and labelled once), searches 0.3 s -> DIR"
  std::string line() const;
};

/// The "inputs_hash" a sweep folder records: the scene file's bytes, the roadmap and label
/// checksums and every setting that changes runs.csv or summary.json (not the thread count).
ContentHash sweepInputsHash(const ContentHash& scene_file, const ContentHash& roadmap_checksum,
                            const ContentHash& labels_checksum, const SweepOptions& options);

/// Runs the sweep and writes the folder (InputError for mismatched inputs, bad weights, or an
/// output folder holding other results). Prints the summary line and, per weight, one table
/// row to `out`.
SweepSummaryLine sweepCommand(const SweepOptions& options, std::ostream& out);

}  // namespace privmap::batch
