#include "privmap/experiment/front_report.hpp"

#include <cmath>

#include "privmap/foundation/text_format.hpp"

namespace privmap::batch {

namespace {

using nlohmann::json;

double value(const json& j) { return j.is_number() ? j.get<double>() : std::nan(""); }

/// 3 significant digits, a dash when undefined.
std::string num(double v) {
  if (!std::isfinite(v)) return "–";
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", v);
  return text;
}

std::string medianMax(const json& distribution) {
  if (!distribution.is_object()) return "–";
  return num(value(distribution["median"])) + " / " + num(value(distribution["max"]));
}

/// The budget entry closest to ×1.1 (the question), or null.
const json* budgetEntry(const json& fronts) {
  const json* best = nullptr;
  if (!fronts.contains("budgets")) return best;
  for (const json& b : fronts["budgets"])
    if (!best || std::abs(value(b["budget"]) - 1.1) < std::abs(value((*best)["budget"]) - 1.1))
      best = &b;
  return best;
}

/// The largest difference between the lookups' mean violation fraction and length ratio and
/// the sweep's, over the weights both have; NaN when none is shared.
double largestDifferenceFromSweep(const StudyOutcome& s) {
  double largest = std::nan("");
  if (!s.summary.contains("weights") || !s.fronts.contains("weights")) return largest;
  for (const json& a : s.fronts["weights"])
    for (const json& b : s.summary["weights"]) {
      if (a["weight"] != b["weight"]) continue;
      const double d = std::max(
          std::abs(value(a["violation_fraction"]["mean"]) - value(b["violation_fraction"]["mean"])),
          std::abs(value(a["length_ratio_mean"]) - value(b["length_ratio_mean"])));
      largest = std::isnan(largest) ? d : std::max(largest, d);
    }
  return largest;
}

void budgetTable(std::ostream& md, const json& fronts) {
  md << "| length budget | careful planner | … by weight alone | double agent | … by weight alone "
        "|\n"
        "| ---: | ---: | ---: | ---: | ---: |\n";
  for (const json& b : fronts["budgets"])
    md << "| ×" << num(value(b["budget"])) << " | "
       << num(value(b["careful_violation_fraction"]["mean"])) << " | "
       << num(value(b["careful_by_weight_violation_fraction_mean"])) << " | "
       << num(value(b["agent_violation_fraction"]["mean"])) << " | "
       << num(value(b["agent_by_weight_violation_fraction_mean"])) << " |\n";
  md << "\n(mean violation fraction of the path each planner chooses within the budget, among "
        "the front's paths; \"by weight alone\": among the hull's, which some weight w finds)\n";
}

}  // namespace

void frontSection(std::ostream& md, const StudyOutcome& s) {
  if (!s.fronts.is_object()) return;
  const json& f = s.fronts;
  md << "\n### Every weight at once\n\n";
  if (!s.fronts_figure.empty()) md << "![" << s.name << " fronts](" << s.fronts_figure << ")\n\n";
  md << "Hull per query: " << medianMax(f["hull_vertices"])
     << " (median / max) distinct paths are optimal for some weight |w| ≥ 1, found by "
     << num(value(f["hull_searches"]["mean"]))
     << " weighted-sum searches a query on average (after two searches back from its goal)";
  if (f.contains("front_points"))
    md << "; the full front has " << medianMax(f["front_points"]) << " paths";
  md << ". Files: [`" << s.fronts_folder << "/fronts.csv`](" << s.fronts_folder
     << "/fronts.csv), [`curves.csv`](" << s.fronts_folder << "/curves.csv).\n";
  if (const double d = largestDifferenceFromSweep(s); std::isfinite(d))
    md << "\nThe hulls' lookups at the sweep's weights give its means (largest difference in mean "
          "violation fraction or length ratio: "
       << num(d) << ").\n";
  if (const json* b = budgetEntry(f)) {
    md << "\nWithin " << fixed(100.0 * (value((*b)["budget"]) - 1.0), 0)
       << "% more length, a double agent reaches "
       << num(value((*b)["agent_violation_fraction"]["mean"]))
       << " violation on average, a careful planner "
       << num(value((*b)["careful_violation_fraction"]["mean"])) << ".\n\n";
    budgetTable(md, f);
  }
}

void frontsOverviewSection(std::ostream& md, const RunFacts& facts,
                           const std::vector<StudyOutcome>& studies) {
  std::vector<const StudyOutcome*> with;
  for (const StudyOutcome& s : studies)
    if (s.fronts.is_object()) with.push_back(&s);
  if (with.empty()) return;
  md << "\n## Every weight at once: trade-off fronts\n\n";
  if (!facts.fronts_overview_figure.empty())
    md << "![trade-off fronts](" << facts.fronts_overview_figure << ")\n\n";
  md << "| study | hull paths (median / max) | front paths (median / max) | budget | careful "
        "planner | double agent | careful, by weight | double agent, by weight |\n"
        "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n";
  for (const StudyOutcome* s : with) {
    const json& f = s->fronts;
    const json* b = budgetEntry(f);
    const auto mean = [&](const char* key) {
      return b ? num(value((*b)[key]["mean"])) : std::string("–");
    };
    const auto plain = [&](const char* key) {
      return b ? num(value((*b)[key])) : std::string("–");
    };
    md << "| " << s->name << " | " << medianMax(f["hull_vertices"]) << " | "
       << (f.contains("front_points") ? medianMax(f["front_points"]) : std::string("–")) << " | "
       << (b ? "×" + plain("budget") : std::string("–")) << " | "
       << mean("careful_violation_fraction") << " | " << mean("agent_violation_fraction") << " | "
       << plain("careful_by_weight_violation_fraction_mean") << " | "
       << plain("agent_by_weight_violation_fraction_mean") << " |\n";
  }
  md << "\n(mean violation fraction within the budget; hull paths: how many weights actually "
        "matter)\n";
}

}  // namespace privmap::batch
