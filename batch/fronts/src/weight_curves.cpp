#include "privmap/fronts/weight_curves.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "privmap/foundation/statistics.hpp"

namespace privmap::batch {

namespace {

/// Every finite breakpoint on one side, ascending and distinct.
std::vector<double> breakpoints(const TradeOffResult& result, bool preserving) {
  std::vector<double> out;
  for (const QueryTradeOff& t : result.queries)
    for (const WeightInterval& i : preserving ? t.hull.preserving : t.hull.violating)
      if (!i.empty() && std::isfinite(i.to)) out.push_back(i.to);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

/// The step (from, to]: every solved query's path at |w| = to, which holds on the whole step.
CurveStep step(const TradeOffResult& result, bool preserving, double from, double to) {
  CurveStep s{preserving, from, to};
  std::vector<double> fraction, ratio;
  const double w = preserving ? to : -to;
  for (const QueryTradeOff& t : result.queries) {
    if (!t.hull.solved) continue;
    const FrontPoint& p = t.hull.vertices[lookupWeight(t.hull, w)];
    const double agnostic = t.hull.agnosticPoint().length();
    fraction.push_back(p.path.violationFraction());
    ratio.push_back(agnostic > 0.0 ? p.length() / agnostic : 1.0);
  }
  const Distribution f = describe(fraction), r = describe(ratio);
  s.solved = f.count;
  s.violation_fraction_mean = f.mean;
  s.violation_fraction_median = f.median;
  s.length_ratio_mean = r.mean;
  s.length_ratio_median = r.median;
  return s;
}

}  // namespace

std::vector<CurveStep> weightCurves(const TradeOffResult& result) {
  std::vector<CurveStep> steps;
  for (const bool preserving : {true, false}) {
    double from = 1.0;
    for (const double to : breakpoints(result, preserving)) {
      steps.push_back(step(result, preserving, from, to));
      from = to;
    }
    steps.push_back(step(result, preserving, from, std::numeric_limits<double>::infinity()));
  }
  return steps;
}

}  // namespace privmap::batch
