#pragma once
// `privmap sweep`: the paper's experiment on cached labels. Loads a scene, its roadmap and
// the roadmap's labels, runs the sweep stage (runSweepStage) and writes the sweep folder whole
// (writeSweepFolder), then prints a summary line and a table row per weight.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>

#include "privmap/experiment/sweep_folder.hpp"

namespace privmap::batch {

struct SweepSummaryLine {
  SweepRun run;
  std::filesystem::path output;
  /// "sweep: " + describeSweep(run) + " -> DIR"
  std::string line() const;
};

/// The table `privmap sweep` prints: one row per weight of a summary.json.
void printWeightTable(const nlohmann::json& summary, std::ostream& out);

/// Runs the sweep and writes the folder (InputError for mismatched inputs, bad weights, or an
/// output folder holding other results). Prints the summary line and, per weight, one table
/// row to `out`.
SweepSummaryLine sweepCommand(const SweepOptions& options, std::ostream& out);

}  // namespace privmap::batch
