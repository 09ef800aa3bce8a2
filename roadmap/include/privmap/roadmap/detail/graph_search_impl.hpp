#pragma once
// The bodies of BasicShortestPathSearch (graph_search.hpp), in a header because edge costs and
// heuristics are functions the caller passes. graph_search.cpp instantiates the double and
// CostPair searches once for the array-cost calls.

#include <algorithm>
#include <cassert>
#include <cstddef>
#include <type_traits>

namespace privmap::roadmap {

namespace detail {

/// Throws std::invalid_argument for a cost array of `costs` values on a graph of other size.
void checkEdgeCostCount(const RoadmapGraph& graph, std::size_t costs);
/// Throws std::invalid_argument for a link vertex off the graph.
void checkLinkVertex(const RoadmapGraph& graph, std::uint32_t vertex);

template <class Link>
void checkLinks(const RoadmapGraph& graph, std::span<const Link> links) {
  for (const Link& link : links) checkLinkVertex(graph, link.vertex);
}

}  // namespace detail

template <class Cost>
BasicShortestPathSearch<Cost>::BasicShortestPathSearch(const RoadmapGraph& graph)
    : graph_(&graph), nodes_(graph.vertexCount() + 1), goals_(graph.vertexCount()) {}

template <class Cost>
void BasicShortestPathSearch<Cost>::beginGeneration() {
  if (++generation_ == 0) {
    // After 2^32 - 1 searches the stamps would alias an old search: clear them once.
    for (Node& node : nodes_) node.seen = node.done = 0;
    for (GoalMark& mark : goals_) mark.stamp = 0;
    generation_ = 1;
  }
  heap_.clear();  // keeps its capacity: no allocation once warm
}

/// Stamps the cheapest finite goal link of each vertex (the first of equal ones). False when
/// no goal link is finite: then nothing can be found.
template <class Cost>
bool BasicShortestPathSearch<Cost>::markGoalLinks(std::span<const Link> goal) {
  bool any_goal = false;
  for (std::size_t i = 0; i < goal.size(); ++i) {
    const Link& link = goal[i];
    assert(!(link.cost < Cost{}));  // a negative goal link would break the early stop
    if (!(link.cost < infiniteCost<Cost>())) continue;
    GoalMark& mark = goals_[link.vertex];
    if (mark.stamp != generation_ || link.cost < mark.cost)
      mark = {link.cost, generation_, static_cast<std::uint32_t>(i)};
    any_goal = true;
  }
  return any_goal;
}

/// Strict improvement only: of equal candidates the first one offered stays, and a +inf or
/// NaN candidate never enters (nor, with A*, a vertex whose heuristic is +inf).
template <class Cost>
template <class Heuristic>
void BasicShortestPathSearch<Cost>::relax(std::uint32_t v, const Cost& dist, std::uint32_t parent,
                                          std::uint32_t via, Heuristic& heuristic) {
  Node& node = nodes_[v];
  if (!(dist < (node.seen == generation_ ? node.dist : infiniteCost<Cost>()))) return;
  Cost key = dist;
  if constexpr (!std::is_same_v<std::remove_cvref_t<Heuristic>, NoHeuristic>) {
    const Cost h = heuristic(v);
    if (!(h < infiniteCost<Cost>())) return;
    key = dist + h;
  }
  node.dist = dist;
  node.seen = generation_;
  node.parent = parent;
  node.via = via;
  heap_.push_back({key, v});
  std::push_heap(heap_.begin(), heap_.end(), Later{});
}

/// Pops until the virtual goal is settled (true) or the heap runs dry (false).
template <class Cost>
template <class EdgeCost, class Heuristic>
bool BasicShortestPathSearch<Cost>::expand(EdgeCost& edge_cost, Heuristic& heuristic,
                                           std::size_t& settled) {
  const auto goal_id = static_cast<std::uint32_t>(graph_->vertexCount());
  NoHeuristic at_goal;
  while (!heap_.empty()) {
    std::pop_heap(heap_.begin(), heap_.end(), Later{});
    const std::uint32_t v = heap_.back().vertex;
    heap_.pop_back();
    Node& node = nodes_[v];
    if (node.done == generation_) continue;  // a stale entry (lazy deletion)
    node.done = generation_;
    if (v == goal_id) return true;
    ++settled;
    const Cost d = node.dist;
    if (const GoalMark& mark = goals_[v]; mark.stamp == generation_)
      relax(goal_id, d + mark.cost, v, mark.link, at_goal);
    const std::span<const std::uint32_t> targets = graph_->neighbors(v);
    const std::span<const std::uint32_t> edges = graph_->neighborEdges(v);
    for (std::size_t i = 0; i < targets.size(); ++i) {
      const Cost c = edge_cost(edges[i]);
      assert(!(c < Cost{}));
      relax(targets[i], d + c, v, edges[i], heuristic);
    }
  }
  return false;
}

template <class Cost>
std::uint32_t BasicShortestPathSearch<Cost>::pathToSource(std::uint32_t v,
                                                          std::vector<std::uint32_t>& vertices,
                                                          std::vector<std::uint32_t>& edges) const {
  vertices.clear();
  edges.clear();
  vertices.push_back(v);
  while (nodes_[v].parent != kNone) {
    edges.push_back(nodes_[v].via);
    v = nodes_[v].parent;
    vertices.push_back(v);
  }
  return nodes_[v].via;
}

/// Fills a found result from the settled node table: the parent chain from the virtual goal
/// back to the vertex entered by a start link, stored start first.
template <class Cost>
void BasicShortestPathSearch<Cost>::tracePath(Result& result) const {
  const Node& end = nodes_[graph_->vertexCount()];
  result.found = true;
  result.cost = end.dist;
  result.goal_link = end.via;
  result.start_link = pathToSource(end.parent, result.vertices, result.edges);
  std::reverse(result.vertices.begin(), result.vertices.end());
  std::reverse(result.edges.begin(), result.edges.end());
}

template <class Cost>
template <class EdgeCost, class Heuristic>
requires std::invocable<EdgeCost&, std::uint32_t>
typename BasicShortestPathSearch<Cost>::Result BasicShortestPathSearch<Cost>::search(
    EdgeCost&& edge_cost, std::span<const Link> start, std::span<const Link> goal,
    Heuristic&& heuristic) {
  detail::checkLinks(*graph_, start);
  detail::checkLinks(*graph_, goal);
  beginGeneration();
  Result result;
  if (!markGoalLinks(goal)) return result;
  for (std::size_t i = 0; i < start.size(); ++i)
    relax(start[i].vertex, start[i].cost, kNone, static_cast<std::uint32_t>(i), heuristic);
  if (expand(edge_cost, heuristic, result.settled)) tracePath(result);
  return result;
}

template <class Cost>
typename BasicShortestPathSearch<Cost>::Result BasicShortestPathSearch<Cost>::search(
    std::span<const Cost> edge_costs, std::span<const Link> start, std::span<const Link> goal) {
  detail::checkEdgeCostCount(*graph_, edge_costs.size());
  return search([edge_costs](std::uint32_t e) { return edge_costs[e]; }, start, goal);
}

template <class Cost>
template <class EdgeCost>
requires std::invocable<EdgeCost&, std::uint32_t> std::size_t
BasicShortestPathSearch<Cost>::searchAll(EdgeCost&& edge_cost, std::span<const Link> sources) {
  detail::checkLinks(*graph_, sources);
  beginGeneration();  // no goal marks in this generation: the search runs to exhaustion
  NoHeuristic none;
  for (std::size_t i = 0; i < sources.size(); ++i)
    relax(sources[i].vertex, sources[i].cost, kNone, static_cast<std::uint32_t>(i), none);
  std::size_t settled = 0;
  expand(edge_cost, none, settled);
  return settled;
}

template <class Cost>
Cost BasicShortestPathSearch<Cost>::distance(std::uint32_t v) const noexcept {
  const Node& node = nodes_[v];
  return node.done == generation_ ? node.dist : infiniteCost<Cost>();
}

extern template class BasicShortestPathSearch<double>;
extern template class BasicShortestPathSearch<CostPair>;

}  // namespace privmap::roadmap
