#pragma once
// The baseline a user of OMPL would otherwise write for a privacy-weight sweep
// (docs/architecture.md, "Performance"): an ompl::base::OptimizationObjective whose motionCost
// discretises the motion and asks the visibility kernel, used to weight the same roadmap again for
// every weight and to search it with OMPL's own PRM. privmap labels each edge once and reweights
// the cached labels; this is what that saves, measured on the same roadmap and queries.
//
// How the baseline runs, per weight:
//  1. weighting: ompl::base::PlannerData::computeEdgeWeights(objective) calls motionCost on
//     every roadmap edge (the visibility of every segment midpoint, paid again per weight).
//     The PlannerData is built once: one vertex per roadmap vertex (index = roadmap vertex id),
//     one edge per roadmap edge in its canonical direction source(e) → target(e), so the one
//     motionCost per edge walks the motion in the direction privmap's labeller does and its V
//     is bit-identical to the cached label's.
//  2. loading: ompl::geometric::PRM is constructed from that PlannerData (OMPL 1.5's
//     PRM(const PlannerData&)), which copies the vertices and makes each PlannerData edge one
//     undirected edge with its weight (so one direction per roadmap edge, not both); the
//     objective reaches the planner through a ProblemDefinition.
//  3. search: each query runs PRM's own A* (PRM::constructSolution: boost::astar_search with
//     the objective's compare / combine / identity / infinity and its motionCostHeuristic,
//     distance/|w|, admissible and consistent, so A* finds the cheapest path as Dijkstra
//     would) from the start vertex to the goal vertex.
//
// Why not PRM::solve() (checked with OMPL 1.5.2 on the tiny scene's roadmap): solve() adds the
// start and goal as new milestones joined to their nearest milestones by new edges, and grows
// the roadmap (hundreds to thousands of milestones per query, depending on timing) while a
// second thread searches; 1 or 2 of 10 queries came back cheaper than the roadmap's shortest
// path, differently from run to run. And on a PRM loaded from PlannerData the component sets are
// not initialised for vertices that have edges (sameComponent answers no for the two ends of an
// edge, yes across components), so a query between two components makes the search thread throw
// "Could not find solution path" out of the thread: std::terminate. The search solve() runs,
// called on the fixed roadmap, answers exactly and deterministically; a small subclass of PRM
// reaches it (constructSolution is protected), and an unreachable goal is its exception, caught.

#include <ompl/base/OptimizationObjective.h>
#include <ompl/base/SpaceInformation.h>
#include <tbb/enumerable_thread_specific.h>

#include <atomic>
#include <cstdint>
#include <span>
#include <vector>

#include "privmap/labels/privacy_objective.hpp"
#include "privmap/roadmap/configuration_checker.hpp"
#include "privmap/roadmap/roadmap_graph.hpp"

namespace privmap::batch {

/// One query: a start and a goal vertex of the roadmap.
struct OmplBaselineQuery {
  std::uint32_t start = 0, goal = 0;
};

/// What the baseline did for one weight. Per query (in the order given): whether OMPL found a
/// path, its cost (0 unless found) and its roadmap vertices from start to goal (empty unless
/// found). The cost is the sum, in path order from 0, of the objective's motion costs of the
/// path's edges as computeEdgeWeights set them (the same sum OMPL's A* minimised), so it can be
/// compared with privmap's Dijkstra on privacyCosts of the cached labels. A query whose start
/// is its goal is found with cost 0 and a one-vertex path (PRM's search has no such path).
struct OmplBaselineWeight {
  double weight = 0.0;
  double weighting_seconds = 0.0;       ///< PlannerData::computeEdgeWeights(objective)
  double loading_seconds = 0.0;         ///< PRM from the weighted PlannerData, and its setup
  double search_seconds = 0.0;          ///< every query's PRM search, paths read back
  std::uint64_t motion_cost_calls = 0;  ///< all of them (the weighting makes one per edge)
  std::vector<bool> found;
  std::vector<double> cost;
  std::vector<std::vector<std::uint32_t>> paths;
};

/// Runs the baseline for each weight (in order) on `graph` (a roadmap of labeller's group) and
/// answers every query. `checker` makes the OMPL SpaceInformation (bounds, state validity);
/// normally labeller.checker(). Serial; prints nothing (OMPL's log is quieted). Throws
/// privmap::InputError for an invalid weight, std::invalid_argument for a query vertex out of
/// range, a graph of another dimension or a roadmap with two vertices at the same state, and
/// kernels::EmbreeError if Embree reported an error.
std::vector<OmplBaselineWeight> runOmplPrivacyBaseline(const roadmap::RoadmapGraph& graph,
                                                       const roadmap::ConfigurationChecker& checker,
                                                       const EdgeLabeller& labeller,
                                                       std::span<const double> weights,
                                                       std::span<const OmplBaselineQuery> queries);

}  // namespace privmap::batch
