#pragma once
// Small random roadmaps with labels and queries whose lengths are dyadic (multiples of 1/32),
// so every sum of violations and unseen lengths is exact: a trade-off found by search can be
// compared bit for bit with one found by enumerating every simple path.

#include <algorithm>
#include <random>
#include <vector>

#include "privmap/fronts/front_point.hpp"
#include "privmap/labels/edge_labels.hpp"
#include "privmap/roadmap/roadmap_graph.hpp"
#include "privmap/sweep/sweep.hpp"

namespace privmap::test {

/// A roadmap, its labels (4 segments an edge, no region detail) and queries on it.
struct FrontGraph {
  roadmap::RoadmapGraph graph;
  batch::EdgeLabels labels;
  std::vector<batch::SweepQuery> queries;

  batch::EdgeMeasures measures() const { return batch::EdgeMeasures(graph, labels, 0); }
};

/// A connection from a query end to `vertex` of length L (1/8 steps) seeing k/4 of it.
inline batch::QueryConnection dyadicConnection(std::mt19937_64& rng, std::uint32_t vertex) {
  std::uniform_int_distribution<int> eighths(0, 8), quarters(0, 4);
  const double length = eighths(rng) / 8.0;
  return {vertex, {length, length * quarters(rng) / 4.0, 0.0}, {}, 4, {}, {}};
}

/// n vertices on a line, each pair joined with probability p by an edge of 1/8 to 2 (in 1/16
/// steps): dyadic lengths, so sums of them are exact.
inline roadmap::RoadmapGraph randomDyadicGraph(std::mt19937_64& rng, std::size_t n, double p) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::uniform_int_distribution<int> sixteenths(2, 32);
  std::vector<double> states(n);
  std::vector<roadmap::RoadmapGraph::Edge> edges;
  for (std::size_t a = 0; a < n; ++a) {
    states[a] = static_cast<double>(a);
    for (std::size_t b = a + 1; b < n; ++b)
      if (unit(rng) < p)
        edges.push_back(
            {static_cast<std::uint32_t>(a), static_cast<std::uint32_t>(b), sixteenths(rng) / 16.0});
  }
  return roadmap::RoadmapGraph::fromEdges(1, std::move(states), std::move(edges));
}

/// n vertices on a line, each pair joined with probability p; edges of 1/8 to 2 seeing
/// 0 to 4 of their 4 segments (violation-heavy or clear with equal chance, so that the
/// trade-off has several sides). `queries` queries of 1-2 start and 1-2 goal connections.
inline FrontGraph randomFrontGraph(std::mt19937_64& rng, std::size_t n, double p,
                                   std::size_t queries) {
  std::uniform_int_distribution<int> quarters(0, 4), links(1, 2);
  std::uniform_int_distribution<std::uint32_t> vertex(0, static_cast<std::uint32_t>(n - 1));
  FrontGraph f;
  f.graph = randomDyadicGraph(rng, n, p);
  for (std::size_t e = 0; e < f.graph.edgeCount(); ++e)
    f.labels.append({4, static_cast<std::uint32_t>(quarters(rng)), 0, 0, 0}, {});
  for (std::size_t q = 0; q < queries; ++q) {
    batch::SweepQuery query;
    for (int i = links(rng); i > 0; --i)
      query.start.connections.push_back(dyadicConnection(rng, vertex(rng)));
    for (int i = links(rng); i > 0; --i)
      query.goal.connections.push_back(dyadicConnection(rng, vertex(rng)));
    f.queries.push_back(std::move(query));
  }
  return f;
}

/// (V, U) of one path.
struct Objectives {
  double v = 0.0, u = 0.0;
  friend bool operator==(const Objectives&, const Objectives&) = default;
  friend bool operator<(const Objectives& a, const Objectives& b) {
    return a.v != b.v ? a.v < b.v : a.u < b.u;
  }
};

/// (V, U) of every simple path of a query: start connection, roadmap edges, goal connection.
inline std::vector<Objectives> everyPath(const FrontGraph& f, const batch::SweepQuery& query) {
  const batch::EdgeMeasures m = f.measures();
  std::vector<Objectives> out;
  std::vector<bool> on_path(f.graph.vertexCount(), false);
  const auto visit = [&](const auto& self, std::uint32_t v, Objectives o) -> void {
    for (const auto& c : query.goal.connections)
      if (c.vertex == v) out.push_back({o.v + c.measures.violation, o.u + batch::unseenLength(c)});
    on_path[v] = true;
    const auto nbrs = f.graph.neighbors(v);
    for (std::size_t i = 0; i < nbrs.size(); ++i) {
      const std::uint32_t e = f.graph.neighborEdges(v)[i];
      if (!on_path[nbrs[i]])
        self(self, nbrs[i],
             {o.v + m.violation[e], o.u + batch::unseenLength(m.length[e], m.violation[e])});
    }
    on_path[v] = false;
  };
  for (const auto& c : query.start.connections)
    visit(visit, c.vertex, {c.measures.violation, batch::unseenLength(c)});
  return out;
}

/// The non-dominated points (each cost vector once), V ascending.
inline std::vector<Objectives> paretoSet(std::vector<Objectives> points) {
  std::sort(points.begin(), points.end());
  std::vector<Objectives> out;
  for (const Objectives& p : points)
    if (out.empty() || p.u < out.back().u) out.push_back(p);
  return out;
}

/// The extreme points of the lower-left convex hull, V ascending (exact on dyadic inputs).
inline std::vector<Objectives> lowerHull(const std::vector<Objectives>& points) {
  std::vector<Objectives> hull;
  for (const Objectives& p : paretoSet(points)) {
    while (hull.size() >= 2) {
      const Objectives &o = hull[hull.size() - 2], &a = hull.back();
      if ((a.v - o.v) * (p.u - o.u) - (a.u - o.u) * (p.v - o.v) > 0.0) break;
      hull.pop_back();
    }
    hull.push_back(p);
  }
  return hull;
}

}  // namespace privmap::test
