#include "privmap/fronts/front_point.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace privmap::batch {

namespace {

bool close(double a, double b) noexcept {
  return std::abs(a - b) <= 1e-12 * std::max({std::abs(a), std::abs(b), 1e-300});
}

}  // namespace

EdgeObjectives::EdgeObjectives(const EdgeMeasures& edges, std::span<const std::uint8_t> blocked)
    : violation(edges.violation), unseen(edges.length.size()) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  for (std::size_t e = 0; e < unseen.size(); ++e) {
    unseen[e] = unseenLength(edges.length[e], edges.violation[e]);
    if (e < blocked.size() && blocked[e]) violation[e] = unseen[e] = kInf;
  }
}

FrontPoint measureFrontPoint(PathRecord path, const roadmap::RoadmapGraph& graph,
                             const EdgeMeasures& edges, const EdgeObjectives& objectives,
                             std::size_t regions, const SweepQuery& query) {
  FrontPoint p;
  p.path = std::move(path);
  p.path.solved = true;
  measureRecord(p.path, graph, edges, regions, query);
  p.unseen = unseenLength(query.start.connections[p.path.start_link]);
  for (const std::uint32_t e : p.path.edges) p.unseen += objectives.unseen[e];
  p.unseen += unseenLength(query.goal.connections[p.path.goal_link]);
  return p;
}

bool sameObjectives(const FrontPoint& a, const FrontPoint& b) noexcept {
  return close(a.violation(), b.violation()) && close(a.unseen, b.unseen);
}

}  // namespace privmap::batch
