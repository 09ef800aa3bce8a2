#pragma once
// The per-query results the summaries are computed from, of one sweep or of several replicate
// sweeps pooled (the same weights, each a roadmap seed x query seed): one row per query, one
// column per measure and weight, NaN where a query is unsolved (or, for the out-of-view
// fraction, where an end is in view). Rows are grouped by roadmap: the query replicates of one
// roadmap follow each other, so the bootstrap can resample roadmaps, then queries
// (privmap/stats/bootstrap.hpp).

#include <cstddef>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "privmap/stats/bootstrap.hpp"
#include "privmap/stats/paired_difference.hpp"
#include "privmap/sweep/sweep.hpp"

namespace privmap::batch {

/// One weight's columns, one value per row.
struct WeightColumns {
  std::vector<double> violation_fraction;
  std::vector<double> violation_fraction_ends_out_of_view;  ///< NaN when an end is in view
  std::vector<double> length;
  std::vector<double> length_ratio;       ///< length / the same query's agnostic length
  std::vector<double> exposure;           ///< NaN without the rays model
  std::vector<std::vector<double>> seen;  ///< per region: length during which it was seen
  std::size_t solved = 0;
};

struct RunTable {
  std::vector<double> weights;
  std::vector<std::size_t> roadmap_rows;     ///< rows of each roadmap replicate, in order
  std::vector<std::uint64_t> roadmap_seeds;  ///< one per roadmap replicate
  std::vector<WeightColumns> columns;        ///< per weight, in `weights` order
  std::size_t rows() const;
  /// Appends an empty row of NaNs (solved counts unchanged); callers fill it.
  void addRow(std::size_t regions);
};

/// {"pairs", "mean_difference", "ci95": [low, high], "wilcoxon": {"n", "statistic", "p_value",
/// "exact"}}: a paired comparison as the summaries record it.
nlohmann::json pairedDifferenceJson(const stats::PairedDifference& p);

/// A sweep's results as a table of one roadmap (seed recorded as `roadmap_seed`).
RunTable runTable(const SweepResult& result, std::size_t regions, std::uint64_t roadmap_seed = 0);

/// How the summaries' intervals are computed, for manifests: {"method", "confidence",
/// "resamples", "seed", "roadmaps", "rows"}.
nlohmann::json intervalsJson(const RunTable& table, const stats::BootstrapSettings& settings);

/// summary.json of the table (format "privmap-sweep-summary", fields in the README): per
/// weight the distribution of each measure with the bootstrap interval of its mean
/// ("mean_ci95": [low, high], flat over queries for one roadmap, two-level over roadmaps and
/// queries for several), the paired difference from the agnostic weight on the same queries
/// (when the weights include 1) with its interval and Wilcoxon signed-rank test, and with
/// several roadmaps each roadmap's mean and the roadmap/query variance split; at the top, the
/// paired steps between successive violating weights (−2 → −5 → −10) and "intervals".
nlohmann::json runTableSummary(const RunTable& table, const std::vector<std::string>& regions,
                               bool has_exposure, const stats::BootstrapSettings& settings);

}  // namespace privmap::batch
