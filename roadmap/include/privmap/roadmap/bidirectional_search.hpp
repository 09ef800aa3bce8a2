#pragma once
// Bidirectional A* on the roadmap, for the searches of a sweep: one cheapest path per
// (query, weight) pair on per-edge costs, with start and goal links as ShortestPathSearch has.
//
// Why: a PRM* roadmap of a 7- or 8-joint arm is a high-dimensional graph whose balls grow like
// r^d, so two searches that meet halfway settle a small fraction of what one search from the
// start settles before it pops the goal. A straight-line bound steers both: when every edge and
// link is a straight joint-space motion and costs at least scale · its length (the privacy
// costs do with scale = 1/|w|: w·V + U/w and V/|w| + |w|·U are both ≥ L/|w|), then
// h(v) = scale · |q_v − q_goal| never overestimates the cost still to pay from v and is
// consistent, by the triangle inequality edge by edge; likewise towards the start.
//
// The two searches share one potential, π(v) = (h_goal(v) − h_start(v)) / 2: the forward
// search keys a vertex by g_f + π, the backward one by g_b − π, and both see the same
// non-negative reduced edge costs c − π(u) + π(v), which is what lets them stop as soon as the
// sum of their two smallest keys reaches the cheapest path met so far, μ (the average
// potential of Ikeda et al.; π ≡ 0 without a bound: bidirectional Dijkstra). The bounds are
// shrunk by a relative 1e-9 so that the few ulps by which computed costs may fall short of the
// real bound never make a reduced cost negative.
//
// The cost returned is recomputed along the path as Dijkstra's search sums it (start link,
// then the edges in order, then the goal link), so a path both find has a bit-identical cost.
// Paths differ from Dijkstra's only between paths of equal cost (to rounding): ties go to the
// forward side and to the first candidate met, deterministically.

#include <cstdint>
#include <span>
#include <vector>

#include "privmap/roadmap/graph_search.hpp"
#include "privmap/roadmap/roadmap_graph.hpp"

namespace privmap::roadmap {

/// The straight-line bound of a query: cost ≥ scale · length on every edge and link, between
/// the configurations the start and goal links come from (graph.dimension() values each).
struct StraightLineBound {
  std::span<const double> start, goal;
  double scale = 0.0;
};

/// One per thread; reusable for any number of searches on the same graph, which must outlive
/// it. Allocates nothing once warm but the result's two vectors.
class BidirectionalSearch {
 public:
  explicit BidirectionalSearch(const RoadmapGraph& graph);

  /// The cheapest path start link → roadmap edges → goal link, as ShortestPathSearch::search
  /// gives it (same contract on costs and links; `settled` counts both sides), steered by
  /// `bound` when given. Throws std::invalid_argument if edge_costs has the wrong size, a
  /// link's vertex is out of range or a bound's configuration has the wrong dimension.
  PathResult search(std::span<const double> edge_costs, std::span<const SearchLink> start,
                    std::span<const SearchLink> goal, const StraightLineBound* bound = nullptr);

  const RoadmapGraph& graph() const noexcept { return *graph_; }

 private:
  static constexpr std::uint32_t kNone = 0xffffffffu;

  struct Node {
    double dist = 0.0;         ///< tentative cost from this side's links
    std::uint32_t seen = 0;    ///< generation in which dist was set
    std::uint32_t done = 0;    ///< generation in which the vertex was settled
    std::uint32_t parent = 0;  ///< previous vertex, or kNone when entered by a link
    std::uint32_t via = 0;     ///< edge id from parent, or the link's index
  };
  struct HeapEntry {
    double key;
    std::uint32_t vertex;
  };
  /// One direction: its node table and lazy-deletion heap.
  struct Side {
    std::vector<Node> nodes;
    std::vector<HeapEntry> heap;
    double sign = 1.0;  ///< the key is dist + sign · π
  };
  /// Where the cheapest path met so far crosses from one side to the other: the vertices
  /// `forward` (settled or seen forward) and `backward` (seen backward), joined by `edge`, or
  /// the same vertex with edge kNone.
  struct Meeting {
    double cost;
    std::uint32_t forward = kNone, backward = kNone, edge = kNone;
  };

  void beginGeneration(const StraightLineBound* bound);
  double potential(std::uint32_t v);
  bool seen(const Side& side, std::uint32_t v) const noexcept;
  void relax(Side& side, std::uint32_t v, double dist, std::uint32_t parent, std::uint32_t via);
  double topKey(Side& side);
  void settleNext(Side& side, Side& other, bool forward, std::span<const double> edge_costs,
                  Meeting& best, std::size_t& settled);
  void offer(Meeting& best, double cost, std::uint32_t forward, std::uint32_t backward,
             std::uint32_t edge) const noexcept;
  std::uint32_t followParents(const Side& side, std::uint32_t v, PathResult& result) const;
  void tracePath(const Meeting& best, std::span<const double> edge_costs,
                 std::span<const SearchLink> start, std::span<const SearchLink> goal,
                 PathResult& result) const;

  const RoadmapGraph* graph_;
  Side forward_, backward_;
  std::vector<double> potentials_;
  std::vector<std::uint32_t> potential_stamp_;
  const StraightLineBound* bound_ = nullptr;
  double bound_scale_ = 0.0;
  std::uint32_t generation_ = 0;
};

}  // namespace privmap::roadmap
