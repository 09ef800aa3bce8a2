#include "privmap/fronts/bi_objective_search.hpp"

#include <algorithm>
#include <limits>
#include <numeric>

namespace privmap::batch {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace

BiObjectiveSearch::BiObjectiveSearch(const roadmap::RoadmapGraph& graph)
    : graph_(&graph),
      min_unseen_(graph.vertexCount() + 1),
      min_stamp_(graph.vertexCount() + 1),
      goal_first_(graph.vertexCount()),
      goal_stamp_(graph.vertexCount()) {}

void BiObjectiveSearch::begin(const SweepQuery& query) {
  if (++generation_ == 0) {
    std::fill(min_stamp_.begin(), min_stamp_.end(), 0);
    std::fill(goal_stamp_.begin(), goal_stamp_.end(), 0);
    generation_ = 1;
  }
  labels_.clear();
  open_.clear();
  const auto& goals = query.goal.connections;
  goal_order_.resize(goals.size());
  std::iota(goal_order_.begin(), goal_order_.end(), 0u);
  std::stable_sort(goal_order_.begin(), goal_order_.end(), [&](std::uint32_t a, std::uint32_t b) {
    return goals[a].vertex < goals[b].vertex;
  });
  for (std::size_t k = goal_order_.size(); k-- > 0;) {
    const std::uint32_t v = goals[goal_order_[k]].vertex;
    goal_first_[v] = static_cast<std::uint32_t>(k);
    goal_stamp_[v] = generation_;
  }
}

void BiObjectiveSearch::push(const Label& label, double fv, double fu, Stats& stats) {
  open_.push_back({fv, fu, static_cast<std::uint32_t>(labels_.size())});
  labels_.push_back(label);
  std::push_heap(open_.begin(), open_.end(), Later{});
  ++stats.generated;
}

double BiObjectiveSearch::minUnseen(std::uint32_t vertex) const noexcept {
  return min_stamp_[vertex] == generation_ ? min_unseen_[vertex] : kInf;
}

/// BOA*'s two O(1) checks: a path to `vertex` with unseen length u is dominated there, and one
/// whose unseen length at the goal is at least fu cannot beat the last solution.
bool BiObjectiveSearch::dominated(std::uint32_t vertex, double u, double fu) const noexcept {
  const auto goal = static_cast<std::uint32_t>(graph_->vertexCount());
  return u >= minUnseen(vertex) || fu >= minUnseen(goal);
}

void BiObjectiveSearch::expand(std::uint32_t id, const EdgeObjectives& objectives,
                               const SweepQuery& query, const GoalBounds& bounds, Stats& stats) {
  const Label x = labels_[id];  // a copy: pushing may move the labels
  const auto goal = static_cast<std::uint32_t>(graph_->vertexCount());
  const auto& goals = query.goal.connections;
  if (goal_stamp_[x.vertex] == generation_)
    for (std::size_t k = goal_first_[x.vertex];
         k < goal_order_.size() && goals[goal_order_[k]].vertex == x.vertex; ++k) {
      const QueryConnection& c = goals[goal_order_[k]];
      const Label y{x.v + c.measures.violation, x.u + unseenLength(c), goal, id, goal_order_[k]};
      if (!dominated(goal, y.u, y.u)) push(y, y.v, y.u, stats);
    }
  const auto targets = graph_->neighbors(x.vertex);
  const auto edges = graph_->neighborEdges(x.vertex);
  for (std::size_t i = 0; i < targets.size(); ++i) {
    const std::uint32_t t = targets[i], e = edges[i];
    const double hv = bounds.violation[t];
    if (!(hv < kInf) || !(objectives.unseen[e] < kInf)) continue;  // blocked, or a dead end
    const Label y{x.v + objectives.violation[e], x.u + objectives.unseen[e], t, id, e};
    const double fu = y.u + bounds.unseen[t];
    if (!dominated(t, y.u, fu)) push(y, y.v + hv, fu, stats);
  }
}

PathRecord BiObjectiveSearch::trace(std::uint32_t label) const {
  PathRecord path;
  path.goal_link = labels_[label].via;
  std::uint32_t id = labels_[label].parent;
  while (labels_[id].parent != kNone) {
    path.vertices.push_back(labels_[id].vertex);
    path.edges.push_back(labels_[id].via);
    id = labels_[id].parent;
  }
  path.vertices.push_back(labels_[id].vertex);
  path.start_link = labels_[id].via;
  std::reverse(path.vertices.begin(), path.vertices.end());
  std::reverse(path.edges.begin(), path.edges.end());
  return path;
}

std::vector<PathRecord> BiObjectiveSearch::search(const EdgeObjectives& objectives,
                                                  const SweepQuery& query, const GoalBounds& bounds,
                                                  Stats& stats) {
  begin(query);
  const auto& starts = query.start.connections;
  for (std::size_t i = 0; i < starts.size(); ++i) {
    const QueryConnection& c = starts[i];
    if (!(bounds.violation[c.vertex] < kInf)) continue;
    const Label x{c.measures.violation, unseenLength(c), c.vertex, kNone,
                  static_cast<std::uint32_t>(i)};
    push(x, x.v + bounds.violation[c.vertex], x.u + bounds.unseen[c.vertex], stats);
  }
  const auto goal = static_cast<std::uint32_t>(graph_->vertexCount());
  std::vector<PathRecord> front;
  while (!open_.empty()) {
    std::pop_heap(open_.begin(), open_.end(), Later{});
    const Open top = open_.back();
    open_.pop_back();
    const Label& x = labels_[top.label];
    if (dominated(x.vertex, x.u, top.fu)) continue;
    min_unseen_[x.vertex] = x.u;
    min_stamp_[x.vertex] = generation_;
    ++stats.expanded;
    if (x.vertex == goal)
      front.push_back(trace(top.label));
    else
      expand(top.label, objectives, query, bounds, stats);
  }
  return front;
}

}  // namespace privmap::batch
