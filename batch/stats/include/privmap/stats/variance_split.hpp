#pragma once
// How much of the spread of a per-query measure comes from the roadmap and how much from the
// queries: the one-way random-effects model y_ij = μ + a_i + e_ij (roadmap i, query j), its
// variance components estimated by the ANOVA method of moments (unequal cluster sizes:
// n0 = (N − Σ n_i² / N) / (k − 1); a negative between-roadmap estimate is set to 0).

#include <cstddef>
#include <span>

namespace privmap::stats {

struct VarianceSplit {
  std::size_t clusters = 0, values = 0;
  double between = 0.0;  ///< σ²_roadmap: variance of the roadmaps' true means
  double within = 0.0;   ///< σ²_queries: variance of queries around their roadmap's mean
  /// σ²_roadmap / (σ²_roadmap + σ²_queries): the share of one run's spread due to the
  /// roadmap (the intraclass correlation); 0 when both are 0.
  double roadmap_share = 0.0;
  /// The roadmap's share of the variance of the grand mean, (σ²_roadmap / k) /
  /// (σ²_roadmap / k + σ²_queries / N): what more roadmaps, rather than more queries, would
  /// shrink.
  double roadmap_share_of_mean = 0.0;
};

/// Rows ordered by cluster as in bootstrap.hpp; NaN values skipped (a cluster left with no
/// value is dropped). Fewer than 2 clusters: between = 0, within = the sample variance.
VarianceSplit splitVariance(std::span<const double> values,
                            std::span<const std::size_t> cluster_sizes);

}  // namespace privmap::stats
