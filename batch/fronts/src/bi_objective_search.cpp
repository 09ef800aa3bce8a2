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
      min_unseen_(graph.vertexCount() + 1, kInf),
      goal_first_(graph.vertexCount()),
      goal_stamp_(graph.vertexCount()) {}

void BiObjectiveSearch::begin(const SweepQuery& query, std::span<const FrontPoint> known) {
  if (++generation_ == 0) {
    std::fill(goal_stamp_.begin(), goal_stamp_.end(), 0);
    generation_ = 1;
  }
  std::fill(min_unseen_.begin(), min_unseen_.end(), kInf);  // a pass far cheaper than a search
  known_v_.clear();
  known_u_.clear();
  for (const FrontPoint& p : known) {
    known_v_.push_back(p.violation());
    known_u_.push_back(p.unseen);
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
  open_.push({fv, fu, static_cast<std::uint32_t>(labels_.size())});
  labels_.push_back(label);
  ++stats.generated;
}

/// BOA*'s two O(1) checks: a path to `vertex` with unseen length u is dominated there, and one
/// whose unseen length at the goal is at least fu cannot beat the last solution.
bool BiObjectiveSearch::dominated(std::uint32_t vertex, double u, double fu) const noexcept {
  return u >= min_unseen_[vertex] || fu >= min_unseen_.back();
}

/// Whether every completion of a label with bound (fv, fu) is weakly dominated by a known
/// point: the one with the largest V ≤ fv has the least U of those.
bool BiObjectiveSearch::cutByKnown(double fv, double fu) const noexcept {
  const auto it = std::upper_bound(known_v_.begin(), known_v_.end(), fv);
  return it != known_v_.begin() &&
         known_u_[static_cast<std::size_t>(it - known_v_.begin()) - 1] <= fu;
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
      if (!dominated(goal, y.u, y.u) && !cutByKnown(y.v, y.u)) push(y, y.v, y.u, stats);
    }
  const auto targets = graph_->neighbors(x.vertex);
  const auto edges = graph_->neighborEdges(x.vertex);
  for (std::size_t i = 0; i < targets.size(); ++i) {
    const std::uint32_t t = targets[i], e = edges[i];
    const double hv = bounds.violation[t];
    if (!(hv < kInf) || !(objectives.unseen[e] < kInf)) continue;  // blocked, or a dead end
    const Label y{x.v + objectives.violation[e], x.u + objectives.unseen[e], t, id, e};
    const double fv = y.v + hv, fu = y.u + bounds.unseen[t];
    if (!dominated(t, y.u, fu) && !cutByKnown(fv, fu)) push(y, fv, fu, stats);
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
                                                  std::span<const FrontPoint> known, Stats& stats) {
  begin(query, known);
  const auto& starts = query.start.connections;
  for (std::size_t i = 0; i < starts.size(); ++i) {
    const QueryConnection& c = starts[i];
    if (!(bounds.violation[c.vertex] < kInf)) continue;
    const Label x{c.measures.violation, unseenLength(c), c.vertex, kNone,
                  static_cast<std::uint32_t>(i)};
    const double fv = x.v + bounds.violation[c.vertex], fu = x.u + bounds.unseen[c.vertex];
    if (!cutByKnown(fv, fu)) push(x, fv, fu, stats);
  }
  const auto goal = static_cast<std::uint32_t>(graph_->vertexCount());
  std::vector<PathRecord> front;
  while (!open_.empty()) {
    const OpenLabel top = open_.pop();
    const Label& x = labels_[top.label];
    if (dominated(x.vertex, x.u, top.fu)) continue;
    min_unseen_[x.vertex] = x.u;
    ++stats.expanded;
    if (x.vertex == goal)
      front.push_back(trace(top.label));
    else
      expand(top.label, objectives, query, bounds, stats);
  }
  return front;
}

}  // namespace privmap::batch
