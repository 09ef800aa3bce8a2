// PrivacyObjective as OMPL planners use it: its motion cost is privacyCost of the labeller's
// own V (both visibility models), its heuristics never exceed the true cost-to-go on a labelled
// roadmap, concurrent calls cost what serial ones do, its informed sampler never rejects a
// state of a cheaper path, and BIT*, AIT*, RRT* and Informed RRT* plan with it.

#include "privmap/labels/privacy_objective.hpp"

#include <gtest/gtest.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/samplers/InformedStateSampler.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/informedtrees/AITstar.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <memory>
#include <random>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "../test_support.hpp"
#include "privmap/labels/privacy_cost.hpp"
#include "privmap/roadmap/graph_search.hpp"
#include "privmap/roadmap/ompl_adapters.hpp"
#include "privmap/roadmap/roadmap_queries.hpp"
#include "privmap/roadmap/sampling.hpp"
#include "privmap/roadmap/state_space.hpp"
#include "tiny_arm.hpp"

namespace privmap::batch {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

using test::TinyArm;

constexpr double kWeights[] = {1.0, 2.0, 5.0, -2.0, -5.0};

/// `count` random motions (pairs of states in the group's bounds, valid or not).
std::vector<std::pair<std::vector<double>, std::vector<double>>> randomMotions(
    const roadmap::GroupStateSpace& space, std::size_t count, std::uint64_t seed) {
  const roadmap::IndexedSampler sampler(space, seed);
  std::vector<std::pair<std::vector<double>, std::vector<double>>> motions(count);
  for (std::size_t i = 0; i < count; ++i) {
    motions[i].first.resize(space.dimension());
    motions[i].second.resize(space.dimension());
    sampler.sample(2 * i, motions[i].first);
    sampler.sample(2 * i + 1, motions[i].second);
  }
  return motions;
}

/// V of the motion a → b, from the labeller directly.
double violationOf(const EdgeLabeller& labeller, std::span<const double> a,
                   std::span<const double> b) {
  auto ws = labeller.makeWorkspace();
  std::vector<RegionSeen> seen;
  const double length = roadmap::euclideanDistance(a, b);
  const MotionTally t = labeller.label(a, b, length, ws, seen);
  return measures(length, t.segments, t.violating, t.exposed_rays, labeller.bundleRays()).violation;
}

TEST(PrivacyObjective, MotionCostIsThePrivacyCostOfTheLabelledMotion) {
  for (const auto& [name, visibility] :
       {std::pair{"analytic",
                  kernels::VisibilitySettings{.model = kernels::VisibilityModel::Analytic}},
        std::pair{"rays, occlusion", kernels::VisibilitySettings{}}}) {
    SCOPED_TRACE(name);
    const TinyArm arm(visibility);
    const auto motions = randomMotions(arm.space, 40, 5);
    std::size_t partly_seen = 0;
    for (const double w : kWeights) {
      SCOPED_TRACE("w = " + std::to_string(w));
      const PrivacyObjective objective(arm.si, arm.labeller, w);
      for (const auto& [a, b] : motions) {
        const double length = roadmap::euclideanDistance(a, b);
        const double v = violationOf(arm.labeller, a, b);
        partly_seen += v > 0.0 && v < length;
        const auto sa = arm.state(a), sb = arm.state(b);
        const double cost = objective.motionCost(sa.get(), sb.get()).value();
        EXPECT_EQ(cost, privacyCost(w, length, v));
        // Every motion costs at least the heuristic, which labels nothing.
        EXPECT_GE(cost * (1 + 1e-12), objective.motionCostHeuristic(sa.get(), sb.get()).value());
      }
      EXPECT_EQ(objective.motionCostCalls(), motions.size());
    }
    EXPECT_GT(partly_seen, 0u) << "no motion is partly seen: the weights would not matter";
  }
}

TEST(PrivacyObjective, HeuristicsAreAdmissibleAndConsistentOnALabelledRoadmap) {
  const TinyArm arm;
  const roadmap::RoadmapGraph g = arm.roadmap(60, 4);
  const EdgeLabels labels = labelRoadmap(g, arm.labeller, 2, {});
  std::vector<double> lengths(g.edgeCount()), violations(g.edgeCount()), costs(g.edgeCount());
  for (std::size_t e = 0; e < g.edgeCount(); ++e) {
    lengths[e] = g.length(e);
    violations[e] = labels.measuresOf(e, lengths[e], arm.labeller.bundleRays()).violation;
  }

  const std::uint32_t goal = 0;
  const auto goal_state = arm.state(g.state(goal));
  ob::GoalState goal_exact(arm.si), goal_near(arm.si);
  goal_exact.setState(goal_state);
  goal_exact.setThreshold(0.0);
  goal_near.setState(goal_state);
  goal_near.setThreshold(0.1);
  struct NoRegion : ob::Goal {
    using ob::Goal::Goal;
    bool isSatisfied(const ob::State*) const override { return false; }
  } no_region(arm.si);

  roadmap::ShortestPathSearch search(g);
  for (const double w : kWeights) {
    SCOPED_TRACE("w = " + std::to_string(w));
    const PrivacyObjective objective(arm.si, arm.labeller, w);
    ASSERT_TRUE(objective.hasCostToGoHeuristic());
    privacyCosts(w, lengths, violations, costs);
    const roadmap::SearchLink source[] = {{goal, 0.0}};
    const std::size_t reached = search.searchAll([&](std::uint32_t e) { return costs[e]; }, source);
    ASSERT_GE(reached, 20u);
    std::size_t tight = 0;
    for (std::uint32_t v = 0; v < g.vertexCount(); ++v) {
      const double to_go = search.distance(v);
      if (!std::isfinite(to_go)) continue;
      const auto s = arm.state(g.state(v));
      const double slack = 1e-12 * std::max(1.0, to_go);
      const double h = objective.motionCostHeuristic(s.get(), goal_state.get()).value();
      EXPECT_LE(h, to_go + slack) << "vertex " << v;
      EXPECT_DOUBLE_EQ(objective.costToGo(s.get(), &goal_exact).value(), h);
      EXPECT_LE(objective.costToGo(s.get(), &goal_near).value(), to_go + slack);
      EXPECT_EQ(objective.costToGo(s.get(), &no_region).value(), 0.0);
      tight += v != goal && h >= 0.999 * to_go;
    }
    // The bound is reached by straight edges that cost L/|w| (unseen for w > 1, seen for
    // w < −1, any for |w| = 1), so it is not a trivial 0.
    if (w == 1.0) {
      EXPECT_GT(tight, 0u);
    }
    // Consistent: across every edge u - v, h(u) <= c(u, v) + h(v), both ways.
    for (std::size_t e = 0; e < g.edgeCount(); ++e) {
      const auto u = arm.state(g.state(g.source(e))), v = arm.state(g.state(g.target(e)));
      const double hu = objective.motionCostHeuristic(u.get(), goal_state.get()).value();
      const double hv = objective.motionCostHeuristic(v.get(), goal_state.get()).value();
      const double slack = 1e-12 * std::max({1.0, hu, hv});
      EXPECT_LE(hu, costs[e] + hv + slack) << "edge " << e;
      EXPECT_LE(hv, costs[e] + hu + slack) << "edge " << e;
    }
  }
}

TEST(PrivacyObjective, ConcurrentMotionCostsEqualSerialOnes) {
  const TinyArm arm;
  const auto motions = randomMotions(arm.space, 120, 9);
  const PrivacyObjective objective(arm.si, arm.labeller, -5.0);
  const auto costsOf = [&](std::size_t offset) {
    std::vector<double> c(motions.size());
    for (std::size_t k = 0; k < motions.size(); ++k) {
      const std::size_t i = (k + offset) % motions.size();  // each thread in its own order
      const auto a = arm.state(motions[i].first), b = arm.state(motions[i].second);
      c[i] = objective.motionCost(a.get(), b.get()).value();
    }
    return c;
  };
  const std::vector<double> serial = costsOf(0);
  constexpr std::size_t kThreads = 4;
  std::vector<std::vector<double>> parallel(kThreads);
  std::vector<std::thread> threads;
  for (std::size_t t = 0; t < kThreads; ++t)
    threads.emplace_back([&, t] { parallel[t] = costsOf(t * 31); });
  for (auto& t : threads) t.join();
  for (std::size_t t = 0; t < kThreads; ++t) EXPECT_EQ(parallel[t], serial) << "thread " << t;
  EXPECT_EQ(objective.motionCostCalls(), (kThreads + 1) * motions.size());
}

/// A start and a goal of the tiny arm, valid, 0.5 to 1 apart and joined by a valid straight
/// motion: every planner finds a first path at once (a hard query can take RRT* thousands of
/// labelled iterations), then improves it with the objective's heuristics and sampler.
std::shared_ptr<ob::ProblemDefinition> tinyProblem(const TinyArm& arm,
                                                   const std::shared_ptr<PrivacyObjective>& o) {
  const roadmap::IndexedSampler sampler(arm.space, 3);
  const auto states = roadmap::sampleValidStates(arm.checker, sampler, 40, 100000);
  auto problem = std::make_shared<ob::ProblemDefinition>(arm.si);
  problem->setOptimizationObjective(o);
  for (std::size_t i = 0; i < states.size(); ++i)
    for (std::size_t j = i + 1; j < states.size(); ++j) {
      const double d = roadmap::euclideanDistance(states[i], states[j]);
      const auto a = arm.state(states[i]), b = arm.state(states[j]);
      if (d >= 0.5 && d <= 1.0 && arm.si->checkMotion(a.get(), b.get())) {
        problem->setStartAndGoalStates(a, b);
        return problem;
      }
    }
  ADD_FAILURE() << "no start and goal";
  return problem;
}

TEST(PrivacyObjective, InformedSamplerNeverRejectsAStateOfACheaperPath) {
  const TinyArm arm;
  for (const double w : kWeights) {
    SCOPED_TRACE("w = " + std::to_string(w));
    const auto objective = std::make_shared<PrivacyObjective>(arm.si, arm.labeller, w);
    const auto problem = tinyProblem(arm, objective);
    const ob::State* start = problem->getStartState(0);
    const ob::Goal* goal = problem->getGoal().get();
    const ob::InformedSamplerPtr sampler = objective->allocInformedStateSampler(problem, 100);
    ASSERT_TRUE(sampler->hasInformedMeasure());

    // The set's bound through a state is the heuristics' (start → x plus x → goal), and no
    // more than the true cost of the two straight motions start → x → goal.
    const auto motions = randomMotions(arm.space, 30, 13);
    ob::ScopedState<> x(arm.si);
    for (const auto& [q, unused] : motions) {
      x = arm.state(q);
      const double through = sampler->heuristicSolnCost(x.get()).value();
      const double heuristic = objective->motionCostHeuristic(start, x.get()).value() +
                               objective->costToGo(x.get(), goal).value();
      EXPECT_NEAR(through, heuristic, 1e-12 * std::max(1.0, heuristic));
      const double cost =
          objective->motionCost(start, x.get()).value() +
          objective->motionCost(x.get(), goal->as<ob::GoalState>()->getState()).value();
      EXPECT_LE(through, cost * (1 + 1e-12));
    }

    // Below a bound c every sample lies in the set, and the set's measure shrinks with c.
    const double direct =
        objective->motionCostHeuristic(start, goal->as<ob::GoalState>()->getState()).value();
    const ob::Cost bound(2.0 * direct);
    std::size_t drawn = 0;
    for (int i = 0; i < 50; ++i) {
      if (!sampler->sampleUniform(x.get(), bound)) continue;
      ++drawn;
      EXPECT_LE(sampler->heuristicSolnCost(x.get()).value(), bound.value() * (1 + 1e-9));
    }
    EXPECT_GT(drawn, 0u);
    EXPECT_LT(sampler->getInformedMeasure(ob::Cost(1.5 * direct)),
              sampler->getInformedMeasure(bound));
  }
}

TEST(PrivacyObjective, InformedAndAsymptoticallyOptimalPlannersPlanWithIt) {
  const TinyArm arm;
  roadmap::quietOmplLogs();
  using Make = std::function<ob::PlannerPtr(const ob::SpaceInformationPtr&)>;
  const std::pair<const char*, Make> planners[] = {
      {"BIT*", [](const auto& si) { return std::make_shared<og::BITstar>(si); }},
      {"AIT*", [](const auto& si) { return std::make_shared<og::AITstar>(si); }},
      {"RRT*", [](const auto& si) { return std::make_shared<og::RRTstar>(si); }},
      {"Informed RRT*", [](const auto& si) { return std::make_shared<og::InformedRRTstar>(si); }},
  };
  for (const auto& [name, make] : planners) {
    for (const double w : {2.0, -5.0}) {
      SCOPED_TRACE(std::string(name) + ", w = " + std::to_string(w));
      const auto objective = std::make_shared<PrivacyObjective>(arm.si, arm.labeller, w);
      const auto problem = tinyProblem(arm, objective);
      const ob::PlannerPtr planner = make(arm.si);
      planner->setProblemDefinition(problem);
      planner->setup();
      // RRT* reaches the goal on its goal-biased samples (5%), tens of labelled iterations in
      // 0.3 s on a loaded machine: a planner without a path then goes on where it stopped.
      for (int i = 0; i < 20 && !problem->hasExactSolution(); ++i) planner->solve(0.3);
      ASSERT_TRUE(problem->hasExactSolution());
      const auto& path = *problem->getSolutionPath()->as<og::PathGeometric>();
      const double cost = path.cost(objective).value();
      // A real path is no cheaper than the straight line's bound, and planning labelled it.
      const double bound =
          objective
              ->motionCostHeuristic(problem->getStartState(0),
                                    problem->getGoal()->as<ob::GoalState>()->getState())
              .value();
      EXPECT_GE(cost * (1 + 1e-12), bound);
      EXPECT_GT(objective->motionCostCalls(), 0u);
    }
  }
}

}  // namespace
}  // namespace privmap::batch
