#pragma once
// The experiment file of `privmap run`: one YAML file describes a whole experiment (experiments/
// paper.yaml is the paper's, experiments/crowds.yaml the crowd studies), a list of studies. Each
// study is one scene and planning group: its roadmap, its edge labels and a sweep over privacy
// weights and queries. A crowd study adds generated crowds of several sizes to its scene.
//
//   name: paper                        # required, [A-Za-z0-9_-]+; the default output folder
//   allow_large: false                 # optional: lift the default work-size limits on
//                                      # vertices, queries, rays and segments (docs/limits.md)
//   intervals: {resamples: 2000, confidence: 0.95, seed: 1}
//                                      # optional: the bootstrap behind every interval of the
//                                      # summaries and the report (docs/statistics.md);
//                                      # resamples 100 to 100000, confidence in [0.5, 1)
//   defaults:                          # optional; every study starts from these
//     weights: [1, 2, 5, 10, -2, -5, -10]   # |w| >= 1, no repeats (default: these seven)
//     queries: 100                     # 1 to 100000 (default 100)
//     seed: 1                          # the queries' seed (default 1)
//     roadmap: {vertices: 4000, seed: 1}    # vertices 2 to 200000 (default: the group's),
//                                      # seed 1
//     replicates: {roadmaps: 5, queries: 3}  # optional: every roadmap seed x query seed, each
//                                      # 1 to 100 (default 1 x 1): replicate (i, j) builds its
//                                      # roadmap with seed roadmap.seed + i and draws its
//                                      # queries with seed + j, an ordinary cached sweep
//     labels: {model: rays, occlusion: true, rays: 1024, resolution: 0.05}
//                                      # model rays|analytic (rays), occlusion true/false or
//                                      # on/off (true), rays 1 to 16384 (1024), resolution > 0
//                                      # (default: the roadmap's motion resolution)
//   studies:                           # required, a non-empty list
//     - name: manipulation_1_cone      # required, unique, [A-Za-z0-9_-]+ (the study's folder)
//       scene: ../scenes/manipulation_1.yaml  # required, relative to this file; must exist
//       group: arm_torso               # required; one of the groups the scene sets up
//       title: "arm + torso, ..."      # optional free text for the report
//       weights: [...]                 # optional: replaces the default list
//       queries: 50                    # optional
//       seed: 2                        # optional
//       roadmap: {vertices: 1000}      # optional: merges field by field over defaults.roadmap
//       labels: {model: analytic}      # optional: merges field by field over defaults.labels;
//                                      # labels.cameras: [wrist, head] looks through several
//                                      # cameras (the scene's, by name; docs/cameras.md)
//       focus: {cameras: [wrist], targets: [left], others_weight: 2}
//                                      # optional: what the weights see: some of the labels'
//                                      # cameras (default all), some people as targets (default
//                                      # everyone), how seeing the others costs (1: ignored;
//                                      # needs targets). Not for crowd studies
//       sensors: true                  # optional: the cameras-and-targets study on the
//                                      # study's labels (two or more cameras; docs/cameras.md).
//                                      # Not for crowd studies
//       replicates: {roadmaps: 3}      # optional: merges field by field over
//                                      # defaults.replicates (not for crowd studies, whose
//                                      # crowd seeds are their replicates)
//       fronts: {full: true}           # optional (also in defaults): every weight at once, the
//                                      # study's trade-off fronts (docs/fronts.md). true: the
//                                      # hull per query; {full: true, budgets: [1.05, 1.1,
//                                      # 1.2, 1.4]}: also the full front and the length budgets
//                                      # (each > 1; these by default); false: none. Not
//                                      # for crowd studies (the defaults' does not apply)
//       planners:                      # optional (studies only, not crowd studies): OMPL's
//                                      # planners on the study's first queries (docs/planners.md).
//                                      # true: the defaults below; or a map of:
//         agnostic: [RRTConnect, RRTstar, BITstar, PRM, LazyPRMstar, KPIECE1]
//                                      # path-length objective (these by default)
//         privacy: [RRTstar, BITstar, AITstar]  # PrivacyObjective at each weight (default)
//         weights: [5, -5]             # |w| >= 1, no repeats (default)
//         budget: 1.0                  # seconds per solve, > 0 (1)
//         queries: 10                  # the study's first ones, 1 to the study's (10 or fewer)
//         runs: 1                      # runs per planner, objective and query (1)
//         seed: 1                      # OMPL's random numbers (1); solves are time-budgeted,
//                                      # so paths are not bit-reproducible
//         simplify: true               # SimpleSetup's path simplification (true)
//       crowd:                         # optional: makes this a crowd study (below)
//         sizes: [1, 2, 4, 8, 16, 32]  # required: people per crowd, each >= 1, no repeats
//         seeds: 3                     # n >= 1: seeds 1..n; or a list [4, 7], each >= 0, no
//                                      # repeats (default 1)
//         region: {x: [-3.6, 3.6], y: [-2.6, 2.6]}  # required: where people stand
//         min_spacing: 0.9             # > 0, between people (default 0.8)
//         height: [1.6, 1.9]           # one height or [min, max], drawn uniformly (1.75)
//         facing: random               # random, or a point [x, y] everyone faces (random)
//         privacy_radius: 0.4          # > 0 (0.4)
//         mesh: ../scenes/assets/human.obj  # relative to this file (default: the shipped human)
//
// A crowd study: its scene is the environment (a scene without a `crowd:` block of its own);
// for every size and seed, scenes::generateCrowd places that many people in the region (the
// fields after `seeds` are a scene's `crowd:` fields, read by scenes::readCrowdSpec) and adds
// them to the scene's own. Every crowd is labelled twice, with occlusion on and off, so the
// study's labels use the rays model (defaults.labels.model analytic is an error too) and do
// not give `occlusion` (defaults.labels.occlusion does not apply). Each crowd is generated once
// while loading, in the region alone, so a crowd the region cannot hold fails here.
//
// Unknown fields are errors anywhere. Every error is one InputError line naming the file, the
// line and the field: "paper.yaml:14: studies[2].labels.rays: must be at least 1, found 0".

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "privmap/fronts/length_budgets.hpp"
#include "privmap/kernels/visibility.hpp"
#include "privmap/labels/privacy_cost.hpp"
#include "privmap/planners/planner_study_settings.hpp"
#include "privmap/scenes/scene.hpp"
#include "privmap/stats/bootstrap.hpp"
#include "privmap/sweep/sweep_focus.hpp"

namespace privmap::batch {

/// How a study's roadmap is built.
struct StudyRoadmap {
  std::optional<std::size_t> vertices;  ///< unset: roadmap::defaultVertexCount(group)
  std::uint64_t seed = 1;
};

/// How a study's roadmap edges are labelled.
struct StudyLabels {
  kernels::VisibilitySettings visibility;  ///< model, occlusion, rays (tracing: the default)
  std::optional<double> resolution;        ///< unset: the roadmap's motion-check resolution
  std::vector<std::string> cameras;        ///< by name (docs/cameras.md); empty: the group's own
};

/// A study's replicates: roadmaps x queries sweeps, replicate (i, j) on the roadmap of seed
/// roadmap.seed + i with the queries of seed seed + j. (0, 0) is the study's own sweep.
struct StudyReplicates {
  std::size_t roadmaps = 1;  ///< 1 to 100
  std::size_t queries = 1;   ///< 1 to 100
  std::size_t count() const { return roadmaps * queries; }
};

/// A crowd study's crowds: one for every size and seed, scenes::generateCrowd(spec with count
/// = size and seed = seed, the scene's humans, ...) added to the scene's humans.
struct StudyCrowd {
  scenes::CrowdSpec spec;            ///< region, spacing, heights, facing, privacy radius and
                                     ///< mesh; count (0) and seed (1) unused
  std::vector<std::size_t> sizes;    ///< people per crowd: ascending, distinct, each >= 1
  std::vector<std::uint64_t> seeds;  ///< in file order, distinct; default {1}
};

/// A study's trade-off fronts: the hull of every query, and with `full` its whole front and
/// the length budget answers.
struct StudyFronts {
  bool full = false;
  std::vector<double> budgets = defaultLengthBudgets();  ///< each > 1, distinct (with `full`)
};

/// One study: a scene, a planning group, and the sweep run on its labelled roadmap, with the
/// file's defaults applied (the optionals stay unset when the file leaves them out).
struct Study {
  std::string name;             ///< unique within the experiment, [A-Za-z0-9_-]+
  std::string title;            ///< free text for the report; empty when not given
  std::filesystem::path scene;  ///< resolved against the experiment file's folder; exists
  std::string group;
  StudyRoadmap roadmap;
  StudyLabels labels;
  std::vector<double> weights = paperWeights();  ///< in file order, valid, distinct
  std::size_t queries = 100;
  std::uint64_t seed = 1;      ///< the queries' seed
  StudyReplicates replicates;  ///< 1 x 1 for crowd studies
  /// Set for a crowd study. Its labels' model is then rays and labels.visibility.occlusion is
  /// held true: every crowd is labelled with occlusion on and off.
  std::optional<StudyCrowd> crowd;
  std::optional<StudyFronts> fronts;  ///< set when the study asks for trade-off fronts
  SweepFocus focus;                   ///< what the weights see (whole: every camera, anyone)
  bool sensors = false;               ///< the cameras-and-targets study (docs/cameras.md)
  /// Set when the study asks for a planner study (its `threads` unset: the run's).
  std::optional<PlannerStudySettings> planners;
  std::size_t line = 0;  ///< 1-based line of the study in the file, for messages
};

struct Experiment {
  std::filesystem::path file;          ///< as passed to loadExperiment
  std::string name;                    ///< [A-Za-z0-9_-]+
  bool allow_large = false;            ///< work sizes over the default limits were asked for
  stats::BootstrapSettings intervals;  ///< every interval's resamples, confidence and seed
  std::vector<Study> studies;          ///< in file order, at least one
};

/// How an experiment file lifts a size limit, for messages.
inline constexpr std::string_view kExperimentLiftHint =
    "add 'allow_large: true' at the top of the experiment file to run it anyway";

/// Reads and validates an experiment file (format above). Throws privmap::InputError, one
/// line "<file>:<line>: <field>: <problem>", for an unreadable or malformed file, an unknown
/// field, a missing or invalid value, a repeated study name, a scene file that cannot be read,
/// a group the scene does not list in its `groups`, a crowd study whose scene has a crowd of
/// its own, or a crowd its region cannot hold. Scenes are not loaded beyond that.
Experiment loadExperiment(const std::filesystem::path& file);

/// One line for logs and the report, e.g.
/// "manipulation_1_cone: manipulation_1.yaml arm_torso, analytic, 7 weights x 100 queries"
/// (with replicates: "..., 7 weights x 100 queries x 5 roadmaps x 3 query seeds"),
/// "navigation_9_rays: navigation_9.yaml base_head, rays 1024, occlusion on, 7 weights x 100
/// queries" or "workfloor_crowds: workfloor.yaml base_head, crowd of 1-32 people (6 sizes) x
/// 3 seeds, rays 1024, occlusion on and off, 3 weights x 30 queries".
std::string describeStudy(const Study& study);

}  // namespace privmap::batch
