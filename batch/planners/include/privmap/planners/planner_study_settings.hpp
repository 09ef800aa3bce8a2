#pragma once
// What a planner study runs: which OMPL planners, under which objectives, for how long, on
// how many of the sweep's queries.
//
// Agnostic planners minimise path length (OMPL's PathLengthOptimizationObjective); privacy
// planners minimise the paper's privacy cost (PrivacyObjective) once per weight. Every
// (objective, query) is one ompl::tools::Benchmark experiment of its planners.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace privmap::batch {

struct PlannerStudySettings {
  /// Planners run with the path-length objective (planner_registry.hpp names).
  std::vector<std::string> agnostic_planners{"RRTConnect", "RRTstar",     "BITstar",
                                             "PRM",        "LazyPRMstar", "KPIECE1"};
  /// Planners run with PrivacyObjective at each of `weights`.
  std::vector<std::string> privacy_planners{"RRTstar", "BITstar", "AITstar"};
  /// Privacy weights (|w| ≥ 1, distinct): one preserving, one violating by default.
  std::vector<double> weights{5, -5};
  double time_budget = 10.0;       ///< seconds per solve, > 0 (Benchmark's maxTime)
  double memory_limit = 4096;      ///< MB per solve above the study's start (Benchmark's maxMem)
  std::size_t queries = 100;       ///< the sweep's queries: the same count…
  std::uint64_t seed = 1;          ///< …and seed give the same start/goal pairs
  std::uint64_t planner_seed = 1;  ///< OMPL's random numbers (planner_study.hpp: what repeats)
  bool simplify = true;            ///< SimpleSetup's path simplification after each solve
  std::size_t runs = 1;            ///< runs per planner, objective and query
  std::size_t threads = 0;         ///< the roadmap hulls' threads (0: all cores); solves are serial
};

/// Throws InputError "<field>: …" (one line) for settings a study cannot run: an unknown or
/// repeated planner name, both planner lists empty, privacy planners without weights, an
/// invalid or repeated weight, a budget or memory limit that is not a finite number > 0, zero
/// queries or runs. Fields are named as in the struct ("time_budget", "privacy_planners").
void requireValidPlannerStudySettings(const PlannerStudySettings& settings);

/// The solves a study runs: runs × queries × (agnostic planners + privacy planners × weights).
std::size_t plannerStudySolves(const PlannerStudySettings& settings) noexcept;

}  // namespace privmap::batch
