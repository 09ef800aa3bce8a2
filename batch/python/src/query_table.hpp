#pragma once
// A stage's queries as columns: what draw_queries returns and Sweep.queries holds.

#include <pybind11/pybind11.h>

#include <cstddef>
#include <vector>

#include "privmap/sweep/sweep_queries.hpp"

namespace privmap::python {

/// {"start": Q x d, "goal": Q x d, "start_in_view", "goal_in_view", "attached"} (computed).
pybind11::dict queryTable(const std::vector<batch::SweepQuery>& queries, std::size_t dimension);

}  // namespace privmap::python
