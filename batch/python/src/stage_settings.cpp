#include "stage_settings.hpp"

#include "bindings.hpp"

namespace privmap::python {

batch::SweepSettings sweepSettings(std::vector<double> weights, double queries, std::uint64_t seed,
                                   bool query_vertices, std::size_t threads, bool allow_large) {
  // Checked as a number first, so that -5 and 1e12 get the same words as on the command line.
  require(batch::checkQueryCount(queries, allow_large), "queries", kPythonLiftHint);
  batch::SweepSettings settings;
  settings.weights = std::move(weights);
  settings.queries = static_cast<std::size_t>(queries);
  settings.seed = seed;
  settings.query_vertices = query_vertices;
  settings.threads = threads;
  settings.allow_large = allow_large;
  batch::requireValidSweepSettings(settings, kPythonLiftHint);
  return settings;
}

}  // namespace privmap::python
