// The OMPL baseline (a privacy OptimizationObjective, computeEdgeWeights per weight, PRM's own
// search) against privmap (edges labelled once, privacyCosts of the labels, Dijkstra): the same
// path costs and solvable queries on the same roadmap, the objective's V bit-identical to the
// cached labels, and every weighting paying the visibility of every edge.

#include "privmap/bench/ompl_privacy_baseline.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <random>
#include <string>

#include "../test_support.hpp"
#include "privmap/labels/privacy_cost.hpp"
#include "privmap/roadmap/graph_search.hpp"
#include "privmap/roadmap/state_space.hpp"
#include "tiny_arm.hpp"

namespace privmap::batch {
namespace {

constexpr double kWeights[] = {1.0, 2.0, 10.0, -2.0, -10.0};

using test::TinyArm;

/// V of every edge from the cached labels.
std::vector<double> violations(const roadmap::RoadmapGraph& g, const EdgeLabels& labels,
                               std::uint64_t bundle) {
  std::vector<double> v(g.edgeCount());
  for (std::size_t e = 0; e < g.edgeCount(); ++e)
    v[e] = labels.measuresOf(e, g.length(e), bundle).violation;
  return v;
}

std::optional<std::uint32_t> edgeBetween(const roadmap::RoadmapGraph& g, std::uint32_t u,
                                         std::uint32_t v) {
  const auto nbrs = g.neighbors(u);
  for (std::size_t i = 0; i < nbrs.size(); ++i)
    if (nbrs[i] == v) return g.neighborEdges(u)[i];
  return std::nullopt;
}

TEST(OmplPrivacyBaseline, SameCostsAsPrivmapOnRandomQueries) {
  const TinyArm arm;
  const roadmap::RoadmapGraph g = arm.roadmap(80, 11);
  ASSERT_GT(g.edgeCount(), g.vertexCount());

  // privmap: label once, then per weight a pass of privacyCosts and Dijkstra.
  const EdgeLabels labels = labelRoadmap(g, arm.labeller, 2, {});
  const std::vector<double> v = violations(g, labels, arm.labeller.bundleRays());
  double seen = 0.0;
  for (const double x : v) seen += x;
  ASSERT_GT(seen, 0.0) << "the roadmap should see someone, or every weight is the same";

  // Ten random pairs of distinct vertices of the largest component.
  const roadmap::Components components = roadmap::connectedComponents(g);
  std::vector<std::size_t> sizes(g.vertexCount(), 0);
  for (const std::uint32_t c : components.label) ++sizes[c];
  const auto largest =
      static_cast<std::uint32_t>(std::max_element(sizes.begin(), sizes.end()) - sizes.begin());
  std::vector<std::uint32_t> members;
  for (std::uint32_t u = 0; u < g.vertexCount(); ++u)
    if (components.label[u] == largest) members.push_back(u);
  ASSERT_GE(members.size(), 20u);
  std::mt19937_64 rng(3);
  std::uniform_int_distribution<std::size_t> pick(0, members.size() - 1);
  std::vector<OmplBaselineQuery> queries;
  while (queries.size() < 10) {
    const std::uint32_t s = members[pick(rng)], t = members[pick(rng)];
    if (s != t) queries.push_back({s, t});
  }
  // And, when the roadmap has another component, two queries neither can answer.
  for (std::uint32_t u = 0; u < g.vertexCount() && queries.size() < 12; ++u)
    if (components.label[u] != largest) queries.push_back({members[queries.size()], u});

  const auto baseline = runOmplPrivacyBaseline(g, arm.checker, arm.labeller, kWeights, queries);
  ASSERT_EQ(baseline.size(), std::size(kWeights));

  roadmap::ShortestPathSearch search(g);
  std::vector<double> lengths(g.edgeCount()), costs(g.edgeCount());
  for (std::size_t e = 0; e < g.edgeCount(); ++e) lengths[e] = g.length(e);
  for (std::size_t k = 0; k < std::size(kWeights); ++k) {
    const double w = kWeights[k];
    const OmplBaselineWeight& r = baseline[k];
    SCOPED_TRACE("w = " + std::to_string(w));
    EXPECT_EQ(r.weight, w);
    EXPECT_GE(r.motion_cost_calls, g.edgeCount()) << "each weighting labels every edge again";
    EXPECT_GE(r.weighting_seconds, 0.0);
    EXPECT_GE(r.search_seconds, 0.0);
    ASSERT_EQ(r.found.size(), queries.size());
    ASSERT_EQ(r.cost.size(), queries.size());
    ASSERT_EQ(r.paths.size(), queries.size());
    RecordProperty("w" + std::to_string(k) + "_weighting_s", std::to_string(r.weighting_seconds));
    RecordProperty("w" + std::to_string(k) + "_search_s", std::to_string(r.search_seconds));

    batch::privacyCosts(w, lengths, v, costs);
    for (std::size_t i = 0; i < queries.size(); ++i) {
      SCOPED_TRACE("query " + std::to_string(i));
      const roadmap::SearchLink start[] = {{queries[i].start, 0.0}};
      const roadmap::SearchLink goal[] = {{queries[i].goal, 0.0}};
      const roadmap::PathResult p = search.search(costs, start, goal);
      ASSERT_EQ(r.found[i], p.found);
      if (!p.found) {
        EXPECT_TRUE(r.paths[i].empty());
        continue;
      }
      EXPECT_NEAR(r.cost[i], p.cost, 1e-9 * std::max(1.0, p.cost));

      // OMPL's path is a roadmap path start → goal, and its cost is privmap's cost of those
      // very edges to the bit: the objective's V equals the cached label's.
      const auto& path = r.paths[i];
      ASSERT_GE(path.size(), 2u);
      EXPECT_EQ(path.front(), queries[i].start);
      EXPECT_EQ(path.back(), queries[i].goal);
      double along = 0.0;
      for (std::size_t j = 1; j < path.size(); ++j) {
        const auto e = edgeBetween(g, path[j - 1], path[j]);
        ASSERT_TRUE(e) << path[j - 1] << " - " << path[j] << " is not a roadmap edge";
        along += costs[*e];
      }
      EXPECT_EQ(r.cost[i], along);
    }
  }
}

TEST(OmplPrivacyBaseline, QueriesAcrossComponentsAndToThemselves) {
  const TinyArm arm;
  // Two components of two vertices each, by hand.
  const std::vector<double> states = {0.0, 0.0, 0.3, 0.1, 1.2, 1.0, 1.4, 1.3};
  const auto dist = [&](std::size_t a, std::size_t b) {
    return roadmap::euclideanDistance({states.data() + 2 * a, 2}, {states.data() + 2 * b, 2});
  };
  const auto g =
      roadmap::RoadmapGraph::fromEdges(2, states, {{0, 1, dist(0, 1)}, {2, 3, dist(2, 3)}});
  const std::vector<OmplBaselineQuery> queries = {{0, 3}, {1, 0}, {2, 2}, {3, 2}};
  const auto r =
      runOmplPrivacyBaseline(g, arm.checker, arm.labeller, std::vector<double>{2.0}, queries);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0].found, (std::vector<bool>{false, true, true, true}));
  EXPECT_TRUE(r[0].paths[0].empty());
  EXPECT_EQ(r[0].paths[1], (std::vector<std::uint32_t>{1, 0}));
  EXPECT_EQ(r[0].paths[2], (std::vector<std::uint32_t>{2}));
  EXPECT_EQ(r[0].cost[2], 0.0);
  EXPECT_EQ(r[0].paths[3], (std::vector<std::uint32_t>{3, 2}));
  EXPECT_EQ(r[0].motion_cost_calls, 2u);

  // Each cost is the objective's motion cost of that edge, walked source → target.
  const PrivacyObjective objective(arm.si, arm.labeller, 2.0);
  const auto a = arm.state({states.data(), 2}), b = arm.state({states.data() + 2, 2});
  EXPECT_EQ(r[0].cost[1], objective.motionCost(a.get(), b.get()).value());
  EXPECT_EQ(objective.motionCostCalls(), 1u);
  EXPECT_EQ(objective.stateCost(a.get()).value(), 0.0);
}

TEST(OmplPrivacyBaseline, RefusesBadInput) {
  const TinyArm arm;
  const auto g = roadmap::RoadmapGraph::fromEdges(2, {0.0, 0.0, 0.3, 0.1}, {{0, 1, 0.1}});
  const std::vector<OmplBaselineQuery> out_of_range = {{0, 2}};
  EXPECT_THROW(
      runOmplPrivacyBaseline(g, arm.checker, arm.labeller, std::vector<double>{2.0}, out_of_range),
      std::invalid_argument);
  const std::vector<OmplBaselineQuery> fine = {{0, 1}};
  test::expectInputError(
      [&] { runOmplPrivacyBaseline(g, arm.checker, arm.labeller, std::vector<double>{0.5}, fine); },
      {"weights", "0.5"});
  const auto twins = roadmap::RoadmapGraph::fromEdges(2, {0.2, 0.1, 0.2, 0.1}, {{0, 1, 0.0}});
  EXPECT_THROW(
      runOmplPrivacyBaseline(twins, arm.checker, arm.labeller, std::vector<double>{2.0}, fine),
      std::invalid_argument);
}

}  // namespace
}  // namespace privmap::batch
