#pragma once
// Uniform cost search (Dijkstra) on the roadmap with per-edge costs, for queries whose start
// and goal are joined to the roadmap by links.
//
// A sweep runs one search per (query, weight) pair on a fixed roadmap, with a fresh cost array
// per weight: ~10^5 searches on graphs of ~50k edges. So the search owns its scratch (node
// table and heap) and reuses it: a generation stamp resets the node table in O(1), and after
// the first searches nothing is allocated but the result's two vectors.
//
// The goal is a virtual vertex: settling a vertex v that has a goal link relaxes the virtual
// goal with dist(v) + link cost, and the search stops when the virtual goal is popped. Heap
// entries are ordered by (cost, vertex), and a tentative cost is only replaced by a strictly
// smaller one, so equal inputs give equal paths.

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "privmap/roadmap/roadmap_graph.hpp"

namespace privmap::roadmap {

/// Where a query end meets the roadmap. As a start link: the search may enter the roadmap at
/// `vertex` having paid `cost`. As a goal link: it may leave at `vertex`, paying `cost` more to
/// reach the goal. For a query given as two roadmap vertices, pass {s, 0} and {g, 0}.
struct SearchLink {
  std::uint32_t vertex = 0;
  double cost = 0.0;
};

/// The minimum-cost path of one search.
struct PathResult {
  bool found = false;
  double cost = 0.0;  ///< total, including both links (meaningless unless found)
  std::uint32_t start_link = 0, goal_link = 0;  ///< indices into the given link spans
  std::vector<std::uint32_t> vertices;  ///< roadmap vertices from the start side to the goal side
  std::vector<std::uint32_t> edges;     ///< roadmap edge ids along it (vertices.size() - 1)
  std::size_t settled = 0;              ///< roadmap vertices popped (work done, for reports)
};

/// Dijkstra with a lazy-deletion binary heap over one RoadmapGraph. One per thread; reusable
/// for any number of searches on the same graph, which must outlive it.
class ShortestPathSearch {
 public:
  explicit ShortestPathSearch(const RoadmapGraph& graph);

  /// The cheapest path start link → roadmap edges → goal link.
  ///
  /// `edge_costs` holds one cost per edge id (size graph.edgeCount()), non-negative; +inf
  /// blocks an edge (as it does a link). Repeated links to one vertex are allowed: the cheapest
  /// counts, ties going to the lowest link index. A start and a goal link on the same vertex
  /// give a one-vertex, zero-edge path. No links or no connection: found = false.
  /// Throws std::invalid_argument if edge_costs has the wrong size or a link's vertex is out
  /// of range.
  PathResult search(std::span<const double> edge_costs, std::span<const SearchLink> start,
                    std::span<const SearchLink> goal);

  const RoadmapGraph& graph() const noexcept { return *graph_; }

 private:
  static constexpr std::uint32_t kNone = 0xffffffffu;

  struct Node {
    double dist = 0.0;         ///< tentative cost from the start (valid when seen == generation)
    std::uint32_t seen = 0;    ///< generation in which dist was set
    std::uint32_t done = 0;    ///< generation in which the vertex was settled
    std::uint32_t parent = 0;  ///< previous vertex, or kNone when entered by a start link
    std::uint32_t via = 0;     ///< edge id from parent, or the start link (goal link for the goal)
  };
  struct GoalMark {
    double cost = 0.0;        ///< cheapest goal link at this vertex
    std::uint32_t stamp = 0;  ///< generation in which this vertex has a goal link
    std::uint32_t link = 0;   ///< index of that link
  };
  struct HeapEntry {
    double dist;
    std::uint32_t vertex;
  };

  void beginGeneration();

  const RoadmapGraph* graph_;
  std::vector<Node> nodes_;  ///< one per roadmap vertex, plus the virtual goal last
  std::vector<GoalMark> goals_;
  std::vector<HeapEntry> heap_;
  std::uint32_t generation_ = 0;
};

}  // namespace privmap::roadmap
