// The paper's claims (section V) judged on each study's intervals (run_report.hpp).

#include <algorithm>
#include <cmath>
#include <tuple>

#include "privmap/experiment/report_numbers.hpp"
#include "privmap/experiment/run_report.hpp"

namespace privmap::batch {

namespace {

using nlohmann::json;
using stats::Interval;

/// The measure's mean is below `threshold`, judged on its interval (on the mean alone when
/// there is none: a summary written before intervals).
Verdict below(double mean, const Interval& i, double threshold) {
  if (!i.valid())
    return std::isfinite(mean) && mean < threshold ? Verdict::Holds : Verdict::DoesNotHold;
  if (i.high < threshold) return Verdict::Holds;
  if (i.low >= threshold) return Verdict::DoesNotHold;
  return Verdict::Inconclusive;
}

Verdict above(double mean, const Interval& i, double threshold) {
  if (!i.valid())
    return std::isfinite(mean) && mean > threshold ? Verdict::Holds : Verdict::DoesNotHold;
  if (i.low > threshold) return Verdict::Holds;
  if (i.high <= threshold) return Verdict::DoesNotHold;
  return Verdict::Inconclusive;
}

Verdict within(double mean, const Interval& i, double low, double high) {
  if (!i.valid()) return mean >= low && mean <= high ? Verdict::Holds : Verdict::DoesNotHold;
  if (i.low >= low && i.high <= high) return Verdict::Holds;
  if (i.high < low || i.low > high) return Verdict::DoesNotHold;
  return Verdict::Inconclusive;
}

/// All must hold for the claim to hold; one that does not hold decides it.
Verdict allOf(const std::vector<Verdict>& parts) {
  if (std::find(parts.begin(), parts.end(), Verdict::DoesNotHold) != parts.end())
    return Verdict::DoesNotHold;
  if (std::find(parts.begin(), parts.end(), Verdict::Inconclusive) != parts.end())
    return Verdict::Inconclusive;
  return Verdict::Holds;
}

/// Every preserving weight's mean of `metric` below 0.25%; the value shows the worst weight.
ClaimCheck preservingBelow(const StudyOutcome& s, const char* metric) {
  ClaimCheck c;
  std::vector<Verdict> parts;
  double worst = -1.0;
  Interval worst_interval;
  std::size_t count = 0;
  for (const json& entry : s.summary["weights"]) {
    if (entry["weight"].get<double>() <= 1.0 || !entry.contains(metric)) continue;
    c.applies = true;
    const double m = meanOf(entry, metric);
    const Interval i = intervalOf(entry, metric);
    parts.push_back(below(m, i, 0.0025));
    if (m > worst) std::tie(worst, worst_interval) = std::tie(m, i);
    count = entry[metric]["count"].get<std::size_t>();
  }
  c.verdict = allOf(parts);
  c.value = "max mean " + percent(worst) + intervalText(worst_interval, percent);
  if (std::string(metric) != "violation_fraction")
    c.value += " over " + std::to_string(count) + " queries";
  return c;
}

ClaimCheck preservingBelowQuarterPercent(const StudyOutcome& s) {
  return preservingBelow(s, "violation_fraction");
}

/// The same, on the queries whose start and goal are both out of view (a query end in view
/// makes every path violate, whatever the weight).
ClaimCheck preservingBelowQuarterPercentEndsOutOfView(const StudyOutcome& s) {
  return preservingBelow(s, "violation_fraction_ends_out_of_view");
}

ClaimCheck violatingAtMinusTwo(const StudyOutcome& s) {
  ClaimCheck c;
  if (const json* e = weightEntry(s.summary, -2.0)) {
    c.applies = true;
    const double v = meanOf(*e, "violation_fraction");
    const Interval i = intervalOf(*e, "violation_fraction");
    c.verdict = above(v, i, 0.58);
    c.value = "mean " + num(v) + intervalText(i);
  }
  return c;
}

ClaimCheck shortAtMinusTwo(const StudyOutcome& s) {
  ClaimCheck c;
  if (const json* e = weightEntry(s.summary, -2.0)) {
    c.applies = true;
    const json& m = (*e)["length_ratio_mean"];
    const double r = m.is_null() ? std::nan("") : m.get<double>();
    const Interval i = intervalJson(e->value("length_ratio_ci95", json()));
    c.verdict = below(r, i, 1.4);
    c.value = "ratio " + num(r) + intervalText(i);
  }
  return c;
}

/// A paired step's difference is above 0 (holds), below 0 (does not), or neither.
Verdict increases(const json& paired) {
  const Interval i = intervalJson(paired.value("ci95", json()));
  if (!i.valid()) return Verdict::Inconclusive;
  if (i.low > 0.0) return Verdict::Holds;
  if (i.high < 0.0) return Verdict::DoesNotHold;
  return Verdict::Inconclusive;
}

std::string differenceText(const json& paired) {
  const json& m = paired["mean_difference"];
  const double d = m.is_null() ? std::nan("") : m.get<double>();
  return (d > 0 ? "+" : "") + num(d) + intervalText(intervalJson(paired.value("ci95", json())));
}

ClaimCheck growsWithMagnitude(const StudyOutcome& s) {
  ClaimCheck c;
  if (!s.summary.contains("violating_steps") || s.summary["violating_steps"].empty()) return c;
  c.applies = true;
  std::vector<Verdict> parts;
  std::string fractions, lengths;
  for (const json& step : s.summary["violating_steps"]) {
    parts.push_back(increases(step["violation_fraction"]));
    parts.push_back(increases(step["length"]));
    fractions += (fractions.empty() ? "" : ", ") + differenceText(step["violation_fraction"]);
    lengths += (lengths.empty() ? "" : ", ") + differenceText(step["length"]);
  }
  c.verdict = allOf(parts);
  c.value = "Δ violation " + fractions + "; Δ length " + lengths;
  return c;
}

ClaimCheck agnosticQuarter(const StudyOutcome& s) {
  ClaimCheck c;
  if (s.regions != 3) return c;
  const json* e = weightEntry(s.summary, 1.0);
  if (!e) e = weightEntry(s.summary, -1.0);
  if (!e) return c;
  c.applies = true;
  const double v = meanOf(*e, "violation_fraction");
  const Interval i = intervalOf(*e, "violation_fraction");
  c.verdict = within(v, i, 0.20, 0.30);
  c.value = "mean " + num(v) + intervalText(i);
  return c;
}

}  // namespace

std::string verdictText(Verdict v) {
  switch (v) {
    case Verdict::Holds:
      return "✅ holds";
    case Verdict::DoesNotHold:
      return "❌ does not hold";
    case Verdict::Inconclusive:
      break;
  }
  return "❔ inconclusive";
}

std::vector<Claim> checkPaperClaims(const std::vector<StudyOutcome>& all) {
  std::vector<StudyOutcome> studies;
  for (const StudyOutcome& s : all)
    if (!s.crowd) studies.push_back(s);
  struct Rule {
    const char* text;
    ClaimCheck (*check)(const StudyOutcome&);
  };
  const Rule rules[] = {
      {"Privacy-preserving weights (w > 1) keep violations below 0.25% (mean violation fraction)",
       preservingBelowQuarterPercent},
      {"… the same on the queries whose start and goal are out of view (privmap's check: an end "
       "in view violates whatever the weight)",
       preservingBelowQuarterPercentEndsOutOfView},
      {"At w = −2 violations exceed 0.58 on average", violatingAtMinusTwo},
      {"… while the paths stay under 1.4× the agnostic length (mean paired ratio)",
       shortAtMinusTwo},
      {"Violation and length grow with the weight's magnitude on the violating side (paired "
       "steps −2 → −5 → −10)",
       growsWithMagnitude},
      {"With 3 privacy regions the agnostic paths violate about a quarter of the time "
       "(mean violation fraction in 0.20–0.30)",
       agnosticQuarter}};
  std::vector<Claim> claims;
  for (const Rule& rule : rules) {
    Claim claim{rule.text, {}};
    for (const StudyOutcome& s : studies) claim.checks.push_back(rule.check(s));
    claims.push_back(std::move(claim));
  }
  return claims;
}

}  // namespace privmap::batch
