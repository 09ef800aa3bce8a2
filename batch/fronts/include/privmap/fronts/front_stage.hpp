#pragma once
// The front stage as one library call: a scene, its roadmap and the roadmap's labels in
// (checked against each other, as the sweep checks them), the sweep's queries drawn and
// connected once, and every query's trade-off out. `privmap front` and the experiment runner
// both call it; writing the front folder is theirs.

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "privmap/foundation/progress.hpp"
#include "privmap/fronts/hull_sweep.hpp"
#include "privmap/fronts/length_budgets.hpp"
#include "privmap/fronts/trade_offs.hpp"
#include "privmap/labels/privacy_cost.hpp"
#include "privmap/sweep/sweep_stage.hpp"

namespace privmap::batch {

/// A sweep's settings (the same queries; its weights are summarised by lookup on the hulls)
/// and what the fronts add.
struct FrontSettings : SweepSettings {
  bool full = false;  ///< also the full Pareto front, and the budget answers
  std::vector<double> budgets = defaultLengthBudgets();  ///< each > 1 (used with `full`)
};

struct FrontRun : StageQueries {
  TradeOffResult result;
  HullSweep at_weights;    ///< the lookups at settings.weights
  std::size_t solved = 0;  ///< queries with a path
};

/// InputError "--queries: …" / "--budgets: …" / "--weights: …" for settings it cannot run; a
/// size over its default limit says how to lift it with `lift_hint`.
void requireValidFrontSettings(const FrontSettings& settings,
                               std::string_view lift_hint = kCommandLineLiftHint);

/// Checks settings and inputs (requireSweepInputsMatch), draws the queries as the sweep does
/// (drawStageQueries), computes every trade-off. Cancellable between queries.
FrontRun runFrontStage(const scenes::LoadedScene& scene, const roadmap::Roadmap& roadmap,
                       const LabelFile& labels, const FrontSettings& settings,
                       const Progress& progress = {}, const SweepInputNames& names = {});

/// "100 queries, 100 solved (0 unattached), hull median 6 / max 14 vertices in 9.4 weighted
/// searches a query, full front median 40 / max 310 paths, queries 0.9 s, fronts 1.9 s"
/// (sizes and searches over the solved queries)
std::string describeFronts(const FrontRun& run);

}  // namespace privmap::batch
