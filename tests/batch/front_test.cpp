// Trade-off fronts on small random roadmaps, cross-checked against enumerating every simple
// path: the hull is the lower convex hull of their (V, U), the full front their non-dominated
// set, and the weight lookup costs what Dijkstra finds at that weight.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "front_graphs.hpp"
#include "privmap/fronts/trade_offs.hpp"
#include "privmap/labels/privacy_cost.hpp"

namespace privmap::batch {
namespace {

using test::Objectives;

std::vector<Objectives> objectivesOf(const std::vector<FrontPoint>& points) {
  std::vector<Objectives> out;
  for (const FrontPoint& p : points) out.push_back({p.violation(), p.unseen});
  return out;
}

/// The hull's vertices and the front's other points, V ascending.
std::vector<Objectives> wholeFront(const QueryTradeOff& t) {
  std::vector<Objectives> all = objectivesOf(t.hull.vertices);
  const std::vector<Objectives> rest = objectivesOf(t.unsupported);
  all.insert(all.end(), rest.begin(), rest.end());
  std::sort(all.begin(), all.end());
  return all;
}

TradeOffResult tradeOffs(const test::FrontGraph& f, bool full, std::size_t threads = 1) {
  return computeTradeOffs(f.graph, f.measures(), 0, f.queries, {full, threads});
}

TEST(Fronts, HullAndFrontEqualEnumerationOfEverySimplePath) {
  std::mt19937_64 rng(13);
  std::size_t solved = 0, vertices = 0, unsupported = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const test::FrontGraph f = test::randomFrontGraph(rng, 5 + trial % 5, 0.45, 4);
    const TradeOffResult r = tradeOffs(f, true);
    for (std::size_t q = 0; q < f.queries.size(); ++q) {
      SCOPED_TRACE("trial " + std::to_string(trial) + " query " + std::to_string(q));
      const std::vector<Objectives> paths = test::everyPath(f, f.queries[q]);
      const QueryTradeOff& t = r.queries[q];
      ASSERT_EQ(t.hull.solved, !paths.empty());
      EXPECT_EQ(objectivesOf(t.hull.vertices), test::lowerHull(paths));
      EXPECT_EQ(wholeFront(t), test::paretoSet(paths));
      solved += t.hull.solved;
      vertices += t.hull.vertices.size();
      unsupported += t.unsupported.size();
    }
  }
  // The graphs are varied enough to test something: hulls of several vertices, and fronts
  // with points no weight finds.
  EXPECT_GT(solved, 150u);
  EXPECT_GT(2 * vertices, 3 * solved);
  EXPECT_GT(unsupported, 20u);
}

TEST(Fronts, LookupAtRandomWeightsCostsWhatDijkstraFinds) {
  std::mt19937_64 rng(29);
  std::uniform_real_distribution<double> exponent(0.0, 3.0);
  std::size_t compared = 0, other_path = 0;
  for (int trial = 0; trial < 30; ++trial) {
    const test::FrontGraph f = test::randomFrontGraph(rng, 8, 0.4, 5);
    std::vector<double> weights{1.0, -1.0};
    for (int i = 0; i < 40; ++i)
      weights.push_back((i % 2 ? -1.0 : 1.0) * std::pow(10.0, exponent(rng)));
    const EdgeMeasures m = f.measures();
    const SweepResult dijkstra = runSweep(f.graph, m, 0, f.queries, weights, 1);
    const TradeOffResult fronts = tradeOffs(f, false);
    for (std::size_t q = 0; q < f.queries.size(); ++q)
      for (std::size_t w = 0; w < weights.size(); ++w) {
        const PathRecord& d = dijkstra.at(q, w);
        const QueryHull& hull = fronts.queries[q].hull;
        ASSERT_EQ(d.solved, hull.solved);
        if (!d.solved) continue;
        const PathRecord& lookup = hull.vertices[lookupWeight(hull, weights[w])].path;
        const double cost = weightedPathCost(weights[w], lookup, m, f.queries[q]);
        EXPECT_NEAR(cost, d.cost, 1e-12 * d.cost) << "weight " << weights[w];
        other_path += lookup.vertices != d.vertices;
        ++compared;
      }
  }
  EXPECT_GT(compared, 4000u);
  // Different paths only where two tie at the weight (rare on random weights).
  EXPECT_LT(other_path, compared / 20);
}

TEST(Fronts, IntervalsTileBothSidesOfTheAxis) {
  std::mt19937_64 rng(5);
  for (int trial = 0; trial < 20; ++trial) {
    const test::FrontGraph f = test::randomFrontGraph(rng, 9, 0.4, 3);
    for (const QueryTradeOff& t : tradeOffs(f, false).queries) {
      if (!t.hull.solved) continue;
      const QueryHull& h = t.hull;
      // Preserving: from the agnostic vertex (|w| from 1) down to vertex 0 (to +inf).
      double edge = 1.0;
      for (std::size_t j = h.agnostic + 1; j-- > 0;) {
        ASSERT_FALSE(h.preserving[j].empty());
        EXPECT_EQ(h.preserving[j].from, edge);
        edge = h.preserving[j].to;
      }
      EXPECT_EQ(edge, std::numeric_limits<double>::infinity());
      edge = 1.0;
      for (std::size_t j = h.agnostic; j < h.vertices.size(); ++j) {
        ASSERT_FALSE(h.violating[j].empty() && j != h.agnostic);
        EXPECT_EQ(h.violating[j].from, edge);
        edge = h.violating[j].to;
      }
      EXPECT_EQ(edge, std::numeric_limits<double>::infinity());
      for (std::size_t j = 0; j < h.vertices.size(); ++j) {
        EXPECT_EQ(j > h.agnostic, h.preserving[j].empty());
        EXPECT_EQ(j < h.agnostic, h.violating[j].empty());
      }
    }
  }
}

TEST(Fronts, SameResultsOnAnyThreadCount) {
  std::mt19937_64 rng(3);
  const test::FrontGraph f = test::randomFrontGraph(rng, 30, 0.2, 40);
  const TradeOffResult one = tradeOffs(f, true, 1), two = tradeOffs(f, true, 2);
  for (std::size_t q = 0; q < f.queries.size(); ++q) {
    const auto paths = [](const QueryTradeOff& t) {
      std::vector<std::vector<std::uint32_t>> out;
      for (const FrontPoint& p : t.hull.vertices) out.push_back(p.path.vertices);
      for (const FrontPoint& p : t.unsupported) out.push_back(p.path.vertices);
      return out;
    };
    EXPECT_EQ(paths(one.queries[q]), paths(two.queries[q]));
    EXPECT_EQ(wholeFront(one.queries[q]), wholeFront(two.queries[q]));
  }
}

TEST(Fronts, BlockedEdgesAreNeverTakenAndCutOffQueriesAreUnsolved) {
  // 0 - 1 - 2 and 0 - 2: block 0-2 and the only way is through 1; block 1-2 too and none.
  const auto graph =
      roadmap::RoadmapGraph::fromEdges(1, {0, 1, 2}, {{0, 1, 1}, {1, 2, 1}, {0, 2, 1}});
  EdgeLabels labels;
  for (int e = 0; e < 3; ++e) labels.append({4, 0, 0, 0, 0}, {});
  const EdgeMeasures m(graph, labels, 0);
  SweepQuery q;
  q.start.connections.push_back({0, {0.0, 0.0, 0.0}, {}, 0, {}, {}});
  q.goal.connections.push_back({2, {0.0, 0.0, 0.0}, {}, 0, {}, {}});
  const std::vector<SweepQuery> queries{q};
  std::vector<std::uint8_t> blocked(3, 0);
  blocked[graph.neighborEdges(0)[1]] = 1;  // vertex 0's second neighbour is 2
  const TradeOffResult r = computeTradeOffs(graph, m, 0, queries, {true, 1}, blocked);
  ASSERT_TRUE(r.queries[0].hull.solved);
  EXPECT_EQ(r.queries[0].hull.vertices[0].path.vertices, (std::vector<std::uint32_t>{0, 1, 2}));
  blocked.assign(3, 1);
  EXPECT_FALSE(computeTradeOffs(graph, m, 0, queries, {true, 1}, blocked).queries[0].hull.solved);
}

}  // namespace
}  // namespace privmap::batch
