#include "privmap/experiment/run_report.hpp"

#include <cmath>
#include <sstream>

#include "privmap/experiment/front_report.hpp"
#include "privmap/experiment/planner_report.hpp"
#include "privmap/foundation/text_format.hpp"

namespace privmap::batch {

namespace {

using nlohmann::json;

/// The summary entry of weight w, or null.
const json* weightEntry(const json& summary, double w) {
  if (!summary.contains("weights")) return nullptr;
  for (const json& entry : summary["weights"])
    if (entry["weight"].get<double>() == w) return &entry;
  return nullptr;
}

double mean(const json& entry, const char* metric) {
  const json& m = entry[metric]["mean"];
  return m.is_null() ? std::nan("") : m.get<double>();
}

double ratioMean(const json& entry) {
  const json& m = entry["length_ratio_mean"];
  return m.is_null() ? std::nan("") : m.get<double>();
}

/// 3 significant digits, fixed or scientific as suits the magnitude.
std::string num(double v) {
  if (!std::isfinite(v)) return "–";
  char text[32];
  std::snprintf(text, sizeof text, std::abs(v) >= 1e-3 || v == 0.0 ? "%.3g" : "%.2e", v);
  return text;
}

std::string percent(double v) { return std::isfinite(v) ? fixed(100.0 * v, 2) + "%" : "–"; }

ClaimCheck preservingBelowQuarterPercent(const StudyOutcome& s) {
  ClaimCheck c;
  double worst = -1.0;
  for (const json& entry : s.summary["weights"]) {
    if (entry["weight"].get<double>() <= 1.0) continue;
    c.applies = true;
    worst = std::max(worst, mean(entry, "violation_fraction"));
  }
  c.holds = c.applies && worst < 0.0025;
  c.value = "max mean " + percent(worst);
  return c;
}

/// The same, on the queries whose start and goal are both out of view (a query end in view
/// makes every path violate, whatever the weight).
ClaimCheck preservingBelowQuarterPercentEndsOutOfView(const StudyOutcome& s) {
  ClaimCheck c;
  double worst = -1.0;
  std::size_t count = 0;
  for (const json& entry : s.summary["weights"]) {
    if (entry["weight"].get<double>() <= 1.0 ||
        !entry.contains("violation_fraction_ends_out_of_view"))
      continue;
    c.applies = true;
    worst = std::max(worst, mean(entry, "violation_fraction_ends_out_of_view"));
    count = entry["violation_fraction_ends_out_of_view"]["count"].get<std::size_t>();
  }
  c.holds = c.applies && worst < 0.0025;
  c.value = "max mean " + percent(worst) + " over " + std::to_string(count) + " queries";
  return c;
}

ClaimCheck violatingAtMinusTwo(const StudyOutcome& s) {
  ClaimCheck c;
  if (const json* e = weightEntry(s.summary, -2.0)) {
    c.applies = true;
    const double v = mean(*e, "violation_fraction");
    c.holds = v > 0.58;
    c.value = "mean " + num(v);
  }
  return c;
}

ClaimCheck shortAtMinusTwo(const StudyOutcome& s) {
  ClaimCheck c;
  if (const json* e = weightEntry(s.summary, -2.0)) {
    c.applies = true;
    const double r = ratioMean(*e);
    c.holds = r < 1.4;
    c.value = "ratio " + num(r);
  }
  return c;
}

ClaimCheck growsWithMagnitude(const StudyOutcome& s) {
  ClaimCheck c;
  std::vector<std::pair<double, const json*>> violating;
  for (const json& entry : s.summary["weights"])
    if (entry["weight"].get<double>() < -1.0)
      violating.push_back({-entry["weight"].get<double>(), &entry});
  std::sort(violating.begin(), violating.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  if (violating.size() < 2) return c;
  c.applies = true;
  c.holds = true;
  std::string fractions, lengths;
  for (std::size_t i = 0; i < violating.size(); ++i) {
    const double f = mean(*violating[i].second, "violation_fraction");
    const double l = mean(*violating[i].second, "length");
    if (i) {
      c.holds = c.holds && f >= mean(*violating[i - 1].second, "violation_fraction") &&
                l >= mean(*violating[i - 1].second, "length");
      fractions += " ≤ ";
      lengths += " ≤ ";
    }
    fractions += num(f);
    lengths += num(l);
  }
  c.value = fractions + "; " + lengths;
  return c;
}

ClaimCheck agnosticQuarter(const StudyOutcome& s) {
  ClaimCheck c;
  if (s.regions != 3) return c;
  const json* e = weightEntry(s.summary, 1.0);
  if (!e) e = weightEntry(s.summary, -1.0);
  if (!e) return c;
  c.applies = true;
  const double v = mean(*e, "violation_fraction");
  c.holds = v >= 0.20 && v <= 0.30;
  c.value = "mean " + num(v);
  return c;
}

}  // namespace

/// The crowd study's cell of (size, weight), paths planned with occlusion; null when absent.
const json* crowdCell(const json& summary, std::size_t size, double weight) {
  if (!summary.contains("cells")) return nullptr;
  for (const json& c : summary["cells"])
    if (c["crowd_size"].get<std::size_t>() == size && c["weight"].get<double>() == weight &&
        c["planner"] == "occlusion")
      return &c;
  return nullptr;
}

double stat(const json* cell, const char* metric, const char* which) {
  if (!cell) return std::nan("");
  const json& v = (*cell)[metric][which];
  return v.is_null() ? std::nan("") : v.get<double>();
}

/// Mean over a size's instances of a per-instance field of the summary.
double instanceMean(const json& summary, std::size_t size, const char* field) {
  double sum = 0.0;
  std::size_t n = 0;
  for (const json& i : summary["instances"])
    if (i["crowd_size"].get<std::size_t>() == size) {
      sum += i[field].get<double>();
      ++n;
    }
  return n ? sum / static_cast<double>(n) : std::nan("");
}

void crowdSection(std::ostream& md, const StudyOutcome& s) {
  const json& sum = s.summary;
  if (!sum.contains("sizes") || sum["sizes"].empty()) {
    md << "(no crowd results)\n";
    return;
  }
  const auto sizes = sum["sizes"].get<std::vector<std::size_t>>();
  const auto weights = sum["weights"].get<std::vector<double>>();
  md << "Environment `" << s.scene << "`, group `" << s.group << "`, crowds of " << sizes.front()
     << "–" << sizes.back() << " people × " << sum["seeds"].size() << " seeds, visibility "
     << s.model << ". Runs: [`" << s.sweep_folder << "/runs.csv`](" << s.sweep_folder
     << "/runs.csv), crowds: [`" << s.sweep_folder << "/instances.csv`](" << s.sweep_folder
     << "/instances.csv).\n\n";
  if (!s.figure.empty()) md << "![" << s.name << "](" << s.figure << ")\n\n";

  // The trend, in numbers.
  const std::size_t first = sizes.front(), last = sizes.back();
  for (const double w : weights) {
    const json* a = crowdCell(sum, first, w);
    const json* b = crowdCell(sum, last, w);
    md << "- w = " << num(w) << ": median violation fraction (occlusion-aware) "
       << num(stat(a, "violation_fraction", "median")) << " with " << first << " → "
       << num(stat(b, "violation_fraction", "median")) << " with " << last << " people (means "
       << num(stat(a, "violation_fraction", "mean")) << " → "
       << num(stat(b, "violation_fraction", "mean")) << "); the occlusion-free model "
       << "overestimates it by " << num(stat(a, "overestimate", "mean")) << " → "
       << num(stat(b, "overestimate", "mean")) << " on average.\n";
  }
  md << "- Share of the open roadmap length in view: "
     << percent(instanceMean(sum, first, "violating_length_fraction")) << " → "
     << percent(instanceMean(sum, last, "violating_length_fraction")) << " with occlusion, "
     << percent(instanceMean(sum, first, "violating_length_fraction_unoccluded")) << " → "
     << percent(instanceMean(sum, last, "violating_length_fraction_unoccluded")) << " without.\n\n";

  md << "| people |";
  for (const double w : weights) md << " w = " << num(w) << ": violation | overestimate | solved |";
  md << "\n| ---: |";
  for (std::size_t i = 0; i < weights.size(); ++i) md << " ---: | ---: | ---: |";
  md << "\n";
  for (const std::size_t n : sizes) {
    md << "| " << n << " |";
    for (const double w : weights) {
      const json* c = crowdCell(sum, n, w);
      md << " " << num(stat(c, "violation_fraction", "median")) << " | "
         << num(stat(c, "overestimate", "median")) << " | "
         << (c ? std::to_string((*c)["solved"].get<std::size_t>()) + "/" +
                     std::to_string((*c)["runs"].get<std::size_t>())
               : std::string("–"))
         << " |";
    }
    md << "\n";
  }
  md << "\n(medians over seeds and queries, paths planned with occlusion; overestimate = the "
        "occlusion-free model's violation fraction of the same path minus the occlusion-aware "
        "one)\n";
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
      {"Violation and length grow with the weight's magnitude on the violating side (means at −2, "
       "−5, −10)",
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

std::string runReport(const RunFacts& facts, const std::vector<StudyOutcome>& studies) {
  std::ostringstream md;
  md << "# privmap run: " << facts.experiment << "\n\n";
  md << "Experiment hash `" << facts.experiment_hash << "`, privmap " << facts.git_revision << ", "
     << facts.machine << ", " << facts.created << ". Wall time " << fixed(facts.wall_seconds, 1)
     << " s";
  if (!facts.stage_seconds.empty()) {
    md << " (";
    for (std::size_t i = 0; i < facts.stage_seconds.size(); ++i)
      md << (i ? ", " : "") << facts.stage_seconds[i].first << " "
         << fixed(facts.stage_seconds[i].second, 1) << " s";
    md << ")";
  }
  md << ".\n\n";
  if (!facts.overview_figure.empty()) md << "![all studies](" << facts.overview_figure << ")\n\n";

  std::vector<const StudyOutcome*> sweeps;
  for (const StudyOutcome& s : studies)
    if (!s.crowd) sweeps.push_back(&s);
  if (!sweeps.empty()) {
    md << "## The paper's claims\n\n| claim |";
    for (const StudyOutcome* s : sweeps) md << " " << s->name << " |";
    md << "\n| --- |";
    for (std::size_t i = 0; i < sweeps.size(); ++i) md << " --- |";
    md << "\n";
    for (const Claim& claim : checkPaperClaims(studies)) {
      md << "| " << claim.text << " |";
      for (const ClaimCheck& c : claim.checks)
        md << " "
           << (!c.applies ? std::string("n/a")
                          : (c.holds ? "✅ holds" : "❌ does not hold") + (" (" + c.value + ")"))
           << " |";
      md << "\n";
    }
  }
  frontsOverviewSection(md, facts, studies);

  for (const StudyOutcome& s : studies) {
    md << "\n## " << s.name << (s.title.empty() ? "" : ": " + s.title) << "\n\n";
    if (s.crowd) {
      crowdSection(md, s);
      continue;
    }
    md << "Scene `" << s.scene << "`, group `" << s.group << "`, " << s.regions
       << (s.regions == 1 ? " privacy region" : " privacy regions") << ", visibility " << s.model
       << ". Runs: [`" << s.sweep_folder << "/runs.csv`](" << s.sweep_folder << "/runs.csv).\n\n";
    if (!s.figure.empty()) md << "![" << s.name << "](" << s.figure << ")\n\n";
    md << "| weight | mean violation fraction | mean length | mean length ratio | solved |\n"
          "| ---: | ---: | ---: | ---: | ---: |\n";
    for (const json& e : s.summary["weights"])
      md << "| " << num(e["weight"].get<double>()) << " | " << num(mean(e, "violation_fraction"))
         << " | " << num(mean(e, "length")) << " | " << num(ratioMean(e)) << " | "
         << e["solved"].get<std::size_t>() << "/" << e["queries"].get<std::size_t>() << " |\n";
    frontSection(md, s);
    plannerSection(md, s);
  }
  return md.str();
}

}  // namespace privmap::batch
