#pragma once
// The settings every stage on labels shares (its queries), from keyword arguments, checked as
// the command line checks them.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "privmap/sweep/sweep_stage.hpp"

namespace privmap::python {

/// InputError for a query count or weights the stage cannot run ("queries: …", "--weights: …").
batch::SweepSettings sweepSettings(std::vector<double> weights, double queries, std::uint64_t seed,
                                   bool query_vertices, std::size_t threads, bool allow_large);

}  // namespace privmap::python
