#include "privmap/roadmap/graph_search.hpp"

#include <algorithm>
#include <cassert>
#include <initializer_list>
#include <limits>
#include <stdexcept>
#include <string>

namespace privmap::roadmap {

// The steps of ShortestPathSearch::search. Those that work on its node table or goal marks take
// them as template arguments: the header keeps Node and GoalMark private to the class.
namespace {

/// Throws std::invalid_argument for a cost array of the wrong size or a link off the graph.
void checkSearchInput(const RoadmapGraph& graph, std::span<const double> edge_costs,
                      std::span<const SearchLink> start, std::span<const SearchLink> goal) {
  const std::size_t n = graph.vertexCount();
  if (edge_costs.size() != graph.edgeCount())
    throw std::invalid_argument("edge costs: " + std::to_string(edge_costs.size()) +
                                " values for " + std::to_string(graph.edgeCount()) + " edges");
  for (const auto* links : {&start, &goal})
    for (const SearchLink& link : *links)
      if (link.vertex >= n)
        throw std::invalid_argument("search link: vertex " + std::to_string(link.vertex) +
                                    " is out of range (" + std::to_string(n) + " vertices)");
}

/// Stamps the cheapest finite goal link of each vertex (the first of equal ones) into `marks`
/// for generation `gen`. False when no goal link is finite: then nothing can be found.
template <class GoalMarks>
bool markGoalLinks(GoalMarks& marks, std::span<const SearchLink> goal, std::uint32_t gen) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  bool any_goal = false;
  for (std::size_t i = 0; i < goal.size(); ++i) {
    const SearchLink& link = goal[i];
    assert(!(link.cost < 0.0));  // a negative goal link would break the early stop
    if (!(link.cost < kInf)) continue;
    auto& mark = marks[link.vertex];
    if (mark.stamp != gen || link.cost < mark.cost)
      mark = {link.cost, gen, static_cast<std::uint32_t>(i)};
    any_goal = true;
  }
  return any_goal;
}

/// Fills a found result from the settled node table: the parent chain from the virtual goal
/// `goal_id` back to the vertex entered by a start link (parent `none`), stored start first.
template <class Nodes>
void tracePath(const Nodes& nodes, std::uint32_t goal_id, std::uint32_t none, PathResult& result) {
  const auto& end = nodes[goal_id];
  result.found = true;
  result.cost = end.dist;
  result.goal_link = end.via;
  std::size_t count = 1;
  std::uint32_t first = end.parent;
  while (nodes[first].parent != none) {
    first = nodes[first].parent;
    ++count;
  }
  result.start_link = nodes[first].via;
  result.vertices.resize(count);
  result.edges.resize(count - 1);
  std::uint32_t v = end.parent;
  for (std::size_t k = count - 1; k > 0; --k) {
    result.vertices[k] = v;
    result.edges[k - 1] = nodes[v].via;
    v = nodes[v].parent;
  }
  result.vertices[0] = v;
}

}  // namespace

ShortestPathSearch::ShortestPathSearch(const RoadmapGraph& graph)
    : graph_(&graph), nodes_(graph.vertexCount() + 1), goals_(graph.vertexCount()) {}

void ShortestPathSearch::beginGeneration() {
  if (++generation_ == 0) {
    // After 2^32 - 1 searches the stamps would alias an old search: clear them once.
    for (Node& node : nodes_) node.seen = node.done = 0;
    for (GoalMark& mark : goals_) mark.stamp = 0;
    generation_ = 1;
  }
  heap_.clear();  // keeps its capacity: no allocation once warm
}

PathResult ShortestPathSearch::search(std::span<const double> edge_costs,
                                      std::span<const SearchLink> start,
                                      std::span<const SearchLink> goal) {
  const RoadmapGraph& graph = *graph_;
  const std::size_t n = graph.vertexCount();
  checkSearchInput(graph, edge_costs, start, goal);

  beginGeneration();
  const std::uint32_t gen = generation_;
  const auto goal_id = static_cast<std::uint32_t>(n);
  constexpr double kInf = std::numeric_limits<double>::infinity();
  // A min-heap on (dist, vertex): the vertex breaks ties so the pop order is fixed.
  const auto later = [](const HeapEntry& x, const HeapEntry& y) noexcept {
    return x.dist != y.dist ? x.dist > y.dist : x.vertex > y.vertex;
  };
  // Strict improvement only: of equal candidates the first one offered stays, and a +inf or
  // NaN candidate never enters.
  const auto relax = [&](std::uint32_t v, double dist, std::uint32_t parent, std::uint32_t via) {
    Node& node = nodes_[v];
    const double old = node.seen == gen ? node.dist : kInf;
    if (dist < old) {
      node.dist = dist;
      node.seen = gen;
      node.parent = parent;
      node.via = via;
      heap_.push_back({dist, v});
      std::push_heap(heap_.begin(), heap_.end(), later);
    }
  };

  PathResult result;
  if (!markGoalLinks(goals_, goal, gen)) return result;
  for (std::size_t i = 0; i < start.size(); ++i)
    relax(start[i].vertex, start[i].cost, kNone, static_cast<std::uint32_t>(i));

  bool found = false;
  while (!heap_.empty()) {
    std::pop_heap(heap_.begin(), heap_.end(), later);
    const std::uint32_t v = heap_.back().vertex;
    heap_.pop_back();
    Node& node = nodes_[v];
    if (node.done == gen) continue;  // a stale entry (lazy deletion)
    node.done = gen;
    if (v == goal_id) {
      found = true;
      break;
    }
    ++result.settled;
    const double d = node.dist;
    if (const GoalMark& mark = goals_[v]; mark.stamp == gen)
      relax(goal_id, d + mark.cost, v, mark.link);
    const std::span<const std::uint32_t> targets = graph.neighbors(v);
    const std::span<const std::uint32_t> edges = graph.neighborEdges(v);
    for (std::size_t i = 0; i < targets.size(); ++i) {
      assert(!(edge_costs[edges[i]] < 0.0));
      relax(targets[i], d + edge_costs[edges[i]], v, edges[i]);
    }
  }
  if (found) tracePath(nodes_, goal_id, kNone, result);
  return result;
}

}  // namespace privmap::roadmap
