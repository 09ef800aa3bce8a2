#include "privmap/fronts/front_stage.hpp"

#include <sstream>

#include "privmap/foundation/input_error.hpp"
#include "privmap/foundation/statistics.hpp"
#include "privmap/foundation/stopwatch.hpp"
#include "privmap/foundation/text_format.hpp"

namespace privmap::batch {

namespace {

/// Median and max over solved queries of a size.
std::string sizes(const TradeOffResult& r, std::size_t (*size)(const QueryTradeOff&)) {
  const Distribution d = describe(perSolvedQuery(r, size));
  return "median " + fixed(d.median, 0) + " / max " + fixed(d.max, 0);
}

std::vector<QueryHull> hullsOf(const TradeOffResult& result) {
  std::vector<QueryHull> hulls;
  for (const QueryTradeOff& t : result.queries) hulls.push_back(t.hull);
  return hulls;
}

}  // namespace

void requireValidFrontSettings(const FrontSettings& settings, std::string_view lift_hint) {
  // The queries and the weights summarised by lookup are a sweep's, with its limits.
  requireValidSweepSettings(settings, lift_hint);
  for (const double b : settings.budgets) requireValidLengthBudget(b, "--budgets");
}

FrontRun runFrontStage(const scenes::LoadedScene& scene, const roadmap::Roadmap& roadmap,
                       const LabelFile& labels, const FrontSettings& settings,
                       const Progress& progress, const SweepInputNames& names) {
  requireValidFrontSettings(settings);
  FrontRun run;
  static_cast<StageQueries&>(run) =
      drawStageQueries(scene, roadmap, labels, settings, progress, names);

  // The front of what the weights see: the focus's cameras and targets (V: the targets').
  if (std::abs(settings.focus.others_weight) != 1.0)
    throw InputError(
        "focus.others_weight: a trade-off front weighs one seen length against "
        "the unseen; a third weight for the others has no front");
  FocusedSweep focused =
      focusSweep(roadmap.graph, labels, names.labels, run.queries, settings.focus, "focus");
  run.queries = std::move(focused.queries);
  const EdgeMeasures& edges = *focused.edges;
  const std::size_t regions = labels.info.regions.size();
  run.result = computeTradeOffs(roadmap.graph, edges, regions, run.queries,
                                {settings.full, settings.threads}, labels.labels.blocked, progress);
  run.at_weights =
      sweepFromHulls(hullsOf(run.result), run.queries, edges, regions, settings.weights);
  for (const QueryTradeOff& t : run.result.queries) run.solved += t.hull.solved;
  return run;
}

std::string describeFronts(const FrontRun& run) {
  const TradeOffResult& r = run.result;
  const double searches =
      describe(perSolvedQuery(r, [](const QueryTradeOff& t) { return t.hull.searches; })).mean;
  std::ostringstream s;
  s << r.queries.size() << " queries, " << run.solved << " solved (" << run.unattached
    << " unattached), hull "
    << sizes(r, [](const QueryTradeOff& t) { return t.hull.vertices.size(); }) << " vertices in "
    << fixed(searches, 1) << " weighted searches a query";
  if (r.full)
    s << ", full front " << sizes(r, [](const QueryTradeOff& t) { return t.frontSize(); })
      << " paths";
  s << ", queries " << fixed(run.query_seconds, 1) << " s, fronts " << fixed(r.seconds, 2) << " s";
  return s.str();
}

}  // namespace privmap::batch
