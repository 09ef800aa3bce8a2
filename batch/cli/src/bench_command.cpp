#include <CLI/CLI.hpp>
#include <iostream>

#include "privmap/bench/bench.hpp"
#include "privmap/cli/commands.hpp"

namespace privmap::batch {

void addBenchCommand(CLI::App& app) {
  auto* bench = app.add_subcommand("bench", "Measure the real code paths; JSON report on stdout");
  auto name = std::make_shared<std::string>();
  auto options = std::make_shared<BenchOptions>();
  bench->add_option("name", *name, "Benchmark to run (default: all)")
      ->check(CLI::IsMember(benchmarkNames()));
  bench->add_flag("--quick", options->quick, "Short runs (smoke test)");
  bench->add_flag("--large", options->large, "bench scale: also 64,000 vertices");
  bench->add_option("--threads", options->threads, "Threads for the parallel measurements")
      ->capture_default_str()
      ->check(CLI::Range(1, 1024));
  bench->add_option("--vertices", options->vertices, "Roadmap sizes of the search benchmark")
      ->delimiter(',')
      ->check(CLI::Range(2, 10000000));
  bench->callback([name, options] { runBenchmarks(*name, *options, std::cout); });
}

}  // namespace privmap::batch
