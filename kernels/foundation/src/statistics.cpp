#include "privmap/foundation/statistics.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace privmap {

namespace {

/// The p-quantile of sorted values, interpolating linearly (numpy's and pandas' default).
double quantile(const std::vector<double>& sorted, double p) {
  const double h = p * static_cast<double>(sorted.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (h - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
}

}  // namespace

Distribution describe(std::span<const double> values) {
  std::vector<double> v;
  v.reserve(values.size());
  for (const double x : values)
    if (std::isfinite(x)) v.push_back(x);
  Distribution d;
  d.count = v.size();
  if (v.empty()) return d;
  std::sort(v.begin(), v.end());
  double sum = 0.0;
  for (const double x : v) sum += x;
  d.mean = sum / static_cast<double>(v.size());
  double squares = 0.0;
  for (const double x : v) squares += (x - d.mean) * (x - d.mean);
  d.std = v.size() > 1 ? std::sqrt(squares / static_cast<double>(v.size() - 1)) : 0.0;
  d.median = quantile(v, 0.5);
  d.q1 = quantile(v, 0.25);
  d.q3 = quantile(v, 0.75);
  d.min = v.front();
  d.max = v.back();
  return d;
}

nlohmann::json toJson(const Distribution& d) {
  if (d.count == 0)
    return {{"count", 0},    {"mean", nullptr}, {"median", nullptr}, {"std", nullptr},
            {"q1", nullptr}, {"q3", nullptr},   {"min", nullptr},    {"max", nullptr}};
  return {{"count", d.count}, {"mean", d.mean}, {"median", d.median}, {"std", d.std},
          {"q1", d.q1},       {"q3", d.q3},     {"min", d.min},       {"max", d.max}};
}

}  // namespace privmap
