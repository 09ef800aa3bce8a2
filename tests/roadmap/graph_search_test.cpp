// Uniform cost search on the roadmap, cross-checked against brute-force enumeration of simple
// paths on small random graphs, against Floyd–Warshall on lengths, and against itself (reused
// versus fresh); plus the edge cases of links: none, shared, repeated, blocked; and the
// generalisations: one-to-all searches, A* with a heuristic, lexicographic cost pairs.

#include "privmap/roadmap/graph_search.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <random>
#include <string>
#include <tuple>

#include "privmap/labels/privacy_cost.hpp"
#include "privmap/roadmap/bidirectional_search.hpp"
#include "privmap/roadmap/state_space.hpp"

namespace privmap::roadmap {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// A random 1-D graph on n vertices, each pair joined with probability p.
RoadmapGraph randomGraph(std::mt19937_64& rng, std::size_t n, double p) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<double> states(n);
  std::vector<RoadmapGraph::Edge> edges;
  for (std::size_t a = 0; a < n; ++a) {
    states[a] = static_cast<double>(a);
    for (std::size_t b = a + 1; b < n; ++b)
      if (unit(rng) < p)
        edges.push_back(
            {static_cast<std::uint32_t>(b), static_cast<std::uint32_t>(a), 0.1 + 2.0 * unit(rng)});
  }
  std::shuffle(edges.begin(), edges.end(), rng);
  return RoadmapGraph::fromEdges(1, std::move(states), std::move(edges));
}

std::vector<double> lengthCosts(const RoadmapGraph& g) {
  std::vector<double> costs(g.edgeCount());
  for (std::size_t e = 0; e < g.edgeCount(); ++e) costs[e] = g.length(e);
  return costs;
}

/// The edge id joining u and v, or none.
std::optional<std::uint32_t> edgeBetween(const RoadmapGraph& g, std::uint32_t u, std::uint32_t v) {
  const auto nbrs = g.neighbors(u);
  for (std::size_t i = 0; i < nbrs.size(); ++i)
    if (nbrs[i] == v) return g.neighborEdges(u)[i];
  return std::nullopt;
}

/// The cheapest start link + simple path + goal link, by enumerating every simple path.
double bruteForce(const RoadmapGraph& g, std::span<const double> costs,
                  std::span<const SearchLink> start, std::span<const SearchLink> goal) {
  double best = kInf;
  std::vector<bool> on_path(g.vertexCount(), false);
  const auto visit = [&](const auto& self, std::uint32_t v, double cost) -> void {
    for (const SearchLink& l : goal)
      if (l.vertex == v) best = std::min(best, cost + l.cost);
    on_path[v] = true;
    const auto nbrs = g.neighbors(v);
    for (std::size_t i = 0; i < nbrs.size(); ++i)
      if (!on_path[nbrs[i]]) self(self, nbrs[i], cost + costs[g.neighborEdges(v)[i]]);
    on_path[v] = false;
  };
  for (const SearchLink& l : start) visit(visit, l.vertex, l.cost);
  return best;
}

/// The returned path is a simple walk on the roadmap from a start link to a goal link whose
/// edges and links add up to the reported cost.
void expectConsistent(const RoadmapGraph& g, std::span<const double> costs,
                      std::span<const SearchLink> start, std::span<const SearchLink> goal,
                      const PathResult& r) {
  ASSERT_TRUE(r.found);
  ASSERT_LT(r.start_link, start.size());
  ASSERT_LT(r.goal_link, goal.size());
  ASSERT_FALSE(r.vertices.empty());
  ASSERT_EQ(r.edges.size(), r.vertices.size() - 1);
  EXPECT_EQ(r.vertices.front(), start[r.start_link].vertex);
  EXPECT_EQ(r.vertices.back(), goal[r.goal_link].vertex);
  double sum = start[r.start_link].cost;
  for (std::size_t k = 0; k < r.edges.size(); ++k) {
    const auto e = edgeBetween(g, r.vertices[k], r.vertices[k + 1]);
    ASSERT_TRUE(e.has_value()) << r.vertices[k] << " and " << r.vertices[k + 1] << " not adjacent";
    EXPECT_EQ(*e, r.edges[k]);
    sum += costs[r.edges[k]];
  }
  sum += goal[r.goal_link].cost;
  EXPECT_NEAR(sum, r.cost, 1e-12 * std::max(1.0, r.cost));
  std::vector<std::uint32_t> sorted = r.vertices;
  std::sort(sorted.begin(), sorted.end());
  EXPECT_EQ(std::adjacent_find(sorted.begin(), sorted.end()), sorted.end()) << "not simple";
}

std::vector<SearchLink> randomLinks(std::mt19937_64& rng, std::size_t n, std::size_t count) {
  std::uniform_int_distribution<std::uint32_t> vertex(0, static_cast<std::uint32_t>(n - 1));
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<SearchLink> links(count);
  for (SearchLink& l : links) l = {vertex(rng), unit(rng) < 0.2 ? 0.0 : 2.0 * unit(rng)};
  return links;
}

void expectSameResult(const PathResult& a, const PathResult& b) {
  EXPECT_EQ(a.found, b.found);
  EXPECT_EQ(a.cost, b.cost);
  EXPECT_EQ(a.start_link, b.start_link);
  EXPECT_EQ(a.goal_link, b.goal_link);
  EXPECT_EQ(a.vertices, b.vertices);
  EXPECT_EQ(a.edges, b.edges);
  EXPECT_EQ(a.settled, b.settled);
}

/// The point-to-point searches: Dijkstra's (and A*'s) and the bidirectional search the sweeps
/// use (called without a bound here: bidirectional Dijkstra) meet the same contract.
template <class Search>
class PointToPointSearch : public ::testing::Test {};
using PointToPointSearches = ::testing::Types<ShortestPathSearch, BidirectionalSearch>;
TYPED_TEST_SUITE(PointToPointSearch, PointToPointSearches);

TYPED_TEST(PointToPointSearch, MatchesBruteForceOnRandomGraphs) {
  std::mt19937_64 rng(2023);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::size_t found = 0;
  for (int trial = 0; trial < 200; ++trial) {
    SCOPED_TRACE("trial " + std::to_string(trial));
    const std::size_t n = 6 + static_cast<std::size_t>(trial % 4);
    const RoadmapGraph g = randomGraph(rng, n, 0.2 + 0.4 * unit(rng));
    // Some trials use small integer costs (and zeros) so that ties are common.
    const bool integral = trial % 5 == 0;
    std::vector<double> costs(g.edgeCount());
    for (double& c : costs) c = integral ? std::floor(4.0 * unit(rng)) : 3.0 * unit(rng);
    const auto start = randomLinks(rng, n, trial % 7 == 0 ? 0 : 1 + trial % 3);
    const auto goal = randomLinks(rng, n, trial % 11 == 0 ? 0 : 1 + (trial / 3) % 3);

    TypeParam search(g);
    const PathResult r = search.search(costs, start, goal);
    const double expected = bruteForce(g, costs, start, goal);
    if (expected == kInf) {
      EXPECT_FALSE(r.found);
      continue;
    }
    ++found;
    EXPECT_NEAR(r.cost, expected, 1e-12 * std::max(1.0, expected));
    expectConsistent(g, costs, start, goal, r);
    expectSameResult(search.search(costs, start, goal), r);  // deterministic on repeat
  }
  EXPECT_GT(found, 100u);  // the trials mostly have paths: the cross-check is not vacuous
}

TYPED_TEST(PointToPointSearch, NotFoundWhenDisconnectedOrWithoutLinks) {
  // 0 - 1 - 2     3 - 4     5 alone
  const RoadmapGraph g =
      RoadmapGraph::fromEdges(1, {0, 1, 2, 3, 4, 5}, {{0, 1, 1.0}, {1, 2, 1.0}, {3, 4, 1.0}});
  const std::vector<double> costs = lengthCosts(g);
  TypeParam search(g);
  const std::vector<SearchLink> s0 = {{0, 0.0}}, g4 = {{4, 0.0}}, g5 = {{5, 0.0}}, none;
  EXPECT_FALSE(search.search(costs, s0, g4).found);
  EXPECT_FALSE(search.search(costs, s0, g5).found);
  EXPECT_FALSE(search.search(costs, none, g4).found);
  EXPECT_FALSE(search.search(costs, s0, none).found);
  EXPECT_FALSE(search.search(costs, none, none).found);
  // The same searcher still answers connected queries afterwards.
  const std::vector<SearchLink> g2 = {{2, 0.5}};
  const PathResult r = search.search(costs, s0, g2);
  ASSERT_TRUE(r.found);
  EXPECT_EQ(r.cost, 2.5);
  EXPECT_EQ(r.vertices, (std::vector<std::uint32_t>{0, 1, 2}));
  // A graph without vertices or edges.
  const RoadmapGraph empty = RoadmapGraph::fromEdges(1, {}, {});
  TypeParam on_empty(empty);
  EXPECT_FALSE(on_empty.search({}, none, none).found);
}

TYPED_TEST(PointToPointSearch, SharedStartAndGoalVertex) {
  const RoadmapGraph g = RoadmapGraph::fromEdges(1, {0, 1, 2, 3}, {{0, 1, 1.0}, {1, 2, 1.0}});
  const std::vector<double> costs = lengthCosts(g);
  TypeParam search(g);
  {
    const std::vector<SearchLink> start = {{3, 0.5}}, goal = {{3, 0.25}};
    const PathResult r = search.search(costs, start, goal);
    ASSERT_TRUE(r.found);
    EXPECT_EQ(r.cost, 0.75);
    EXPECT_EQ(r.vertices, (std::vector<std::uint32_t>{3}));
    EXPECT_TRUE(r.edges.empty());
  }
  {
    // The query-vertices mode with s == g.
    const std::vector<SearchLink> start = {{1, 0.0}}, goal = {{1, 0.0}};
    const PathResult r = search.search(costs, start, goal);
    ASSERT_TRUE(r.found);
    EXPECT_EQ(r.cost, 0.0);
    EXPECT_EQ(r.vertices, (std::vector<std::uint32_t>{1}));
  }
  {
    // A shared vertex does not win when it is dearer than going round through the roadmap.
    const std::vector<SearchLink> start = {{0, 5.0}, {1, 0.0}}, goal = {{0, 0.0}};
    const PathResult r = search.search(costs, start, goal);
    ASSERT_TRUE(r.found);
    EXPECT_EQ(r.cost, 1.0);
    EXPECT_EQ(r.start_link, 1u);
    EXPECT_EQ(r.vertices, (std::vector<std::uint32_t>{1, 0}));
    EXPECT_EQ(r.edges, (std::vector<std::uint32_t>{0}));
  }
}

TYPED_TEST(PointToPointSearch, RepeatedLinksTakeTheCheapestLowestIndex) {
  const RoadmapGraph g = RoadmapGraph::fromEdges(1, {0, 1, 2}, {{0, 1, 1.0}, {1, 2, 1.0}});
  const std::vector<double> costs = lengthCosts(g);
  TypeParam search(g);
  const std::vector<SearchLink> start = {{0, 1.0}, {0, 0.5}, {0, 0.5}, {2, 9.0}};
  const std::vector<SearchLink> goal = {{2, 0.75}, {2, 0.25}, {2, 0.25}};
  const PathResult r = search.search(costs, start, goal);
  ASSERT_TRUE(r.found);
  EXPECT_EQ(r.cost, 2.75);
  EXPECT_EQ(r.start_link, 1u);
  EXPECT_EQ(r.goal_link, 1u);
  EXPECT_EQ(r.vertices, (std::vector<std::uint32_t>{0, 1, 2}));
  EXPECT_EQ(r.edges, (std::vector<std::uint32_t>{0, 1}));
}

TYPED_TEST(PointToPointSearch, BlockedEdgesAndLinksAreNeverUsed) {
  // 0 - 1 - 3 and 0 - 2 - 3; blocking 1-3 forces the route through 2.
  const RoadmapGraph g = RoadmapGraph::fromEdges(
      1, {0, 1, 2, 3}, {{0, 1, 1.0}, {1, 3, 1.0}, {0, 2, 2.0}, {2, 3, 2.0}});
  std::vector<double> costs = lengthCosts(g);
  TypeParam search(g);
  const std::vector<SearchLink> start = {{0, 0.0}}, goal = {{3, 0.0}};
  EXPECT_EQ(search.search(costs, start, goal).vertices, (std::vector<std::uint32_t>{0, 1, 3}));
  costs[*edgeBetween(g, 1, 3)] = kInf;
  const PathResult r = search.search(costs, start, goal);
  EXPECT_EQ(r.vertices, (std::vector<std::uint32_t>{0, 2, 3}));
  EXPECT_EQ(r.cost, 4.0);
  costs[*edgeBetween(g, 2, 3)] = kInf;
  EXPECT_FALSE(search.search(costs, start, goal).found);
  const std::vector<SearchLink> blocked = {{3, kInf}};
  EXPECT_FALSE(search.search(lengthCosts(g), start, blocked).found);
  EXPECT_FALSE(search.search(lengthCosts(g), blocked, goal).found);
}

TYPED_TEST(PointToPointSearch, ReuseGivesTheSameResultsAsFreshSearches) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const RoadmapGraph g = randomGraph(rng, 40, 0.08);
  TypeParam reused(g);
  std::size_t found = 0;
  for (int k = 0; k < 300; ++k) {
    SCOPED_TRACE("search " + std::to_string(k));
    std::vector<double> costs(g.edgeCount());
    for (double& c : costs) c = k % 3 == 0 ? std::floor(3.0 * unit(rng)) : unit(rng);
    const auto start = randomLinks(rng, 40, 1 + k % 4);
    const auto goal = randomLinks(rng, 40, 1 + k % 5);
    const PathResult r = reused.search(costs, start, goal);
    TypeParam fresh(g);
    expectSameResult(r, fresh.search(costs, start, goal));
    if (r.found) {
      ++found;
      expectConsistent(g, costs, start, goal, r);
    }
  }
  EXPECT_GT(found, 150u);
}

TYPED_TEST(PointToPointSearch, LengthCostsGiveShortestPaths) {
  {
    // A 6x6 unit grid: corner to corner is 10 long, through 11 vertices.
    std::vector<double> states;
    std::vector<RoadmapGraph::Edge> edges;
    const auto id = [](int x, int y) { return static_cast<std::uint32_t>(6 * y + x); };
    for (int y = 0; y < 6; ++y)
      for (int x = 0; x < 6; ++x) {
        states.push_back(id(x, y));
        if (x + 1 < 6) edges.push_back({id(x, y), id(x + 1, y), 1.0});
        if (y + 1 < 6) edges.push_back({id(x, y), id(x, y + 1), 1.0});
      }
    const RoadmapGraph g = RoadmapGraph::fromEdges(1, std::move(states), std::move(edges));
    const std::vector<SearchLink> start = {{id(0, 0), 0.0}}, goal = {{id(5, 5), 0.0}};
    const PathResult r = TypeParam(g).search(lengthCosts(g), start, goal);
    ASSERT_TRUE(r.found);
    EXPECT_EQ(r.cost, 10.0);
    EXPECT_EQ(r.vertices.size(), 11u);
  }
  // All pairs on a random graph against Floyd–Warshall, with privacyCost(1, ·) as the costs.
  std::mt19937_64 rng(5);
  const std::size_t n = 30;
  const RoadmapGraph g = randomGraph(rng, n, 0.12);
  const std::vector<double> lengths = lengthCosts(g);
  std::vector<double> violations(g.edgeCount(), 0.0), costs(g.edgeCount());
  for (std::size_t e = 0; e < g.edgeCount(); ++e) violations[e] = 0.5 * g.length(e);
  batch::privacyCosts(1.0, lengths, violations, costs);
  std::vector<double> d(n * n, kInf);
  for (std::size_t v = 0; v < n; ++v) {
    d[v * n + v] = 0.0;
    for (std::size_t i = 0; i < g.degree(v); ++i)
      d[v * n + g.neighbors(v)[i]] = g.neighborLengths(v)[i];
  }
  for (std::size_t k = 0; k < n; ++k)
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < n; ++j)
        d[i * n + j] = std::min(d[i * n + j], d[i * n + k] + d[k * n + j]);
  TypeParam search(g);
  for (std::uint32_t s = 0; s < n; ++s)
    for (std::uint32_t t = 0; t < n; ++t) {
      const std::vector<SearchLink> start = {{s, 0.0}}, goal = {{t, 0.0}};
      const PathResult r = search.search(costs, start, goal);
      ASSERT_EQ(r.found, d[s * n + t] != kInf) << s << " -> " << t;
      if (r.found) {
        EXPECT_NEAR(r.cost, d[s * n + t], 1e-12 * std::max(1.0, r.cost));
      }
    }
}

TYPED_TEST(PointToPointSearch, PrivacyWeightsChooseTheirRoutes) {
  // Two routes 0 -> 3: through 1 (short, 2 x 1.0) and through 2 (long, 2 x 1.5). Whichever
  // route is seen by the camera, a preserving weight avoids it and a violating one seeks it.
  const RoadmapGraph g = RoadmapGraph::fromEdges(
      1, {0, 1, 2, 3}, {{0, 1, 1.0}, {1, 3, 1.0}, {0, 2, 1.5}, {2, 3, 1.5}});
  const std::vector<double> lengths = lengthCosts(g);
  const std::vector<std::uint32_t> short_route = {0, 1, 3}, long_route = {0, 2, 3};
  const std::vector<SearchLink> start = {{0, 0.0}}, goal = {{3, 0.0}};
  TypeParam search(g);
  for (const bool short_is_seen : {true, false}) {
    std::vector<double> violations(g.edgeCount(), 0.0), costs(g.edgeCount());
    for (std::size_t e = 0; e < g.edgeCount(); ++e)
      if ((g.length(e) == 1.0) == short_is_seen) violations[e] = g.length(e);
    const auto& seen = short_is_seen ? short_route : long_route;
    const auto& unseen = short_is_seen ? long_route : short_route;
    for (const double w : {1.0, -1.0, 2.0, 5.0, -2.0, -5.0}) {
      SCOPED_TRACE("w=" + std::to_string(w) + (short_is_seen ? ", short seen" : ", long seen"));
      batch::privacyCosts(w, lengths, violations, costs);
      const PathResult r = search.search(costs, start, goal);
      ASSERT_TRUE(r.found);
      EXPECT_EQ(r.vertices, std::abs(w) == 1.0 ? short_route : w > 1.0 ? unseen : seen);
    }
  }
}

TEST(ShortestPathSearch, SearchAllGivesEveryPointToPointCost) {
  std::mt19937_64 rng(41);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < 40; ++trial) {
    const RoadmapGraph g = randomGraph(rng, 12, 0.25);
    std::vector<double> costs(g.edgeCount());
    for (double& c : costs) c = unit(rng);
    const auto sources = randomLinks(rng, 12, 1 + trial % 3);
    ShortestPathSearch all(g), one(g);
    all.searchAll([&](std::uint32_t e) { return costs[e]; }, sources);
    for (std::uint32_t v = 0; v < 12; ++v) {
      const std::vector<SearchLink> to_v = {{v, 0.0}};
      const PathResult r = one.search(costs, sources, to_v);
      ASSERT_EQ(r.found, all.distance(v) < kInf) << "vertex " << v;
      if (!r.found) continue;
      EXPECT_EQ(all.distance(v), r.cost);
      // The path back to the source adds up to the distance.
      std::vector<std::uint32_t> vertices, edges;
      const std::uint32_t link = all.pathToSource(v, vertices, edges);
      double sum = sources[link].cost;
      for (const std::uint32_t e : edges) sum += costs[e];
      EXPECT_NEAR(sum, all.distance(v), 1e-12);
      EXPECT_EQ(vertices.front(), v);
      EXPECT_EQ(vertices.back(), sources[link].vertex);
    }
  }
}

TEST(ShortestPathSearch, AStarWithExactBoundsFindsDijkstrasCostSettlingLess) {
  std::mt19937_64 rng(43);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::size_t settled_dijkstra = 0, settled_astar = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const RoadmapGraph g = randomGraph(rng, 30, 0.15);
    std::vector<double> costs(g.edgeCount());
    for (double& c : costs) c = unit(rng);
    const auto start = randomLinks(rng, 30, 1 + trial % 2), goal = randomLinks(rng, 30, 2);
    ShortestPathSearch back(g), forward(g);
    back.searchAll([&](std::uint32_t e) { return costs[e]; }, goal);  // exact cost to the goal
    const PathResult dijkstra = forward.search(costs, start, goal);
    const PathResult astar =
        forward.search([&](std::uint32_t e) { return costs[e]; }, start, goal,
                       [&](std::uint32_t v) { return 0.999 * back.distance(v); });
    ASSERT_EQ(astar.found, dijkstra.found);
    if (!astar.found) continue;
    EXPECT_NEAR(astar.cost, dijkstra.cost, 1e-12);
    expectConsistent(g, costs, start, goal, astar);
    settled_dijkstra += dijkstra.settled;
    settled_astar += astar.settled;
  }
  EXPECT_LT(2 * settled_astar, settled_dijkstra);
}

TEST(ShortestPathSearch, LexicographicPairsTakeTheLeastSecondAmongTheLeastFirst) {
  // 0 → 3 three ways: via 1 (first 1, second 5), via 2 (first 1, second 2), direct (first 2,
  // second 0). The first objective ties between the two detours; the second decides.
  const RoadmapGraph g = RoadmapGraph::fromEdges(
      1, {0, 1, 2, 3}, {{0, 1, 1.0}, {1, 3, 1.0}, {0, 2, 1.0}, {2, 3, 1.0}, {0, 3, 1.0}});
  std::vector<CostPair> costs(g.edgeCount());
  const auto set = [&](std::uint32_t a, std::uint32_t b, CostPair c) {
    for (std::size_t i = 0; i < g.neighbors(a).size(); ++i)
      if (g.neighbors(a)[i] == b) costs[g.neighborEdges(a)[i]] = c;
  };
  set(0, 1, {0.5, 2.5});
  set(1, 3, {0.5, 2.5});
  set(0, 2, {0.5, 1.0});
  set(2, 3, {0.5, 1.0});
  set(0, 3, {2.0, 0.0});
  BasicShortestPathSearch<CostPair> search(g);
  const std::vector<BasicSearchLink<CostPair>> start = {{0, {}}}, goal = {{3, {}}};
  const auto r = search.search(costs, start, goal);
  ASSERT_TRUE(r.found);
  EXPECT_EQ(r.vertices, (std::vector<std::uint32_t>{0, 2, 3}));
  EXPECT_EQ(r.cost, (CostPair{1.0, 2.0}));
  for (auto& c : costs) std::swap(c.first, c.second);  // the second objective first
  EXPECT_EQ(search.search(costs, start, goal).vertices, (std::vector<std::uint32_t>{0, 3}));
}

/// A random geometric graph as a roadmap is: n points in the unit cube of R^d, each joined to
/// its k nearest, edges as long as the straight line.
RoadmapGraph geometricGraph(std::mt19937_64& rng, std::size_t n, std::size_t d, std::size_t k) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<double> states(n * d);
  for (double& x : states) x = unit(rng);
  const auto point = [&](std::size_t v) { return std::span<const double>(&states[v * d], d); };
  std::vector<RoadmapGraph::Edge> edges;
  std::vector<std::pair<double, std::uint32_t>> near(n);
  for (std::size_t a = 0; a < n; ++a) {
    for (std::size_t b = 0; b < n; ++b)
      near[b] = {euclideanDistance(point(a), point(b)), static_cast<std::uint32_t>(b)};
    std::partial_sort(near.begin(), near.begin() + static_cast<std::ptrdiff_t>(k + 1), near.end());
    for (std::size_t i = 1; i <= k; ++i)
      if (near[i].second > a || std::none_of(edges.begin(), edges.end(), [&](const auto& e) {
            return e.a == near[i].second && e.b == a;
          }))
        edges.push_back({static_cast<std::uint32_t>(a), near[i].second, near[i].first});
  }
  // Keep one edge per pair whichever end found it.
  for (auto& e : edges)
    if (e.a > e.b) std::swap(e.a, e.b);
  std::sort(edges.begin(), edges.end(),
            [](const auto& x, const auto& y) { return std::tie(x.a, x.b) < std::tie(y.a, y.b); });
  edges.erase(std::unique(edges.begin(), edges.end(),
                          [](const auto& x, const auto& y) { return x.a == y.a && x.b == y.b; }),
              edges.end());
  return RoadmapGraph::fromEdges(d, std::move(states), std::move(edges));
}

/// Straight links from configuration q to its `count` nearest vertices, costed by weight w with
/// a random seen share, as a sweep's query ends are.
std::vector<SearchLink> straightLinks(std::mt19937_64& rng, const RoadmapGraph& g,
                                      std::span<const double> q, std::size_t count, double w) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<std::pair<double, std::uint32_t>> near;
  for (std::uint32_t v = 0; v < g.vertexCount(); ++v)
    near.push_back({euclideanDistance(q, g.state(v)), v});
  std::sort(near.begin(), near.end());
  std::vector<SearchLink> links;
  for (std::size_t i = 0; i < count; ++i) {
    const double seen = unit(rng) < 0.5 ? 0.0 : unit(rng) * near[i].first;
    links.push_back({near[i].second, batch::privacyCost(w, near[i].first, seen)});
  }
  return links;
}

TEST(BidirectionalSearch, FindsDijkstrasPathsAndCostsBitForBitSettlingLess) {
  std::mt19937_64 rng(59);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::size_t settled_dijkstra = 0, settled_bidirectional = 0, compared = 0;
  for (const std::size_t d : {2u, 4u, 7u}) {
    const RoadmapGraph g = geometricGraph(rng, 400, d, 8);
    // Seen stretches in clumps, as a camera's view makes them: a random half-space is seen.
    std::vector<double> lengths = lengthCosts(g), violations(g.edgeCount()), costs(g.edgeCount());
    for (std::size_t e = 0; e < g.edgeCount(); ++e)
      violations[e] =
          g.state(g.source(e))[0] + g.state(g.target(e))[0] > 1.0 ? g.length(e) * unit(rng) : 0.0;
    ShortestPathSearch dijkstra(g);
    BidirectionalSearch bidirectional(g);
    for (const double w : {1.0, 2.0, 5.0, 10.0, -2.0, -5.0, -10.0, 1e3, -1e3}) {
      batch::privacyCosts(w, lengths, violations, costs);
      for (int query = 0; query < 15; ++query) {
        SCOPED_TRACE("d=" + std::to_string(d) + " w=" + std::to_string(w) + " query " +
                     std::to_string(query));
        std::vector<double> from(d), to(d);
        for (double& x : from) x = unit(rng);
        for (double& x : to) x = unit(rng);
        const auto start = straightLinks(rng, g, from, 1 + query % 5, w);
        const auto goal = straightLinks(rng, g, to, 1 + query % 3, w);
        const StraightLineBound bound{from, to, 1.0 / std::abs(w)};
        const PathResult expected = dijkstra.search(costs, start, goal);
        const PathResult found = bidirectional.search(costs, start, goal, &bound);
        ASSERT_EQ(found.found, expected.found);
        if (!found.found) continue;
        EXPECT_EQ(found.cost, expected.cost);
        EXPECT_EQ(found.vertices, expected.vertices);
        EXPECT_EQ(found.start_link, expected.start_link);
        EXPECT_EQ(found.goal_link, expected.goal_link);
        expectConsistent(g, costs, start, goal, found);
        // Unsteered, it finds the same path too.
        EXPECT_EQ(bidirectional.search(costs, start, goal).vertices, expected.vertices);
        settled_dijkstra += expected.settled;
        settled_bidirectional += found.settled;
        ++compared;
      }
    }
  }
  EXPECT_GT(compared, 350u);
  RecordProperty("settled_ratio", std::to_string(static_cast<double>(settled_dijkstra) /
                                                 static_cast<double>(settled_bidirectional)));
  EXPECT_LT(2 * settled_bidirectional, settled_dijkstra);
}

TEST(BidirectionalSearch, RejectsABoundOfTheWrongDimension) {
  const RoadmapGraph g = RoadmapGraph::fromEdges(2, {0, 0, 1, 0}, {{0, 1, 1.0}});
  BidirectionalSearch search(g);
  const std::vector<double> costs = {1.0}, plane = {0.5, 0.5}, line = {0.5};
  const std::vector<SearchLink> start = {{0, 0.0}}, goal = {{1, 0.0}};
  const StraightLineBound right{plane, plane, 1.0}, wrong{plane, line, 1.0};
  EXPECT_TRUE(search.search(costs, start, goal, &right).found);
  EXPECT_THROW(search.search(costs, start, goal, &wrong), std::invalid_argument);
}

TYPED_TEST(PointToPointSearch, RejectsBadArguments) {
  const RoadmapGraph g = RoadmapGraph::fromEdges(1, {0, 1}, {{0, 1, 1.0}});
  TypeParam search(g);
  const std::vector<double> costs = {1.0}, too_many = {1.0, 2.0};
  const std::vector<SearchLink> ok = {{0, 0.0}}, out_of_range = {{2, 0.0}};
  EXPECT_THROW(search.search(too_many, ok, ok), std::invalid_argument);
  EXPECT_THROW(search.search(costs, out_of_range, ok), std::invalid_argument);
  EXPECT_THROW(search.search(costs, ok, out_of_range), std::invalid_argument);
  EXPECT_TRUE(search.search(costs, ok, ok).found);
}

}  // namespace
}  // namespace privmap::roadmap
