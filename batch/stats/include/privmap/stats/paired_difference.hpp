#pragma once
// A paired comparison of two measurements of the same items (the same queries under two
// weights, two camera models or two planners): the differences b − a of the items where both
// are finite, their mean with a bootstrap interval (two-level over clusters, as in
// bootstrap.hpp) and the Wilcoxon signed-rank test of a zero median difference.

#include <cstddef>
#include <cstdint>
#include <span>

#include "privmap/stats/bootstrap.hpp"
#include "privmap/stats/wilcoxon.hpp"

namespace privmap::stats {

struct PairedDifference {
  std::size_t pairs = 0;                                   ///< items with both values finite
  double mean = std::numeric_limits<double>::quiet_NaN();  ///< mean of b − a over the pairs
  Interval interval;                                       ///< of that mean
  SignedRankTest test;                                     ///< of b − a
};

/// `a` and `b`: one value per row (rows ordered by cluster, cluster_sizes as in
/// bootstrap.hpp); a row where either is NaN is no pair. Throws std::invalid_argument when
/// the lengths differ from the row count.
PairedDifference pairedDifference(std::span<const double> a, std::span<const double> b,
                                  std::span<const std::size_t> cluster_sizes,
                                  const BootstrapSettings& settings, std::uint64_t stream);

}  // namespace privmap::stats
