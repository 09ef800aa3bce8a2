#include "privmap/roadmap/bidirectional_search.hpp"

#include <algorithm>
#include <cassert>
#include <limits>
#include <stdexcept>
#include <string>

#include "privmap/roadmap/state_space.hpp"

namespace privmap::roadmap {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
/// The bounds' relative shrink: rounding (a few ulps) never makes a reduced cost negative.
constexpr double kBoundSlack = 1e-9;

}  // namespace

BidirectionalSearch::BidirectionalSearch(const RoadmapGraph& graph)
    : graph_(&graph), potentials_(graph.vertexCount()), potential_stamp_(graph.vertexCount()) {
  forward_.nodes.resize(graph.vertexCount());
  backward_.nodes.resize(graph.vertexCount());
  backward_.sign = -1.0;
}

void BidirectionalSearch::beginGeneration(const StraightLineBound* bound) {
  if (++generation_ == 0) {
    // After 2^32 - 1 searches the stamps would alias an old search: clear them once.
    for (Side* side : {&forward_, &backward_})
      for (Node& node : side->nodes) node.seen = node.done = 0;
    std::fill(potential_stamp_.begin(), potential_stamp_.end(), 0u);
    generation_ = 1;
  }
  forward_.heap.clear();
  backward_.heap.clear();
  bound_ = bound;
  bound_scale_ = bound ? bound->scale * (1.0 - kBoundSlack) / 2.0 : 0.0;
}

double BidirectionalSearch::potential(std::uint32_t v) {
  if (!bound_) return 0.0;
  if (potential_stamp_[v] != generation_) {
    const std::span<const double> q = graph_->state(v);
    potentials_[v] =
        bound_scale_ * (euclideanDistance(q, bound_->goal) - euclideanDistance(q, bound_->start));
    potential_stamp_[v] = generation_;
  }
  return potentials_[v];
}

bool BidirectionalSearch::seen(const Side& side, std::uint32_t v) const noexcept {
  return side.nodes[v].seen == generation_;
}

namespace {

/// A min-heap on (key, vertex), as ShortestPathSearch's: the vertex breaks ties.
template <class Entry>
struct Later {
  bool operator()(const Entry& x, const Entry& y) const noexcept {
    return y.key < x.key || (!(x.key < y.key) && x.vertex > y.vertex);
  }
};

}  // namespace

/// Strict improvement only, as ShortestPathSearch's: of equal candidates the first stays.
void BidirectionalSearch::relax(Side& side, std::uint32_t v, double dist, std::uint32_t parent,
                                std::uint32_t via) {
  Node& node = side.nodes[v];
  if (!(dist < (node.seen == generation_ ? node.dist : kInfinity))) return;
  node.dist = dist;
  node.seen = generation_;
  node.parent = parent;
  node.via = via;
  side.heap.push_back({dist + side.sign * potential(v), v});
  std::push_heap(side.heap.begin(), side.heap.end(), Later<HeapEntry>{});
}

/// The smallest key of the side's unsettled vertices (+inf when none), dropping stale entries.
double BidirectionalSearch::topKey(Side& side) {
  while (!side.heap.empty() && side.nodes[side.heap.front().vertex].done == generation_) {
    std::pop_heap(side.heap.begin(), side.heap.end(), Later<HeapEntry>{});
    side.heap.pop_back();
  }
  return side.heap.empty() ? kInfinity : side.heap.front().key;
}

void BidirectionalSearch::offer(Meeting& best, double cost, std::uint32_t forward,
                                std::uint32_t backward, std::uint32_t edge) const noexcept {
  if (cost < best.cost) best = {cost, forward, backward, edge};
}

/// Settles the side's next vertex and relaxes its edges; every edge into a vertex the other
/// side has reached offers a path through it.
void BidirectionalSearch::settleNext(Side& side, Side& other, bool forward,
                                     std::span<const double> edge_costs, Meeting& best,
                                     std::size_t& settled) {
  std::pop_heap(side.heap.begin(), side.heap.end(), Later<HeapEntry>{});
  const std::uint32_t u = side.heap.back().vertex;
  side.heap.pop_back();
  side.nodes[u].done = generation_;
  ++settled;
  const double d = side.nodes[u].dist;
  const std::span<const std::uint32_t> targets = graph_->neighbors(u);
  const std::span<const std::uint32_t> edges = graph_->neighborEdges(u);
  for (std::size_t i = 0; i < targets.size(); ++i) {
    const std::uint32_t x = targets[i], e = edges[i];
    const double through = d + edge_costs[e];
    assert(!(edge_costs[e] < 0.0));
    relax(side, x, through, u, e);
    if (seen(other, x)) {
      const double cost = through + other.nodes[x].dist;
      forward ? offer(best, cost, u, x, e) : offer(best, cost, x, u, e);
    }
  }
}

PathResult BidirectionalSearch::search(std::span<const double> edge_costs,
                                       std::span<const SearchLink> start,
                                       std::span<const SearchLink> goal,
                                       const StraightLineBound* bound) {
  detail::checkEdgeCostCount(*graph_, edge_costs.size());
  detail::checkLinks(*graph_, start);
  detail::checkLinks(*graph_, goal);
  if (bound &&
      (bound->start.size() != graph_->dimension() || bound->goal.size() != graph_->dimension()))
    throw std::invalid_argument("search bound: the start and goal configurations need " +
                                std::to_string(graph_->dimension()) + " values each");
  beginGeneration(bound);
  for (std::size_t i = 0; i < start.size(); ++i)
    relax(forward_, start[i].vertex, start[i].cost, kNone, static_cast<std::uint32_t>(i));
  for (std::size_t i = 0; i < goal.size(); ++i)
    relax(backward_, goal[i].vertex, goal[i].cost, kNone, static_cast<std::uint32_t>(i));

  Meeting best{kInfinity};
  for (const SearchLink& link : start)
    if (seen(forward_, link.vertex) && seen(backward_, link.vertex))
      offer(best, forward_.nodes[link.vertex].dist + backward_.nodes[link.vertex].dist, link.vertex,
            link.vertex, kNone);

  PathResult result;
  // No path can beat μ once the two smallest keys sum to it (the reduced costs are
  // non-negative on both sides); an empty side has met everything it reaches.
  while (true) {
    const double forward_key = topKey(forward_), backward_key = topKey(backward_);
    if (!(forward_key + backward_key < best.cost)) break;
    if (forward_key <= backward_key)
      settleNext(forward_, backward_, true, edge_costs, best, result.settled);
    else
      settleNext(backward_, forward_, false, edge_costs, best, result.settled);
  }
  if (best.cost < kInfinity) tracePath(best, edge_costs, start, goal, result);
  return result;
}

/// Follows the side's parents from v to the vertex a link entered, appending each edge and the
/// vertex it leads to; returns that link's index.
std::uint32_t BidirectionalSearch::followParents(const Side& side, std::uint32_t v,
                                                 PathResult& result) const {
  while (side.nodes[v].parent != kNone) {
    result.edges.push_back(side.nodes[v].via);
    v = side.nodes[v].parent;
    result.vertices.push_back(v);
  }
  return side.nodes[v].via;
}

/// The forward chain to the meeting, then the backward chain from it; the cost summed as
/// Dijkstra's search sums it.
void BidirectionalSearch::tracePath(const Meeting& best, std::span<const double> edge_costs,
                                    std::span<const SearchLink> start,
                                    std::span<const SearchLink> goal, PathResult& result) const {
  result.found = true;
  result.vertices.assign(1, best.forward);
  result.edges.clear();
  result.start_link = followParents(forward_, best.forward, result);
  std::reverse(result.vertices.begin(), result.vertices.end());
  std::reverse(result.edges.begin(), result.edges.end());
  if (best.edge != kNone) {
    result.edges.push_back(best.edge);
    result.vertices.push_back(best.backward);
  }
  result.goal_link = followParents(backward_, best.backward, result);

  double cost = start[result.start_link].cost;
  for (const std::uint32_t e : result.edges) cost += edge_costs[e];
  result.cost = cost + goal[result.goal_link].cost;
}

}  // namespace privmap::roadmap
