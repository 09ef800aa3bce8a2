#include "query_table.hpp"

#include <pybind11/numpy.h>

namespace py = pybind11;

namespace privmap::python {

py::dict queryTable(const std::vector<batch::SweepQuery>& queries, std::size_t dimension) {
  const std::size_t n = queries.size();
  py::array_t<double> start({n, dimension}), goal({n, dimension});
  py::array_t<bool> start_in_view(n), goal_in_view(n), attached(n);
  auto s = start.mutable_unchecked<2>();
  auto g = goal.mutable_unchecked<2>();
  auto sv = start_in_view.mutable_unchecked<1>();
  auto gv = goal_in_view.mutable_unchecked<1>();
  auto a = attached.mutable_unchecked<1>();
  for (std::size_t q = 0; q < n; ++q) {
    const batch::SweepQuery& query = queries[q];
    for (std::size_t j = 0; j < dimension; ++j) {
      s(q, j) = query.start.q[j];
      g(q, j) = query.goal.q[j];
    }
    sv(q) = query.start.in_view;
    gv(q) = query.goal.in_view;
    a(q) = !query.start.connections.empty() && !query.goal.connections.empty();
  }
  py::dict table;
  table["start"] = start;
  table["goal"] = goal;
  table["start_in_view"] = start_in_view;
  table["goal_in_view"] = goal_in_view;
  table["attached"] = attached;
  return table;
}

}  // namespace privmap::python
