#include "privmap/stats/bootstrap.hpp"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <stdexcept>
#include <string>

#include "resample_stream.hpp"

namespace privmap::stats {

std::string_view bootstrapMethod(std::size_t clusters) {
  return clusters > 1 ? "two-level percentile bootstrap (roadmaps, then queries within each)"
                      : "percentile bootstrap over queries";
}

std::uint64_t streamOf(std::string_view name) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (const char c : name) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ull;
  }
  return h;
}

double sortedQuantile(std::span<const double> sorted, double q) {
  if (sorted.empty()) return std::numeric_limits<double>::quiet_NaN();
  const double position = q * static_cast<double>(sorted.size() - 1);
  const std::size_t below = static_cast<std::size_t>(std::floor(position));
  const std::size_t above = std::min(below + 1, sorted.size() - 1);
  const double t = position - static_cast<double>(below);
  return sorted[below] + t * (sorted[above] - sorted[below]);
}

std::vector<Interval> bootstrapMeanIntervals(std::span<const std::span<const double>> columns,
                                             std::span<const std::size_t> cluster_sizes,
                                             const BootstrapSettings& settings,
                                             std::uint64_t stream) {
  std::vector<std::size_t> starts;
  std::size_t rows = 0;
  for (const std::size_t n : cluster_sizes) {
    if (n == 0) throw std::invalid_argument("bootstrap: an empty cluster");
    starts.push_back(rows);
    rows += n;
  }
  for (const auto& column : columns)
    if (column.size() != rows)
      throw std::invalid_argument("bootstrap: a column of " + std::to_string(column.size()) +
                                  " values for " + std::to_string(rows) + " rows");
  if (settings.resamples == 0 || !(settings.confidence > 0.0 && settings.confidence < 1.0))
    throw std::invalid_argument("bootstrap: resamples >= 1 and confidence in (0, 1)");

  const std::size_t k = cluster_sizes.size(), c = columns.size(), b_count = settings.resamples;
  // means[col * b_count + b]: each resample writes only its own slots.
  std::vector<double> means(c * b_count, std::numeric_limits<double>::quiet_NaN());
  tbb::parallel_for(std::size_t{0}, b_count, [&](std::size_t b) {
    detail::ResampleStream draw(settings.seed, stream, b);
    std::vector<double> sum(c, 0.0);
    std::vector<std::size_t> count(c, 0);
    for (std::size_t pick = 0; pick < k; ++pick) {
      const std::size_t cluster = k == 1 ? 0 : draw.below(k);
      const std::size_t n = cluster_sizes[cluster], start = starts[cluster];
      for (std::size_t i = 0; i < n; ++i) {
        const std::size_t row = start + draw.below(n);
        for (std::size_t col = 0; col < c; ++col) {
          const double v = columns[col][row];
          if (std::isfinite(v)) {
            sum[col] += v;
            ++count[col];
          }
        }
      }
    }
    for (std::size_t col = 0; col < c; ++col)
      if (count[col]) means[col * b_count + b] = sum[col] / static_cast<double>(count[col]);
  });

  const double tail = (1.0 - settings.confidence) / 2.0;
  std::vector<Interval> intervals(c);
  for (std::size_t col = 0; col < c; ++col) {
    std::vector<double> sorted;
    sorted.reserve(b_count);
    for (std::size_t b = 0; b < b_count; ++b)
      if (std::isfinite(means[col * b_count + b])) sorted.push_back(means[col * b_count + b]);
    // A column missing from most resamples (nearly no values) has no meaningful interval.
    if (sorted.size() * 2 < b_count) continue;
    std::sort(sorted.begin(), sorted.end());
    intervals[col] = {sortedQuantile(sorted, tail), sortedQuantile(sorted, 1.0 - tail)};
  }
  return intervals;
}

Interval bootstrapMeanInterval(std::span<const double> values, const BootstrapSettings& settings,
                               std::uint64_t stream) {
  const std::span<const double> columns[] = {values};
  const std::size_t sizes[] = {values.size()};
  if (values.empty()) return {};
  return bootstrapMeanIntervals(columns, sizes, settings, stream)[0];
}

}  // namespace privmap::stats
