#pragma once
// Summary statistics of a sample, as the sweep summaries and reports print them.

#include <nlohmann/json.hpp>
#include <span>

namespace privmap {

struct Distribution {
  std::size_t count = 0;
  double mean = 0.0, median = 0.0;
  double std = 0.0;           ///< sample standard deviation (n − 1), 0 for fewer than 2 values
  double q1 = 0.0, q3 = 0.0;  ///< quartiles, linear interpolation between order statistics
  double min = 0.0, max = 0.0;
};

/// Of the finite values (NaN and infinities are skipped). All zeros when none are finite.
Distribution describe(std::span<const double> values);

/// {"count", "mean", "median", "std", "q1", "q3", "min", "max"}; null fields when count = 0.
nlohmann::json toJson(const Distribution& d);

}  // namespace privmap
