#pragma once
// The files of a front folder (columns and fields documented in docs/fronts.md):
//  - fronts.csv: one row per query × front point (hull vertices and, with the full front, the
//    paths no weight finds), by V ascending, with each hull vertex's interval of w per side;
//  - budgets.csv (full front): per query × length budget, the careful planner's and the
//    double agent's choice, on the front and on the hull alone;
//  - curves.csv: the mean and median violation fraction and length ratio as step functions of w;
//  - timings.csv: per query, the hull's and the front's time and work (kept apart: times differ
//    between runs, so every other file is the same bytes on every run and thread count);
//  - summary.json: hull and front sizes, the budget answers' means, and per weight asked the
//    lookups' distributions in the sweep summary's own format;
//  - paths.jsonl (optional): every front path's roadmap vertices and configurations.
// A query with no path has one row (solved 0) in fronts.csv and budgets.csv.

#include <nlohmann/json.hpp>
#include <span>
#include <string>
#include <vector>

#include "privmap/fronts/hull_sweep.hpp"
#include "privmap/fronts/trade_offs.hpp"
#include "privmap/fronts/weight_curves.hpp"

namespace privmap::batch {

/// `has_exposure`: the labels came from the rays model (else the exposure column is empty).
std::string frontsCsv(const TradeOffResult& result, bool has_exposure);

std::string budgetsCsv(const TradeOffResult& result, std::span<const double> budgets);

std::string curvesCsv(const std::vector<CurveStep>& steps);

std::string frontTimingsCsv(const TradeOffResult& result);

/// `at_weights`: the lookups at the weights to summarise (sweepFromHulls); `regions` the
/// region names.
nlohmann::json frontSummary(const TradeOffResult& result, const HullSweep& at_weights,
                            std::span<const double> budgets,
                            const std::vector<std::string>& regions, bool has_exposure);

/// One JSON object per front path: {"query", "point", "supported", "vertices",
/// "configurations": [start, roadmap vertices..., goal]}.
std::string frontPathsJsonl(const TradeOffResult& result, const roadmap::RoadmapGraph& graph,
                            std::span<const SweepQuery> queries);

/// Every query's front points in fronts.csv order: hull vertices and the others merged by
/// (V, U), each with its hull vertex index (or none).
struct FrontRow {
  const FrontPoint* point = nullptr;
  std::size_t hull_vertex = 0;
  bool supported = false;
};
std::vector<FrontRow> frontRows(const QueryTradeOff& t);

}  // namespace privmap::batch
