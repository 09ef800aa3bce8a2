#include "privmap/roadmap/graph_search.hpp"

#include <stdexcept>
#include <string>

namespace privmap::roadmap {

namespace detail {

void checkEdgeCostCount(const RoadmapGraph& graph, std::size_t costs) {
  if (costs != graph.edgeCount())
    throw std::invalid_argument("edge costs: " + std::to_string(costs) + " values for " +
                                std::to_string(graph.edgeCount()) + " edges");
}

void checkLinkVertex(const RoadmapGraph& graph, std::uint32_t vertex) {
  const std::size_t n = graph.vertexCount();
  if (vertex >= n)
    throw std::invalid_argument("search link: vertex " + std::to_string(vertex) +
                                " is out of range (" + std::to_string(n) + " vertices)");
}

}  // namespace detail

// The searches the sweep (double) and the trade-off fronts (CostPair) run on cost arrays.
template class BasicShortestPathSearch<double>;
template class BasicShortestPathSearch<CostPair>;

}  // namespace privmap::roadmap
