#pragma once
// Uniform cost search (Dijkstra), and A* with a heuristic, on the roadmap with per-edge costs,
// for queries whose start and goal are joined to the roadmap by links.
//
// A sweep runs one search per (query, weight) pair on a fixed roadmap, with a fresh cost array
// per weight: ~10^5 searches on graphs of ~50k edges. So the search owns its scratch (node
// table and heap) and reuses it: a generation stamp resets the node table in O(1), and after
// the first searches nothing is allocated but the result's two vectors.
//
// The goal is a virtual vertex: settling a vertex v that has a goal link relaxes the virtual
// goal with dist(v) + link cost, and the search stops when the virtual goal is popped. Heap
// entries are ordered by (key, vertex), the key being the cost so far (plus the heuristic with
// A*), and a tentative cost is only replaced by a strictly smaller one, so equal inputs give
// equal paths.
//
// The cost type is a double, or a roadmap::CostPair compared lexicographically (search_cost.hpp);
// edge costs come from an array or, for costs computed on the fly, from a function of the edge.
// A search may also run to exhaustion from a set of sources (searchAll), leaving the cheapest
// cost to every vertex and the tree of paths back to the sources.

#include <concepts>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "privmap/roadmap/roadmap_graph.hpp"
#include "privmap/roadmap/search_cost.hpp"

namespace privmap::roadmap {

/// Where a query end meets the roadmap. As a start link: the search may enter the roadmap at
/// `vertex` having paid `cost`. As a goal link: it may leave at `vertex`, paying `cost` more to
/// reach the goal. For a query given as two roadmap vertices, pass {s, 0} and {g, 0}.
template <class Cost>
struct BasicSearchLink {
  std::uint32_t vertex = 0;
  Cost cost{};
};

/// The minimum-cost path of one search.
template <class Cost>
struct BasicPathResult {
  bool found = false;
  Cost cost{};  ///< total, including both links (meaningless unless found)
  std::uint32_t start_link = 0, goal_link = 0;  ///< indices into the given link spans
  std::vector<std::uint32_t> vertices;  ///< roadmap vertices from the start side to the goal side
  std::vector<std::uint32_t> edges;     ///< roadmap edge ids along it (vertices.size() - 1)
  std::size_t settled = 0;              ///< roadmap vertices popped (work done, for reports)
};

/// No heuristic: the search is Dijkstra's.
struct NoHeuristic {};

/// Dijkstra (or A*) with a lazy-deletion binary heap over one RoadmapGraph. One per thread;
/// reusable for any number of searches on the same graph, which must outlive it.
template <class Cost>
class BasicShortestPathSearch {
 public:
  using Link = BasicSearchLink<Cost>;
  using Result = BasicPathResult<Cost>;

  explicit BasicShortestPathSearch(const RoadmapGraph& graph);

  /// The cheapest path start link → roadmap edges → goal link.
  ///
  /// `edge_costs` holds one cost per edge id (size graph.edgeCount()), non-negative; +inf
  /// blocks an edge (as it does a link). Repeated links to one vertex are allowed: the cheapest
  /// counts, ties going to the lowest link index. A start and a goal link on the same vertex
  /// give a one-vertex, zero-edge path. No links or no connection: found = false.
  /// Throws std::invalid_argument if edge_costs has the wrong size or a link's vertex is out
  /// of range.
  Result search(std::span<const Cost> edge_costs, std::span<const Link> start,
                std::span<const Link> goal);

  /// The same with edge e costing edge_cost(e), computed when the search reaches the edge, and
  /// with A* when a heuristic is given: heuristic(v) bounds the cost from v to the goal from
  /// below and is consistent (h(u) ≤ cost(u, v) + h(v)); +inf marks a vertex that cannot reach
  /// the goal, which is then never entered. Throws std::invalid_argument for a link off the
  /// graph.
  template <class EdgeCost, class Heuristic = NoHeuristic>
  requires std::invocable<EdgeCost&, std::uint32_t> Result search(EdgeCost&& edge_cost,
                                                                  std::span<const Link> start,
                                                                  std::span<const Link> goal,
                                                                  Heuristic&& heuristic = {});

  /// Runs to exhaustion from `sources`: afterwards distance(v) is the cheapest cost from any
  /// source to v (+inf when unreached) and pathToSource(v) its path. Returns the vertices
  /// settled. The results hold until the next search. Throws as search() does.
  template <class EdgeCost>
  requires std::invocable<EdgeCost&, std::uint32_t> std::size_t searchAll(
      EdgeCost&& edge_cost, std::span<const Link> sources);

  Cost distance(std::uint32_t v) const noexcept;

  /// After searchAll: the cheapest path from v back to a source, as `vertices` (v first, the
  /// source's vertex last) and the edges between them; returns the source link's index.
  /// Precondition: distance(v) is finite.
  std::uint32_t pathToSource(std::uint32_t v, std::vector<std::uint32_t>& vertices,
                             std::vector<std::uint32_t>& edges) const;

  const RoadmapGraph& graph() const noexcept { return *graph_; }

 private:
  static constexpr std::uint32_t kNone = 0xffffffffu;

  struct Node {
    Cost dist{};               ///< tentative cost from the start (valid when seen == generation)
    std::uint32_t seen = 0;    ///< generation in which dist was set
    std::uint32_t done = 0;    ///< generation in which the vertex was settled
    std::uint32_t parent = 0;  ///< previous vertex, or kNone when entered by a start link
    std::uint32_t via = 0;     ///< edge id from parent, or the start link (goal link for the goal)
  };
  struct GoalMark {
    Cost cost{};              ///< cheapest goal link at this vertex
    std::uint32_t stamp = 0;  ///< generation in which this vertex has a goal link
    std::uint32_t link = 0;   ///< index of that link
  };
  struct HeapEntry {
    Cost key;  ///< cost so far, plus the heuristic with A*
    std::uint32_t vertex;
  };

  /// A min-heap on (key, vertex): the vertex breaks ties so the pop order is fixed. A function
  /// object, so the heap's comparisons inline.
  struct Later {
    bool operator()(const HeapEntry& x, const HeapEntry& y) const noexcept {
      return y.key < x.key || (!(x.key < y.key) && x.vertex > y.vertex);
    }
  };
  void beginGeneration();
  bool markGoalLinks(std::span<const Link> goal);
  template <class Heuristic>
  void relax(std::uint32_t v, const Cost& dist, std::uint32_t parent, std::uint32_t via,
             Heuristic& heuristic);
  template <class EdgeCost, class Heuristic>
  bool expand(EdgeCost& edge_cost, Heuristic& heuristic, std::size_t& settled);
  void tracePath(Result& result) const;

  const RoadmapGraph* graph_;
  std::vector<Node> nodes_;  ///< one per roadmap vertex, plus the virtual goal last
  std::vector<GoalMark> goals_;
  std::vector<HeapEntry> heap_;
  std::uint32_t generation_ = 0;
};

using SearchLink = BasicSearchLink<double>;
using PathResult = BasicPathResult<double>;
using ShortestPathSearch = BasicShortestPathSearch<double>;

}  // namespace privmap::roadmap

#include "privmap/roadmap/detail/graph_search_impl.hpp"
