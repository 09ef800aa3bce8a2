#pragma once
// The Wilcoxon signed-rank test of paired differences d_i (e.g. a query's violation fraction
// with occlusion minus without): are they centred on zero?
//
// Zero differences are dropped (Wilcoxon's convention, scipy's zero_method="wilcox"); the
// others are ranked by |d| with tied magnitudes sharing their mean rank. W+ is the sum of the
// ranks of the positive differences. The two-sided p-value is exact (the distribution of W+
// over all 2^n sign patterns) for n <= 50 without ties, and otherwise the normal approximation
// with the tie-corrected variance n(n+1)(2n+1)/24 − Σ(t³ − t)/48, without continuity
// correction (scipy.stats.wilcoxon agrees: its default is the same but for tied differences
// with n <= 50, which it treats as exact though the exact table assumes no ties).

#include <cstddef>
#include <span>

namespace privmap::stats {

struct SignedRankTest {
  std::size_t n = 0;       ///< non-zero differences
  double w_plus = 0.0;     ///< sum of the ranks of the positive differences
  double statistic = 0.0;  ///< min(W+, W−), the statistic scipy reports
  double z = 0.0;          ///< (W+ − n(n+1)/4) / sd; 0 with the exact test or n = 0
  double p_value = 1.0;    ///< two-sided; 1 when n = 0
  bool exact = false;
};

/// Of the finite differences (NaN skipped).
SignedRankTest wilcoxonSignedRank(std::span<const double> differences);

}  // namespace privmap::stats
