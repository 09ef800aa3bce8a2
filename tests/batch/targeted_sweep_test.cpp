// A targeted double agent against brute force: on small random roadmaps with two people, the
// sweep's path at a targeted weight is the cheapest of every simple path under targetedCost.

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <random>

#include "../test_support.hpp"
#include "front_graphs.hpp"
#include "privmap/labels/privacy_cost.hpp"
#include "privmap/sweep/sweep_focus.hpp"

namespace privmap::batch {
namespace {

using test::expectInputError;

constexpr std::uint32_t kAlice = 0, kBob = 1;

/// Edges of 4 segments, each seeing nobody, alice, bob or both, at random; per edge the
/// segments that see alice (target) and those that see bob but not alice (others).
struct TwoPeopleGraph {
  roadmap::RoadmapGraph graph;
  LabelFile labels;
  std::vector<std::uint32_t> alice, bob_only;
  std::vector<SweepQuery> queries;
};

TwoPeopleGraph randomGraph(std::mt19937_64& rng, std::size_t n, double p) {
  std::uniform_int_distribution<int> sight(0, 3);
  TwoPeopleGraph t;
  t.graph = test::randomDyadicGraph(rng, n, p);
  t.labels.info.regions = {"alice", "bob"};
  t.labels.info.visibility.model = kernels::VisibilityModel::Analytic;
  t.labels.info.resolution = 1.0;
  for (std::size_t e = 0; e < t.graph.edgeCount(); ++e) {
    std::uint32_t count[4] = {0, 0, 0, 0};  // nobody, alice, bob, both
    for (int s = 0; s < 4; ++s) ++count[sight(rng)];
    const MotionTally tally{4, count[1] + count[2] + count[3], 0};
    std::vector<RegionSeen> regions;
    if (count[1] + count[3]) regions.push_back({kAlice, count[1] + count[3]});
    if (count[2] + count[3]) regions.push_back({kBob, count[2] + count[3]});
    // Runs in ascending order of their pairs: [0], [0, 1], [1].
    std::vector<std::uint32_t> words;
    if (count[1]) words.insert(words.end(), {count[1], 1, kAlice});
    if (count[3]) words.insert(words.end(), {count[3], 2, kAlice, kBob});
    if (count[2]) words.insert(words.end(), {count[2], 1, kBob});
    t.labels.labels.append(tally, regions, words);
    t.alice.push_back(count[1] + count[3]);
    t.bob_only.push_back(count[2]);
  }
  // Every pair of distinct vertices, the ends being the vertices themselves.
  for (std::uint32_t s = 0; s < n; ++s)
    for (std::uint32_t g = s + 1; g < n; ++g) {
      SweepQuery q;
      q.start.connections.push_back({s, {}, {}, 0, {}, {}});
      q.goal.connections.push_back({g, {}, {}, 0, {}, {}});
      t.queries.push_back(std::move(q));
    }
  return t;
}

/// The least targeted cost of any simple path from s to g, summed in path order.
double bruteForce(const TwoPeopleGraph& t, std::uint32_t s, std::uint32_t g, double w,
                  double others_weight) {
  double best = std::numeric_limits<double>::infinity();
  std::vector<bool> on(t.graph.vertexCount(), false);
  const auto visit = [&](const auto& self, std::uint32_t v, double cost) -> void {
    if (v == g) {
      best = std::min(best, cost);
      return;
    }
    on[v] = true;
    for (std::size_t e = 0; e < t.graph.edgeCount(); ++e) {
      const std::uint32_t a = t.graph.source(e), b = t.graph.target(e);
      if (a != v && b != v) continue;
      const std::uint32_t next = a == v ? b : a;
      if (on[next]) continue;
      const double piece = t.graph.length(e) / 4.0;
      self(self, next,
           cost + targetedCost(w, others_weight, t.graph.length(e), piece * t.alice[e],
                               piece * t.bob_only[e]));
    }
    on[v] = false;
  };
  visit(visit, s, 0.0);
  return best;
}

TEST(TargetedSweep, FindsTheCheapestPathOfEveryPathUnderTheTargetedCost) {
  std::mt19937_64 rng(20);
  std::size_t compared = 0;
  double targeted_bob = 0, untargeted_bob = 0, targeted_alice = 0, untargeted_alice = 0;
  for (int trial = 0; trial < 6; ++trial) {
    const TwoPeopleGraph t = randomGraph(rng, 8, 0.45);
    // Dyadic lengths and weights: every cost is exact, so the costs compare bit for bit.
    for (const auto& [w, others] :
         {std::pair{-4.0, 2.0}, std::pair{-4.0, 1.0}, std::pair{4.0, 1.0}, std::pair{-2.0, -8.0}}) {
      SweepFocus focus;
      focus.targets = {"alice"};
      focus.others_weight = others;
      const FocusedSweep f = focusSweep(t.graph, t.labels, "t.labels", t.queries, focus, "focus");
      const double weights[] = {w};
      const SweepResult r = runSweep(t.graph, *f.edges, 2, f.queries, weights, 2);
      for (std::size_t q = 0; q < t.queries.size(); ++q) {
        const std::uint32_t s = t.queries[q].start.connections[0].vertex;
        const std::uint32_t g = t.queries[q].goal.connections[0].vertex;
        const double expected = bruteForce(t, s, g, w, others);
        const PathRecord& found = r.at(q, 0);
        ASSERT_EQ(found.solved, std::isfinite(expected));
        if (!found.solved) continue;
        ASSERT_EQ(found.cost, expected) << "trial " << trial << " w " << w << " w_o " << others;
        ASSERT_EQ(weightedPathCost(w, found, *f.edges, f.queries[q]), found.cost);
        ++compared;
        if (w == -4.0 && others == 2.0) {
          targeted_alice += found.violation;  // a targeted record's violation: the target's
          targeted_bob += found.others;
        }
      }
      if (w != -4.0 || others != 2.0) continue;
      // The untargeted double agent of the same weight, on the same queries.
      const EdgeMeasures everyone(t.graph, t.labels.labels, 0);
      const SweepResult u = runSweep(t.graph, everyone, 2, t.queries, weights, 2);
      for (std::size_t q = 0; q < t.queries.size(); ++q) {
        const PathRecord& p = u.at(q, 0);
        if (!p.solved) continue;
        untargeted_alice += p.seen[kAlice];
        untargeted_bob += p.violation - p.seen[kAlice];
      }
    }
  }
  EXPECT_GT(compared, 300u);
  // The targeted agent sees alice more and bob alone less than the one seeking anyone.
  EXPECT_GT(targeted_alice, untargeted_alice);
  EXPECT_LT(targeted_bob, untargeted_bob);
}

TEST(TargetedSweep, IgnoringTheOthersIsThePapersCostOnTheTargetsAlone) {
  std::mt19937_64 rng(7);
  const TwoPeopleGraph t = randomGraph(rng, 9, 0.4);
  SweepFocus focus;
  focus.targets = {"alice", "bob"};  // everyone a target: the paper's sweep itself
  const FocusedSweep f = focusSweep(t.graph, t.labels, "t.labels", t.queries, focus, "focus");
  const EdgeMeasures plain(t.graph, t.labels.labels, 0);
  EXPECT_EQ(f.edges->violation, plain.violation);
  const std::vector<double> weights{1, 2, 5, -2, -5};
  const SweepResult a = runSweep(t.graph, *f.edges, 2, f.queries, weights, 2);
  const SweepResult b = runSweep(t.graph, plain, 2, t.queries, weights, 2);
  for (std::size_t i = 0; i < a.records.size(); ++i) {
    EXPECT_EQ(a.records[i].cost, b.records[i].cost);
    EXPECT_EQ(a.records[i].edges, b.records[i].edges);
  }
}

TEST(TargetedSweep, BadTargetsAndWeightsAreOneLineErrors) {
  std::mt19937_64 rng(1);
  const TwoPeopleGraph t = randomGraph(rng, 5, 0.5);
  const auto focused = [&](SweepFocus focus) {
    focusSweep(t.graph, t.labels, "t.labels", t.queries, focus, "focus");
  };
  expectInputError(
      [&] {
        focused({{}, {"carol"}, 1.0});
      },
      {"focus.targets (t.labels): unknown region 'carol' (the scene has: alice, bob)"});
  expectInputError(
      [&] {
        focused({{}, {"alice", "alice"}, 1.0});
      },
      {"focus.targets (t.labels): 'alice' is named twice"});
  expectInputError(
      [&] {
        focused({{}, {"alice"}, 0.5});
      },
      {"focus.others_weight: privacy weight 0.5 is not allowed: |w| must be at "
       "least 1"});
  expectInputError(
      [&] {
        focused({{}, {}, 3.0});
      },
      {"focus.others_weight: weighs the people who are not targets"});
  expectInputError(
      [&] {
        focused({{"head"}, {}, 1.0});
      },
      {"focus.cameras (t.labels): unknown camera 'head' (the labels have: camera)"});
}

}  // namespace
}  // namespace privmap::batch
