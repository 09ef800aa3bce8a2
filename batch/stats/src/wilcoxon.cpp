#include "privmap/stats/wilcoxon.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

namespace privmap::stats {

namespace {

/// P(W+ <= w) and P(W+ >= w) under H0 for untied ranks 1..n, by counting sign patterns.
double exactTwoSided(std::size_t n, double w_plus) {
  const std::size_t max_sum = n * (n + 1) / 2;
  std::vector<double> ways(max_sum + 1, 0.0);
  ways[0] = 1.0;
  for (std::size_t r = 1; r <= n; ++r)
    for (std::size_t s = max_sum; s >= r; --s) ways[s] += ways[s - r];
  const double total = std::ldexp(1.0, static_cast<int>(n));
  const auto w = static_cast<std::size_t>(std::llround(w_plus));
  double low = 0.0, high = 0.0;
  for (std::size_t s = 0; s <= max_sum; ++s) {
    if (s <= w) low += ways[s];
    if (s >= w) high += ways[s];
  }
  return std::min(1.0, 2.0 * std::min(low, high) / total);
}

}  // namespace

SignedRankTest wilcoxonSignedRank(std::span<const double> differences) {
  std::vector<double> d;
  for (const double v : differences)
    if (std::isfinite(v) && v != 0.0) d.push_back(v);
  SignedRankTest t;
  t.n = d.size();
  if (t.n == 0) return t;

  std::vector<std::size_t> order(t.n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return std::abs(d[a]) < std::abs(d[b]); });
  double tie_term = 0.0;
  bool ties = false;
  for (std::size_t i = 0; i < t.n;) {
    std::size_t j = i;
    while (j + 1 < t.n && std::abs(d[order[j + 1]]) == std::abs(d[order[i]])) ++j;
    const double rank = (static_cast<double>(i + 1) + static_cast<double>(j + 1)) / 2.0;
    const double tied = static_cast<double>(j - i + 1);
    if (tied > 1) ties = true;
    tie_term += tied * tied * tied - tied;
    for (std::size_t k = i; k <= j; ++k)
      if (d[order[k]] > 0) t.w_plus += rank;
    i = j + 1;
  }
  const double n = static_cast<double>(t.n);
  const double total = n * (n + 1) / 2.0;
  t.statistic = std::min(t.w_plus, total - t.w_plus);
  if (t.n <= 50 && !ties) {
    t.exact = true;
    t.p_value = exactTwoSided(t.n, t.w_plus);
    return t;
  }
  const double variance = n * (n + 1) * (2 * n + 1) / 24.0 - tie_term / 48.0;
  if (variance <= 0.0) return t;
  t.z = (t.w_plus - total / 2.0) / std::sqrt(variance);
  t.p_value = std::min(1.0, std::erfc(std::abs(t.z) / std::sqrt(2.0)));
  return t;
}

}  // namespace privmap::stats
