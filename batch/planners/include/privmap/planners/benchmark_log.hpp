#pragma once
// A reader of the log files ompl::tools::Benchmark writes (saveResultsToStream), following the
// format OMPL's ompl_benchmark_statistics.py reads into its database:
//
//   OMPL version <v>                        (optional; <v> may be empty, as Debian's 1.5.2 writes)
//   Experiment <name>                       (the name is the last token)
//   <n> experiment properties               (optional) then n lines "<name> <TYPE> = <value>"
//   Running on <host>
//   Starting at <date>
//   <<<| … |>>>                             the setup (required), then the CPU (optional)
//   <seed> is the random seed
//   <t> seconds per run
//   <m> MB per run
//   <r> runs per planner                    (optional)
//   <t> seconds spent to collect the data
//   <n> enum type(s)                        (optional) then n lines "name|value0|value1…"
//   <p> planners
//   per planner: its name line; "<n> common properties" and n lines "<name> = <value>";
//     "<n> properties for each run" and n lines "<name words> <TYPE>"; "<r> runs" and r lines
//     of values, each followed by "; " (empty when a run lacks the property); optionally
//     "<n> progress properties for each run", n names, "<r> runs" and r lines; then ".".

#include <cstddef>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace privmap::batch {

struct BenchmarkLogPlanner {
  std::string name;                            ///< e.g. "geometric_RRTstar"
  std::map<std::string, std::string> common;   ///< "<name> <TYPE>" → value
  std::vector<std::string> properties;         ///< "<name> <TYPE>", as the file lists them
  std::vector<std::vector<std::string>> runs;  ///< per run, one value per property ("" missing)
  std::vector<std::string> progress_properties;
  std::vector<std::string> progress_runs;  ///< per run, the progress line as written

  /// The run's value of a property; "" when the run or the property is missing.
  std::string value(std::size_t run, std::string_view property) const;
};

struct BenchmarkLog {
  std::string version;  ///< "OMPL 1.5.2", "OMPL" without a number, "" without the line
  std::string experiment;
  std::map<std::string, std::string> experiment_properties;  ///< "<name> <TYPE>" → value
  std::string host, date, setup, cpu, seed;
  double time_limit = 0.0, memory_limit = 0.0, total_time = 0.0;
  long long run_count = -1;        ///< -1 when the line is missing
  std::vector<std::string> enums;  ///< the enum lines as written
  std::vector<BenchmarkLogPlanner> planners;
};

/// Parses a whole log. Throws InputError "<label>: line <n>: expected …" where the text leaves
/// the format.
BenchmarkLog parseBenchmarkLog(std::string_view text, const std::string& label);

}  // namespace privmap::batch
