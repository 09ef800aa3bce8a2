#pragma once
// Percentile bootstrap intervals for means, flat (one cluster: resample the rows) or two-level
// (several clusters, e.g. roadmaps: resample clusters, then rows within each picked cluster).
//
// Rows are ordered by cluster: `cluster_sizes` = {n_1, …, n_k} says cluster i holds the next n_i
// rows. One resample draws k clusters with replacement and, for each, n_i of its rows with
// replacement; the statistic is the mean of the finite values over every drawn row (a column's
// NaN rows are missing values, skipped as describe() skips them). The interval is the
// (1 − confidence)/2 and (1 + confidence)/2 quantiles of the resampled means (linear
// interpolation between order statistics). With k = 1 this is the ordinary bootstrap over rows.
//
// Every column is resampled with the same draws (the rows of a query stay together, so metrics
// of one table are resampled jointly). Resample b draws from its own counter-based stream,
// seeded by (settings.seed, stream, b), so the result is the same bytes for any thread count
// and any order of calls; callers give each table its own `stream`.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <string_view>
#include <vector>

namespace privmap::stats {

/// A confidence interval [low, high]; both NaN when it could not be computed (no values).
struct Interval {
  double low = std::numeric_limits<double>::quiet_NaN();
  double high = std::numeric_limits<double>::quiet_NaN();
  bool valid() const { return std::isfinite(low) && std::isfinite(high); }
  bool contains(double v) const { return valid() && low <= v && v <= high; }
};

struct BootstrapSettings {
  std::size_t resamples = 2000;  ///< >= 1
  double confidence = 0.95;      ///< in (0, 1)
  std::uint64_t seed = 1;
};

/// The method as the manifests and summaries record it: {"method", "resamples", "confidence",
/// "seed"} values, e.g. "percentile bootstrap" (flat) or "two-level percentile bootstrap".
std::string_view bootstrapMethod(std::size_t clusters);

/// A stream id for a named table (FNV-1a of the name), so that adding a table to a report
/// never changes the intervals of the others.
std::uint64_t streamOf(std::string_view name);

/// One interval per column (each column holds one value per row, sum(cluster_sizes) rows).
/// Columns with no finite value get an invalid interval. Throws std::invalid_argument when a
/// column's length differs from the row count or a cluster is empty.
std::vector<Interval> bootstrapMeanIntervals(std::span<const std::span<const double>> columns,
                                             std::span<const std::size_t> cluster_sizes,
                                             const BootstrapSettings& settings,
                                             std::uint64_t stream);

/// One column, one cluster: the ordinary percentile bootstrap of its mean.
Interval bootstrapMeanInterval(std::span<const double> values, const BootstrapSettings& settings,
                               std::uint64_t stream);

/// The q-quantile (q in [0, 1]) of sorted finite values, linear between order statistics
/// (type 7, numpy's default); NaN when empty.
double sortedQuantile(std::span<const double> sorted, double q);

}  // namespace privmap::stats
