// PRM* roadmaps: the neighbour rule, motion checks, both builders, determinism.

#include "privmap/roadmap/roadmap_builder.hpp"

#include <gtest/gtest.h>
#include <ompl/base/ScopedState.h>

#include <algorithm>
#include <random>
#include <set>

#include "privmap/roadmap/connection_strategy.hpp"
#include "privmap/roadmap/nearest_neighbors.hpp"
#include "privmap/roadmap/ompl_adapters.hpp"
#include "privmap/roadmap/roadmap_queries.hpp"
#include "privmap/roadmap/sampling.hpp"
#include "privmap/roadmap/state_space.hpp"
#include "two_link_world.hpp"

namespace privmap::roadmap {
namespace {

const ContentHash kHash{0x0123456789abcdefULL, 0xfedcba9876543210ULL};

std::vector<double> v(std::initializer_list<double> x) { return x; }

BuildResult build(const ConfigurationChecker& checker, std::size_t n, BuilderKind kind,
                  std::size_t threads = 2, std::uint64_t seed = 7) {
  RoadmapSettings s;
  s.vertices = n;
  s.builder = kind;
  s.threads = threads;
  s.seed = seed;
  return buildRoadmap(checker, s, kHash);
}

/// Brute-force k nearest of vertex v among `candidates` (indices), by (distance, index).
std::vector<std::uint32_t> bruteNearest(const RoadmapGraph& g, std::size_t v, std::size_t k,
                                        std::size_t candidates) {
  std::vector<std::pair<double, std::uint32_t>> all;
  for (std::size_t u = 0; u < candidates; ++u)
    if (u != v)
      all.push_back({euclideanDistance(g.state(v), g.state(u)), static_cast<std::uint32_t>(u)});
  std::sort(all.begin(), all.end());
  std::vector<std::uint32_t> out;
  for (std::size_t i = 0; i < std::min(k, all.size()); ++i) out.push_back(all[i].second);
  return out;
}

bool hasEdge(const RoadmapGraph& g, std::uint32_t a, std::uint32_t b) {
  const auto n = g.neighbors(a);
  return std::binary_search(n.begin(), n.end(), b);
}

/// Every stored edge, rechecked independently at half the build resolution.
void expectEdgesValidAtHalfResolution(const ConfigurationChecker& checker, const RoadmapGraph& g,
                                      double resolution, std::size_t sample) {
  MotionWorkspace ws(checker);
  std::mt19937_64 rng(3);
  const std::size_t count = std::min(sample, g.edgeCount());
  std::vector<std::size_t> edges(g.edgeCount());
  for (std::size_t e = 0; e < edges.size(); ++e) edges[e] = e;
  std::shuffle(edges.begin(), edges.end(), rng);
  for (std::size_t i = 0; i < count; ++i) {
    const std::size_t e = edges[i];
    const auto a = g.state(g.source(e)), b = g.state(g.target(e));
    // Independent of motionValid's ordering: a plain walk at spacing <= resolution / 2.
    const double length = euclideanDistance(a, b);
    EXPECT_EQ(length, g.length(e));
    const auto steps = static_cast<std::size_t>(std::ceil(length / (0.5 * resolution)));
    std::vector<double> q(g.dimension());
    for (std::size_t s = 0; s <= steps; ++s) {
      interpolate(a, b, steps ? static_cast<double>(s) / static_cast<double>(steps) : 0.0, q);
      ASSERT_TRUE(checker.isValid(q, ws.checker))
          << "edge " << e << " invalid at step " << s << "/" << steps;
    }
  }
}

TEST(KStarRule, MatchesOmplsFormula) {
  // OMPL's KStarStrategy: ceil((e + e/d) * log(n)).
  for (std::size_t d : {2u, 5u, 8u})
    for (std::size_t n : {100u, 1000u, 6000u}) {
      const double c = std::exp(1.0) + std::exp(1.0) / static_cast<double>(d);
      EXPECT_EQ(KStarRule{d}.k(n),
                static_cast<std::size_t>(std::ceil(c * std::log(static_cast<double>(n)))));
    }
  EXPECT_EQ(KStarRule{8}.k(6000), 27u);
  EXPECT_EQ(KStarRule{2}.k(10), 9u);  // ceil(9.39) = 10, capped at the n - 1 others
  EXPECT_EQ(KStarRule{2}.k(1), 0u);
}

TEST(StateSpace, BoundsComeFromTheGroupAndMustBeFinite) {
  const auto checker = test::twoLinkChecker("arm");
  const auto space = GroupStateSpace::fromGroup(checker.robot(), checker.group());
  ASSERT_EQ(space.dimension(), 2u);
  EXPECT_EQ(space.names[0], "shoulder");
  EXPECT_EQ(space.lower[0], -1.5);
  EXPECT_NEAR(space.upper[1], M_PI, 1e-12);  // continuous elbow
  EXPECT_TRUE(space.continuous[1]);
  const auto robot = test::twoLinkRobot();
  test::expectInputError([&] { GroupStateSpace::fromGroup(*robot, robot->group("mobile")); },
                         {"mobile", "base_x", "finite bounds"});
  // The OMPL space has the same bounds and the Euclidean distance.
  const auto ompl_space = makeOmplStateSpace(space);
  EXPECT_EQ(ompl_space->getBounds().low[0], -1.5);
  ompl::base::ScopedState<> a(ompl_space), b(ompl_space);
  a[0] = 0.1, a[1] = -0.3, b[0] = 0.7, b[1] = 0.5;
  EXPECT_DOUBLE_EQ(ompl_space->distance(a.get(), b.get()),
                   euclideanDistance(v({0.1, -0.3}), v({0.7, 0.5})));
}

TEST(Sampling, IsAPureFunctionOfSeedAndIndex) {
  const auto checker = test::twoLinkChecker("arm");
  const auto space = GroupStateSpace::fromGroup(checker.robot(), checker.group());
  const IndexedSampler s1(space, 5), s2(space, 5), other(space, 6);
  std::vector<double> a(2), b(2), c(2);
  for (std::uint64_t i : {0ull, 1ull, 1000ull, 123456789ull}) {
    s1.sample(i, a);
    s2.sample(i, b);
    other.sample(i, c);
    EXPECT_EQ(a, b);
    EXPECT_NE(a, c);
    EXPECT_TRUE(space.contains(a));
  }
}

TEST(NearestNeighbors, AgreesWithBruteForce) {
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const std::size_t n = 500, d = 5;
  std::vector<double> states(n * d);
  for (double& x : states) x = u(rng);
  const NearestNeighbors nn(states, d);
  std::vector<Neighbor> found;
  for (std::size_t v = 0; v < n; v += 37) {
    nn.nearest({states.data() + v * d, d}, 12, found, static_cast<std::int64_t>(v));
    std::vector<std::pair<double, std::uint32_t>> all;
    for (std::size_t w = 0; w < n; ++w)
      if (w != v)
        all.push_back({euclideanDistance({states.data() + v * d, d}, {states.data() + w * d, d}),
                       static_cast<std::uint32_t>(w)});
    std::sort(all.begin(), all.end());
    ASSERT_EQ(found.size(), 12u);
    for (std::size_t i = 0; i < 12; ++i) {
      EXPECT_EQ(found[i].index, all[i].second);
      EXPECT_EQ(found[i].distance, all[i].first);
    }
  }
}

TEST(MotionValidation, ChecksEveryInteriorPointOnceAndFindsObstacles) {
  const auto checker = test::twoLinkChecker("arm");
  MotionWorkspace ws(checker);
  // Free: a small swing; 0.5 rad at 0.05 -> 10 pieces, 9 interior checks.
  EXPECT_TRUE(motionValid(checker, ws, v({-0.5, 0.0}), v({0.0, 0.0}), 0.05));
  EXPECT_EQ(ws.states_checked, 9u);
  EXPECT_EQ(motionSegments(0.5, 0.05), 10u);
  // Swung towards the box (shoulder 1.5), the forearm bent down and then up clears it at both
  // ends, but passes through it when level.
  const auto down = v({1.5, 1.2}), up = v({1.5, -1.2});
  auto cws = checker.makeWorkspace();
  ASSERT_TRUE(checker.isValid(down, cws));
  ASSERT_TRUE(checker.isValid(up, cws));
  ASSERT_FALSE(checker.isValid(v({1.5, 0.0}), cws));
  EXPECT_FALSE(motionValid(checker, ws, down, up, 0.05));
  const double t = lastValidFraction(checker, ws, down, up, 0.05);
  EXPECT_GT(t, 0.0);
  EXPECT_LT(t, 0.5);
  EXPECT_TRUE(motionValid(checker, ws, down, down, 0.05));  // zero length
  EXPECT_DOUBLE_EQ(lastValidFraction(checker, ws, v({-0.5, 0.0}), v({0.0, 0.0}), 0.05), 1.0);
}

TEST(ParallelBuilder, EdgesAreValidAndFollowTheKNearestRule) {
  const auto checker = test::twoLinkChecker("arm");
  const std::size_t n = 300;
  const auto r = build(checker, n, BuilderKind::Parallel);
  const RoadmapGraph& g = r.graph;
  ASSERT_EQ(g.vertexCount(), n);
  ASSERT_GT(g.edgeCount(), 0u);
  const std::size_t k = KStarRule{2}.k(n);
  EXPECT_EQ(r.stats.k, k);
  auto ws = checker.makeWorkspace();
  for (std::size_t u = 0; u < n; ++u) ASSERT_TRUE(checker.isValid(g.state(u), ws));
  expectEdgesValidAtHalfResolution(checker, g, r.info.resolution, 400);

  // The k rule, exactly: (a, b) is an edge iff (b in kNN(a) or a in kNN(b)) and a -> b is valid.
  MotionWorkspace mws(checker);
  std::vector<std::set<std::uint32_t>> knn(n);
  for (std::size_t u = 0; u < n; ++u)
    for (const auto w : bruteNearest(g, u, k, n)) knn[u].insert(w);
  std::size_t candidates = 0;
  for (std::uint32_t a = 0; a < n; ++a) {
    EXPECT_LE(g.degree(a), 2 * k + n);  // loose; the exact rule follows
    for (std::uint32_t b = a + 1; b < n; ++b) {
      const bool candidate = knn[a].count(b) || knn[b].count(a);
      candidates += candidate;
      const bool expected =
          candidate && motionValid(checker, mws, g.state(a), g.state(b), r.info.resolution);
      ASSERT_EQ(hasEdge(g, a, b), expected) << a << "-" << b;
    }
    // Every vertex tried its own k nearest: degree >= its valid ones among them.
    std::size_t own_valid = 0;
    for (const auto w : knn[a]) own_valid += hasEdge(g, a, w);
    EXPECT_GE(g.degree(a), own_valid);
  }
  EXPECT_EQ(r.stats.candidate_edges, candidates);
}

TEST(ParallelBuilder, SameSeedSameGraphForOneAndTwoThreads) {
  const auto checker = test::twoLinkChecker("mobile");
  const auto one = build(checker, 400, BuilderKind::Parallel, 1);
  const auto two = build(checker, 400, BuilderKind::Parallel, 2);
  const auto again = build(checker, 400, BuilderKind::Parallel, 2);
  EXPECT_EQ(one.stats.threads, 1u);
  EXPECT_EQ(two.stats.threads, 2u);
  EXPECT_EQ(serializeRoadmap(one.info, one.graph), serializeRoadmap(two.info, two.graph));
  EXPECT_EQ(serializeRoadmap(two.info, two.graph), serializeRoadmap(again.info, again.graph));
  const auto other = build(checker, 400, BuilderKind::Parallel, 2, /*seed=*/8);
  EXPECT_NE(serializeRoadmap(one.info, one.graph), serializeRoadmap(other.info, other.graph));
}

TEST(ParallelBuilder, RejectsBadSettings) {
  const auto checker = test::twoLinkChecker("arm");
  test::expectInputError([&] { build(checker, 1, BuilderKind::Parallel); },
                         {"vertices: must be at least 2, found 1"});
  RoadmapSettings s;
  s.vertices = 200001;  // over the default limit: refused before any work
  test::expectInputError(
      [&] { buildRoadmap(checker, s, kHash); },
      {"vertices: 200001 vertices is more than the default limit of 200000", "allow_large"});
  s.vertices = 5000000000;  // more than 32-bit vertex ids, even when large work is allowed
  s.allow_large = true;
  test::expectInputError([&] { buildRoadmap(checker, s, kHash); }, {"at most 4294967295"});
  s.allow_large = false;
  s.vertices = 10;
  s.resolution = 0.0;
  test::expectInputError([&] { buildRoadmap(checker, s, kHash); }, {"resolution"});
  test::expectInputError([] { parseBuilder("prm"); }, {"--builder", "prm", "parallel or ompl"});
}

TEST(OmplBuilder, GrowsNMilestonesWithOmplsConnectionRule) {
  const auto checker = test::twoLinkChecker("arm");
  const std::size_t n = 250;
  const auto r = build(checker, n, BuilderKind::Ompl);
  const RoadmapGraph& g = r.graph;
  ASSERT_EQ(g.vertexCount(), n);
  EXPECT_EQ(r.info.builder, BuilderKind::Ompl);
  EXPECT_EQ(r.stats.threads, 1u);
  expectEdgesValidAtHalfResolution(checker, g, r.info.resolution, 400);
  // Milestone b connects only to earlier milestones among its k(b + 1) nearest predecessors.
  for (std::size_t e = 0; e < g.edgeCount(); ++e) {
    const std::uint32_t a = g.source(e), b = g.target(e);  // a < b: a came first
    const auto near = bruteNearest(g, b, KStarRule{2}.k(b + 1), b);
    EXPECT_NE(std::find(near.begin(), near.end(), a), near.end()) << a << "-" << b;
  }
  EXPECT_GT(2.0 * static_cast<double>(g.edgeCount()) / static_cast<double>(n), 4.0);
}

TEST(OmplAdapters, AgreeWithTheChecker) {
  const auto checker = test::twoLinkChecker("arm");
  const auto space = GroupStateSpace::fromGroup(checker.robot(), checker.group());
  const auto si = makeOmplSpaceInformation(space, checker, 0.05);
  const IndexedSampler sampler(space, 11);
  auto ws = checker.makeWorkspace();
  MotionWorkspace mws(checker);
  ompl::base::ScopedState<> a(si), b(si);
  std::vector<double> qa(2), qb(2);
  for (std::uint64_t i = 0; i < 200; i += 2) {
    sampler.sample(i, qa);
    sampler.sample(i + 1, qb);
    a[0] = qa[0], a[1] = qa[1], b[0] = qb[0], b[1] = qb[1];
    const bool va = checker.isValid(qa, ws);
    EXPECT_EQ(si->isValid(a.get()), va);
    if (va && checker.isValid(qb, ws)) {
      EXPECT_EQ(si->checkMotion(a.get(), b.get()), motionValid(checker, mws, qa, qb, 0.05));
    }
  }
}

TEST(Queries, RandomQueriesConnectOnAReasonableRoadmap) {
  // The mobile post among two obstacles: one connected free space.
  const auto checker = test::twoLinkChecker("mobile");
  const auto r = build(checker, 400, BuilderKind::Parallel);
  EXPECT_EQ(connectedComponents(r.graph).count, 1u);
  const auto report = measureQueryConnectivity(r.graph, checker, r.info.resolution, 50, 1);
  EXPECT_EQ(report.queries, 50u);
  EXPECT_GE(report.fraction(), 0.98);
  const NearestNeighbors nn(r.graph.states(), 3);
  MotionWorkspace ws(checker);
  const auto links =
      connectToRoadmap(r.graph, nn, checker, ws, v({0.5, -0.5, 0.2}), r.info.resolution);
  ASSERT_FALSE(links.empty());
  EXPECT_LE(links.size(), KStarRule{3}.k(401));
  for (std::size_t i = 1; i < links.size(); ++i) EXPECT_LE(links[i - 1].length, links[i].length);
}

TEST(Queries, ArmFreeSpaceHasTwoComponents) {
  // Folded under the upper link (elbow beyond the floor band) the arm cannot get back without
  // crossing the floor or folding through the post: queries across the two parts fail.
  const auto checker = test::twoLinkChecker("arm");
  const auto r = build(checker, 400, BuilderKind::Parallel);
  const Components c = connectedComponents(r.graph);
  EXPECT_EQ(c.count, 2u);
  for (std::size_t u = 0; u < r.graph.vertexCount(); ++u)
    EXPECT_EQ(c.label[u] != c.label[0], r.graph.state(u)[1] > 1.8) << r.graph.state(u)[1];
}

}  // namespace
}  // namespace privmap::roadmap
