#pragma once
// A planner study: OMPL's planners on the sweep's queries, their paths measured by privmap.
//
// For each objective (path length for the agnostic planners, PrivacyObjective at each weight
// for the privacy planners) and each query, one ompl::tools::Benchmark experiment runs the
// objective's planners over an ompl::geometric::SimpleSetup on OMPL's real-vector space with
// privmap's validity checker and motion validator (makeOmplSpaceInformation). Each solve has
// the study's time budget; with `simplify` the Benchmark simplifies each solution as
// SimpleSetup does for any OMPL user — note that SimpleSetup's PathSimplifier shortens by path
// length whatever the problem's objective, so it may undo a privacy planner's detours.
// Both objectives get a cost threshold of 0 (OMPL's path-length default): no path is good
// enough, so an optimising planner (RRT*, BIT*, AIT*, PRM) uses its whole budget instead of
// stopping at its first solution, as PrivacyObjective's own infinite threshold would make it.
// Benchmark checks the budget every 0.1 s (Planner::solve(ptc, 0.1)), so a solve that runs
// out of time takes at least about 0.1 s, whatever a smaller budget says.
//
// After each run (Benchmark's post-run event) the solution — the simplified one with
// `simplify` — is labelled densely (path_privacy.hpp) twice: with the labels' own camera model
// (the study's `labeller`: the objective, the roadmap's labels and hulls use it too) and with
// the analytic cone (`cone`, no occlusion). It is compared with the roadmap's answers for the
// same query: its length ratio (length ÷ the roadmap's shortest path, the hull's agnostic
// vertex) and its front gap (front_gap.hpp). The measures are added to the run's Benchmark
// properties (OMPL names typed properties "<name> <TYPE>"):
//   privacy length REAL, privacy length ratio REAL, privacy violation REAL,
//   privacy violation fraction REAL, privacy violation fraction cone REAL, privacy exposure REAL,
//   privacy front gap REAL, privacy seen length <region> REAL (per region; characters other
//   than letters, digits and '_' in the region's name become '_', since OMPL's statistics
//   script turns property names into database columns).
// The logs name planners as Benchmark does after set-up, "geometric_" + Planner::getName()
// (BIT* with k nearest neighbours calls itself kBITstar); runs.csv uses the registry's names.
// Only exact solutions (Benchmark's "solved BOOLEAN") are measured; other runs lack them. A
// planner that throws while it solves is a run without a solution: Benchmark catches the
// error and writes it to std::cerr itself (the one output the study cannot keep quiet).
//
// Random numbers and what repeats. OMPL 1.5 has one process-wide seed generator whose seed
// can be set once without complaint (RNG::setSeed); planners keep their RNGs private, so no
// per-planner seed can be set. The study reseeds that generator (quietly) from
// `planner_seed` and the indices of what comes next: before each experiment's SimpleSetup and
// planners are made (their own RNGs: the simplifier's, each planner's) and before each run
// (the samplers a planner makes when it solves, after Benchmark clears it). The start/goal
// pairs and everything privmap measures of a given path are deterministic. The paths are not
// bit-reproducible: the planners are time-budgeted (how far a planner gets in its budget
// depends on the machine and its load; even RRTConnect may be cut off), a planner's and the
// simplifier's own RNGs run on across the runs of one experiment, and another thread making
// OMPL RNGs at the same time (another planner, OMPL's PRM* roadmap builder) draws from the
// same generator. Benchmark's own "random seed" line records the process's first seed only;
// the study's seed is the experiment property "seed INTEGER".
//
// Solves are serial (a Benchmark runs one planner at a time, and timings of concurrent
// solves on a shared machine would mean little); the roadmap's hulls use `threads`. OMPL's
// seed generator and message handler are process-wide: the study turns OMPL's messages off
// while it sets up and runs each Benchmark and puts the caller's handler back, so run one
// planner study at a time in a process (other privmap stages may run beside it).

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "privmap/foundation/progress.hpp"
#include "privmap/fronts/query_hull.hpp"
#include "privmap/labels/edge_labeller.hpp"
#include "privmap/labels/edge_labels.hpp"
#include "privmap/planners/path_privacy.hpp"
#include "privmap/planners/planner_study_settings.hpp"
#include "privmap/roadmap/roadmap_graph.hpp"
#include "privmap/sweep/sweep_queries.hpp"

namespace privmap::batch {

/// What a study runs on; every object must outlive the call.
struct PlannerStudyInputs {
  const roadmap::RoadmapGraph& graph;
  const EdgeLabels& labels;          ///< the roadmap's labels, made by `labeller`'s model
  const EdgeLabeller& labeller;      ///< the labels' camera and resolution (its checker: the group)
  const EdgeLabeller& cone;          ///< the analytic cone at the same resolution
  std::vector<std::string> regions;  ///< region names, in index order
  double motion_resolution = 0.0;    ///< the roadmap's motion-check resolution (OMPL's validator)
  std::span<const SweepQuery> queries;  ///< makeQueries with the labeller: the sweep's queries
  std::string camera;  ///< the labels' camera in words ("rays 1024, occlusion on"), for outputs
};

/// One objective of the study: path length (weight 1) or the privacy cost at a weight.
struct PlannerObjective {
  bool privacy = false;
  double weight = 1.0;
  /// "length" or "privacy"
  const char* kind() const noexcept { return privacy ? "privacy" : "length"; }
  /// "length", "privacy_w5", "privacy_w-5": log file names and experiment names.
  std::string name() const;
};

/// One run of one planner on one query under one objective.
struct PlannerRun {
  std::string planner;        ///< the registry name ("RRTstar")
  std::size_t objective = 0;  ///< index into PlannerStudyResult::objectives
  std::size_t query = 0, run = 0;
  bool solved = false;                    ///< an exact solution (Benchmark's "solved BOOLEAN")
  double time = 0.0;                      ///< seconds the solve took (Benchmark's "time REAL")
  std::vector<std::vector<double>> path;  ///< the measured path's states; empty unless solved
  PathPrivacy privacy;                    ///< measured in the labels' model (zero unless solved)
  PathPrivacy cone;                       ///< measured with the analytic cone (zero unless solved)
  double length_ratio = 0.0;  ///< privacy.length ÷ the roadmap's shortest; NaN without one
  double front_gap = 0.0;     ///< front_gap.hpp; NaN unsolved or without a roadmap path
};

/// One Benchmark experiment's log, as Benchmark::saveResultsToStream wrote it.
struct PlannerLog {
  std::string file;  ///< "<objective name>_q<query>.log"
  std::string text;
};

struct PlannerStudyResult {
  PlannerStudySettings settings;
  std::vector<PlannerObjective>
      objectives;  ///< length first (with agnostic planners), then weights
  std::vector<std::string> regions;
  std::string camera;
  std::vector<QueryHull> hulls;  ///< per query: the roadmap's hull in the labels' model
  /// objective-major, then query, planner (settings order), run: the order they ran in.
  std::vector<PlannerRun> runs;
  std::vector<PlannerLog> logs;  ///< per (objective, query), in the same order
  double seconds = 0.0;          ///< wall time of the study

  /// The roadmap's shortest path length of a query (its hull's agnostic vertex); NaN if none.
  double agnosticLength(std::size_t query) const noexcept;
  /// The planners of an objective, in settings order.
  const std::vector<std::string>& plannersOf(const PlannerObjective& objective) const noexcept;
};

/// Runs the study on inputs.queries (settings.queries and settings.seed are the stage's, to
/// draw them: planner_stage.hpp). Throws InputError for invalid settings
/// (requireValidPlannerStudySettings).
/// Progress: one phase, one step per solve; cancellation is honoured before each solve
/// (Cancelled). Exceptions from labelling are rethrown after the Benchmark stops.
PlannerStudyResult runPlannerStudy(const PlannerStudyInputs& inputs,
                                   const PlannerStudySettings& settings,
                                   const Progress& progress = {});

}  // namespace privmap::batch
