#include "privmap/stats/variance_split.hpp"

#include <cmath>
#include <vector>

namespace privmap::stats {

VarianceSplit splitVariance(std::span<const double> values,
                            std::span<const std::size_t> cluster_sizes) {
  std::vector<std::vector<double>> clusters;
  std::size_t row = 0;
  for (const std::size_t n : cluster_sizes) {
    std::vector<double> c;
    for (std::size_t i = 0; i < n && row < values.size(); ++i, ++row)
      if (std::isfinite(values[row])) c.push_back(values[row]);
    if (!c.empty()) clusters.push_back(std::move(c));
  }
  VarianceSplit s;
  s.clusters = clusters.size();
  double grand = 0.0;
  for (const auto& c : clusters)
    for (const double v : c) {
      grand += v;
      ++s.values;
    }
  if (s.values < 2) return s;
  const double total_n = static_cast<double>(s.values);
  grand /= total_n;
  double ss_between = 0.0, ss_within = 0.0, sum_n2 = 0.0;
  for (const auto& c : clusters) {
    double m = 0.0;
    for (const double v : c) m += v;
    m /= static_cast<double>(c.size());
    ss_between += static_cast<double>(c.size()) * (m - grand) * (m - grand);
    for (const double v : c) ss_within += (v - m) * (v - m);
    sum_n2 += static_cast<double>(c.size() * c.size());
  }
  const double k = static_cast<double>(s.clusters);
  if (s.clusters < 2) {
    s.within = ss_within / (total_n - 1.0);
    return s;
  }
  const double within_df = total_n - k;
  s.within = within_df > 0 ? ss_within / within_df : 0.0;
  const double ms_between = ss_between / (k - 1.0);
  const double n0 = (total_n - sum_n2 / total_n) / (k - 1.0);
  s.between = std::max(0.0, (ms_between - s.within) / n0);
  if (s.between + s.within > 0.0) s.roadmap_share = s.between / (s.between + s.within);
  const double of_mean = s.between / k + s.within / total_n;
  if (of_mean > 0.0) s.roadmap_share_of_mean = (s.between / k) / of_mean;
  return s;
}

}  // namespace privmap::stats
