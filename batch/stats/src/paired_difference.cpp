#include "privmap/stats/paired_difference.hpp"

#include <cmath>
#include <stdexcept>
#include <vector>

namespace privmap::stats {

PairedDifference pairedDifference(std::span<const double> a, std::span<const double> b,
                                  std::span<const std::size_t> cluster_sizes,
                                  const BootstrapSettings& settings, std::uint64_t stream) {
  if (a.size() != b.size())
    throw std::invalid_argument("paired difference: columns of different lengths");
  // NaN keeps the row (and its cluster) in place, so the clusters still line up.
  std::vector<double> d(a.size(), std::numeric_limits<double>::quiet_NaN());
  PairedDifference p;
  double sum = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (std::isfinite(a[i]) && std::isfinite(b[i])) {
      d[i] = b[i] - a[i];
      sum += d[i];
      ++p.pairs;
    }
  if (p.pairs == 0) return p;
  p.mean = sum / static_cast<double>(p.pairs);
  const std::span<const double> columns[] = {d};
  p.interval = bootstrapMeanIntervals(columns, cluster_sizes, settings, stream)[0];
  p.test = wilcoxonSignedRank(d);
  return p;
}

}  // namespace privmap::stats
