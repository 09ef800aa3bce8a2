#pragma once
// The sweep stage as one library call: a scene, its roadmap and the roadmap's labels in
// (checked against each other), the queries drawn and connected once and answered for every
// weight out. `privmap sweep` and the experiment runner both call it; writing the sweep folder
// is theirs.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "privmap/foundation/progress.hpp"
#include "privmap/foundation/setting_check.hpp"
#include "privmap/labels/label_file.hpp"
#include "privmap/labels/privacy_cost.hpp"
#include "privmap/scenes/loaded_scene.hpp"
#include "privmap/stats/bootstrap.hpp"
#include "privmap/sweep/sweep.hpp"
#include "privmap/sweep/sweep_focus.hpp"
#include "privmap/sweep/sweep_queries.hpp"

namespace privmap::batch {

struct SweepSettings {
  std::vector<double> weights = paperWeights();  ///< each |w| >= 1, distinct
  std::size_t queries = 100;
  std::uint64_t seed = 1;              ///< the queries' seed
  bool query_vertices = false;         ///< query ends are roadmap vertices (no connections)
  std::size_t threads = 0;             ///< 0: all cores
  bool allow_large = false;            ///< lift the default work-size limits (checkQueryCount)
  stats::BootstrapSettings intervals;  ///< how summary.json's intervals are computed
  /// Answer only queries [first_query, first_query + query_count) of the `queries` drawn
  /// (query_count = 0: to the last): a shard of a sweep, whose records are those of the same
  /// queries in the whole sweep.
  std::size_t first_query = 0, query_count = 0;
  /// The cameras and people the weights see (sweep_focus.hpp; whole: every camera, anyone).
  SweepFocus focus;
  /// How errors name the focus's fields (sweep_focus.hpp): "focus" or "--" (the command line).
  std::string focus_field = "focus";
};

/// Queries: 1 to 100000 by default (1000 times the paper's), at most 100 million with
/// allow_large (every query's ends and paths are held in memory).
SettingCheck checkQueryCount(double queries, bool allow_large);
/// Weights: 1 to 10000 in a list by default, at most 1 million with allow_large.
SettingCheck checkWeightCount(double weights, bool allow_large);

/// What every stage on labels starts from: its queries, drawn, connected and labelled once.
struct StageQueries {
  std::vector<SweepQuery> queries;
  double query_seconds = 0.0;  ///< drawing, connecting and labelling the queries
  std::size_t unattached = 0;  ///< queries with an end that could not join the roadmap
};

struct SweepRun : StageQueries {
  SweepResult result;
  std::size_t solved = 0;  ///< (query, weight) pairs with a path
};

/// The names of a sweep's three inputs, for errors ("scene.yaml", "r.roadmap", "l.labels").
struct SweepInputNames {
  std::string scene = "scene", roadmap = "roadmap", labels = "labels";
};

/// InputError "--weights: …" / "--queries: …" for settings the sweep cannot run; a size
/// over its default limit says how to lift it with `lift_hint`.
void requireValidSweepSettings(const SweepSettings& settings,
                               std::string_view lift_hint = kCommandLineLiftHint);

/// Refuses (InputError naming both files) a roadmap not built in this scene, or labels not
/// computed for this roadmap or for this scene's regions, camera and occluders.
void requireSweepInputsMatch(const scenes::LoadedScene& scene, const roadmap::Roadmap& roadmap,
                             const LabelFile& labels, const SweepInputNames& names = {});

/// How every stage on labels starts: refuses inputs that do not match (requireSweepInputsMatch),
/// then draws the queries by the settings' count, seed and query_vertices (makeQueries on
/// `threads`), connected and labelled with the labels' own camera settings and resolution, as
/// runSweepStage answers them; Cancelled when `progress` was cancelled meanwhile. Other stages
/// on the same labels (trade-off fronts, planner studies) draw the same queries this way.
StageQueries drawStageQueries(const scenes::LoadedScene& scene, const roadmap::Roadmap& roadmap,
                              const LabelFile& labels, const SweepSettings& settings,
                              const Progress& progress = {}, const SweepInputNames& names = {});

/// Checks settings and inputs, draws the queries, connects them with the labels' own camera
/// settings, and answers every (query, weight). Cancellable between queries.
SweepRun runSweepStage(const scenes::LoadedScene& scene, const roadmap::Roadmap& roadmap,
                       const LabelFile& labels, const SweepSettings& settings,
                       const Progress& progress = {}, const SweepInputNames& names = {});

/// "100 queries x 7 weights, 700/700 solved (0 queries unattached), queries 1.2 s (connected
/// and labelled once), searches 0.30 s"
std::string describeSweep(const SweepRun& run);

}  // namespace privmap::batch
