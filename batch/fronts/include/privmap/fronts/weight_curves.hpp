#pragma once
// The sweep's means as exact functions of the weight: over all queries, the mean and median
// violation fraction and length ratio of the paths optimal at w, for every w with |w| ≥ 1.
//
// Each query's answer changes only at its hull's breakpoints, so the curves are step functions
// whose steps are the union of all breakpoints: between two consecutive ones every query keeps
// its path. Steps follow the lookup's tie rule ((from, to] in |w|, the first [1, to]).

#include <cstddef>
#include <vector>

#include "privmap/fronts/trade_offs.hpp"

namespace privmap::batch {

struct CurveStep {
  bool preserving = true;       ///< w ≥ 1; else w ≤ −1
  double from = 1.0, to = 1.0;  ///< the step in |w| (to may be +inf)
  std::size_t solved = 0;       ///< queries with a path
  double violation_fraction_mean = 0.0, violation_fraction_median = 0.0;
  double length_ratio_mean = 0.0, length_ratio_median = 0.0;  ///< L / the agnostic L
};

/// The preserving side's steps by |w| ascending, then the violating side's.
std::vector<CurveStep> weightCurves(const TradeOffResult& result);

}  // namespace privmap::batch
