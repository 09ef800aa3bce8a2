#pragma once
// `privmap bench [NAME] [--quick]`: measured speeds of the real code paths, as one JSON report.
//
// Absolute speeds drift on shared machines; each benchmark also reports ratios measured in
// the same run (2 threads against 1), which are what to compare across machines.

#include <ostream>
#include <string>
#include <vector>

namespace privmap::batch {

struct BenchOptions {
  bool quick = false;       ///< shorter runs, for tests and smoke checks
  std::size_t threads = 2;  ///< the parallel measurement's thread count
  bool large = false;       ///< `bench scale`: also 64,000 vertices
  /// Roadmap sizes, for the benchmarks that take them (search); empty: their defaults.
  std::vector<std::size_t> vertices;
};

/// Names of the benchmarks, in the order `privmap bench` runs them.
std::vector<std::string> benchmarkNames();

/// Runs the named benchmark (or all for "") and writes one JSON object to `out`.
/// Throws std::invalid_argument for an unknown name.
void runBenchmarks(const std::string& name, const BenchOptions& options, std::ostream& out);

}  // namespace privmap::batch
