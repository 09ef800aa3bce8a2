#include "privmap/audit/implied_weights.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "privmap/labels/privacy_cost.hpp"

namespace privmap::batch {

namespace {

constexpr double kRounding = 1e-9;
// λ = w² spans [1/W², W²] for the weights the cost model allows (|w| ≤ W).
constexpr double kLambdaMax = kMaxPrivacyWeight * kMaxPrivacyWeight;
constexpr double kLambdaMin = 1.0 / kLambdaMax;

double best(std::span<const FrontPoint> hull, double lambda) {
  double g = INFINITY;
  for (const FrontPoint& p : hull) g = std::min(g, lambda * p.violation() + p.unseen);
  return g;
}

/// Where g changes slope (the hull's breakpoints), |w| = 1 and the two ends, ascending.
std::vector<double> candidates(std::span<const FrontPoint> hull) {
  std::vector<double> lambdas{kLambdaMin, 1.0, kLambdaMax};
  for (std::size_t k = 0; k + 1 < hull.size(); ++k) {
    const double dv = hull[k + 1].violation() - hull[k].violation();
    const double lambda = (hull[k].unseen - hull[k + 1].unseen) / dv;
    if (dv > 0.0 && lambda > kLambdaMin && lambda < kLambdaMax) lambdas.push_back(lambda);
  }
  std::sort(lambdas.begin(), lambdas.end());
  lambdas.erase(std::unique(lambdas.begin(), lambdas.end()), lambdas.end());
  return lambdas;
}

struct LambdaRange {
  double lo = INFINITY, hi = -INFINITY;
  bool empty() const noexcept { return !(lo <= hi); }
};

/// The λ where f(λ) ≤ factor · g(λ). h = f − factor · g is linear between candidates, so the
/// set is found piece by piece; convexity makes it one range.
LambdaRange within(std::span<const FrontPoint> hull, const std::vector<double>& lambdas,
                   double violation, double unseen, double factor) {
  const auto h = [&](double lambda) {
    return lambda * violation + unseen - factor * best(hull, lambda);
  };
  LambdaRange range;
  const auto take = [&](double a, double b) {
    range.lo = std::min(range.lo, a);
    range.hi = std::max(range.hi, b);
  };
  for (std::size_t i = 0; i + 1 < lambdas.size(); ++i) {
    const double a = lambdas[i], b = lambdas[i + 1], ha = h(a), hb = h(b);
    if (ha <= 0.0 && hb <= 0.0)
      take(a, b);
    else if (ha <= 0.0)
      take(a, a + (b - a) * ha / (ha - hb));
    else if (hb <= 0.0)
      take(b - (b - a) * hb / (hb - ha), b);
  }
  return range;
}

double clampWeight(double magnitude) { return std::clamp(magnitude, 1.0, kMaxPrivacyWeight); }

/// The range in λ as |w| intervals: λ ≥ 1 is w = √λ, λ ≤ 1 is |w| = 1/√λ.
void toWeights(const LambdaRange& r, WeightInterval& preserving, WeightInterval& violating) {
  preserving = violating = WeightInterval{};
  if (r.empty()) return;
  if (r.hi >= 1.0)
    preserving = {clampWeight(std::sqrt(std::max(r.lo, 1.0))), clampWeight(std::sqrt(r.hi))};
  if (r.lo <= 1.0)
    violating = {clampWeight(1.0 / std::sqrt(std::min(r.hi, 1.0))),
                 clampWeight(1.0 / std::sqrt(r.lo))};
}

}  // namespace

std::string_view verdictName(AuditVerdict verdict) noexcept {
  switch (verdict) {
    case AuditVerdict::preserving:
      return "privacy-preserving";
    case AuditVerdict::agnostic:
      return "agnostic";
    case AuditVerdict::violating:
      return "privacy-violating";
    case AuditVerdict::no_weight:
      break;
  }
  return "consistent with no weight";
}

WeightFit fitWeights(std::span<const FrontPoint> hull, double violation, double unseen,
                     double epsilon) {
  const std::vector<double> lambdas = candidates(hull);
  WeightFit fit;
  fit.epsilon = epsilon;
  toWeights(within(hull, lambdas, violation, unseen, 1.0 + kRounding), fit.optimal_preserving,
            fit.optimal_violating);
  const LambdaRange near =
      within(hull, lambdas, violation, unseen, (1.0 + epsilon) * (1.0 + kRounding));
  toWeights(near, fit.near_preserving, fit.near_violating);

  // On each piece f/g is a ratio of linear functions, monotone: its least value is at a
  // candidate. Among ties (within rounding), the one nearest |w| = 1.
  const auto gap = [&](double lambda) {
    const double g = best(hull, lambda);
    return g > 0.0 ? (lambda * violation + unseen) / g - 1.0 : 0.0;
  };
  double best_lambda = 1.0;
  fit.best_gap = fit.agnostic_gap = gap(1.0);
  for (const double lambda : lambdas) {
    const double d = gap(lambda);
    const bool tie = std::abs(d - fit.best_gap) <= kRounding;
    if ((d < fit.best_gap && !tie) ||
        (tie && std::abs(std::log(lambda)) < std::abs(std::log(best_lambda)))) {
      fit.best_gap = tie ? std::min(d, fit.best_gap) : d;
      best_lambda = lambda;
    }
  }
  fit.best_weight = best_lambda >= 1.0 ? std::sqrt(best_lambda) : -1.0 / std::sqrt(best_lambda);

  if (near.empty())
    fit.verdict = AuditVerdict::no_weight;
  else if (near.lo <= 1.0 && near.hi >= 1.0)
    fit.verdict = AuditVerdict::agnostic;
  else
    fit.verdict = near.lo > 1.0 ? AuditVerdict::preserving : AuditVerdict::violating;
  return fit;
}

}  // namespace privmap::batch
