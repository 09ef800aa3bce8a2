#include "privmap/bench/label_setting_baseline.hpp"

#include <algorithm>
#include <limits>

#include "privmap/fronts/label_queue.hpp"

namespace privmap::batch {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr std::uint32_t kNone = 0xffffffffu;

struct Label {
  double v, u;
  std::uint32_t vertex;
  bool deleted = false;  ///< dominated by a later label while still open
};

bool weaklyDominates(double av, double au, double bv, double bu) noexcept {
  return av <= bv && au <= bu;
}

/// The search's state for one query: per vertex its open labels and its closed (expanded)
/// costs, the goal's closed costs being the solutions.
struct Search {
  const roadmap::RoadmapGraph& graph;
  const GoalBounds& bounds;
  LabelSetting strength;
  LabelSettingStats& stats;
  std::vector<Label> labels;
  LabelQueue heap;
  std::vector<std::vector<std::uint32_t>> open;                ///< label ids, goal last
  std::vector<std::vector<std::pair<double, double>>> closed;  ///< goal last

  bool guided() const { return strength == LabelSetting::Guided; }
  double hv(std::uint32_t t) const { return guided() ? bounds.violation[t] : 0.0; }
  double hu(std::uint32_t t) const { return guided() ? bounds.unseen[t] : 0.0; }

  /// Whether the solutions found dominate every completion of a label with bound (fv, fu).
  bool cutBySolutions(double fv, double fu) {
    return strength != LabelSetting::Plain && dominatedByClosed(closed.size() - 1, fv, fu);
  }

  bool dominatedByClosed(std::uint32_t t, double v, double u) {
    for (const auto& [cv, cu] : closed[t]) {
      ++stats.comparisons;
      if (weaklyDominates(cv, cu, v, u)) return true;
    }
    return false;
  }

  /// NAMOA*'s checks of a new label: against the closed and open labels of its vertex (the
  /// open ones it dominates are deleted) and against every solution.
  void offer(const Label& y, double fv, double fu) {
    if (dominatedByClosed(y.vertex, y.v, y.u) || cutBySolutions(fv, fu)) return;
    std::vector<std::uint32_t>& here = open[y.vertex];
    for (const std::uint32_t id : here) {
      ++stats.comparisons;
      if (weaklyDominates(labels[id].v, labels[id].u, y.v, y.u)) return;
    }
    std::erase_if(here, [&](std::uint32_t id) {
      const bool beaten = weaklyDominates(y.v, y.u, labels[id].v, labels[id].u);
      labels[id].deleted = labels[id].deleted || beaten;
      return beaten;
    });
    here.push_back(static_cast<std::uint32_t>(labels.size()));
    heap.push({fv, fu, static_cast<std::uint32_t>(labels.size())});
    labels.push_back(y);
    ++stats.generated;
  }

  void expand(const Label& x, const EdgeObjectives& objectives, const SweepQuery& query) {
    const auto goal = static_cast<std::uint32_t>(graph.vertexCount());
    for (const QueryConnection& c : query.goal.connections)
      if (c.vertex == x.vertex) {
        const Label y{x.v + c.measures.violation, x.u + unseenLength(c), goal};
        offer(y, y.v, y.u);
      }
    const auto targets = graph.neighbors(x.vertex);
    const auto edges = graph.neighborEdges(x.vertex);
    for (std::size_t i = 0; i < targets.size(); ++i) {
      const std::uint32_t t = targets[i], e = edges[i];
      if (!(objectives.unseen[e] < kInf) || (guided() && !(bounds.violation[t] < kInf))) continue;
      const Label y{x.v + objectives.violation[e], x.u + objectives.unseen[e], t};
      offer(y, y.v + hv(t), y.u + hu(t));
    }
  }

  /// Pops the next open label (skipping deleted ones) and closes it; kNone when none is left.
  std::uint32_t close() {
    while (!heap.empty()) {
      const OpenLabel top = heap.pop();
      Label& x = labels[top.label];
      if (x.deleted) continue;
      std::erase(open[x.vertex], top.label);
      if (cutBySolutions(top.fv, top.fu)) continue;
      closed[x.vertex].push_back({x.v, x.u});
      ++stats.expanded;
      return top.label;
    }
    return kNone;
  }
};

}  // namespace

std::vector<std::pair<double, double>> labelSettingFront(
    const roadmap::RoadmapGraph& graph, const EdgeObjectives& objectives, const SweepQuery& query,
    LabelSetting strength, const GoalBounds& bounds, std::span<const FrontPoint> known,
    LabelSettingStats& stats) {
  const std::size_t n = graph.vertexCount() + 1;
  Search s{graph,
           bounds,
           strength,
           stats,
           {},
           {},
           std::vector<std::vector<std::uint32_t>>(n),
           std::vector<std::vector<std::pair<double, double>>>(n)};
  if (s.guided())
    for (const FrontPoint& p : known) s.closed.back().push_back({p.violation(), p.unseen});
  for (const QueryConnection& c : query.start.connections) {
    const Label x{c.measures.violation, unseenLength(c), c.vertex};
    if (!s.guided() || bounds.violation[c.vertex] < kInf)
      s.offer(x, x.v + s.hv(c.vertex), x.u + s.hu(c.vertex));
  }
  for (std::uint32_t id = s.close(); id != kNone; id = s.close()) {
    const Label x = s.labels[id];
    if (x.vertex != graph.vertexCount()) s.expand(x, objectives, query);
  }
  std::vector<std::pair<double, double>> front = s.closed.back();
  std::sort(front.begin(), front.end());
  return front;
}

}  // namespace privmap::batch
