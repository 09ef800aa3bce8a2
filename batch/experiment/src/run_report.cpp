#include "privmap/experiment/run_report.hpp"

#include <cmath>
#include <sstream>

#include "privmap/experiment/front_report.hpp"
#include "privmap/experiment/planner_report.hpp"
#include "privmap/experiment/report_numbers.hpp"
#include "privmap/experiment/sensor_report.hpp"
#include "privmap/experiment/study_comparison.hpp"
#include "privmap/foundation/text_format.hpp"

namespace privmap::batch {

namespace {

using nlohmann::json;

double ratioMean(const json& entry) {
  const json& m = entry["length_ratio_mean"];
  return m.is_null() ? std::nan("") : m.get<double>();
}

/// "0.537 [0.512, 0.561]": a mean and its interval.
std::string withInterval(double mean, const stats::Interval& i) {
  return num(mean) + intervalText(i);
}

/// "−0.012 [−0.02, −0.004], p = 0.003": a paired difference, its interval and Wilcoxon p.
std::string pairedText(const json& paired) {
  const json& m = paired["mean_difference"];
  const double d = m.is_null() ? std::nan("") : m.get<double>();
  return num(d) + intervalText(intervalJson(paired.value("ci95", json()))) + ", " +
         pText(paired["wilcoxon"]["p_value"].get<double>());
}

/// Where the spread comes from, for the studies with several roadmaps: at w = −2 (the claim
/// nearest its threshold) each roadmap's mean and the variance split.
void spreadSection(std::ostream& md, const std::vector<const StudyOutcome*>& sweeps) {
  std::vector<const StudyOutcome*> replicated;
  for (const StudyOutcome* s : sweeps)
    if (s->summary.contains("roadmap_seeds") && weightEntry(s->summary, -2.0))
      replicated.push_back(s);
  if (replicated.empty()) return;
  md << "\n### Roadmap or queries: where the spread comes from (w = −2, violation fraction)\n\n"
        "| study | roadmaps | per-roadmap means | σ² roadmap | σ² queries | roadmap share of "
        "the spread | of the mean's variance |\n| --- | ---: | --- | ---: | ---: | ---: | ---: |\n";
  for (const StudyOutcome* s : replicated) {
    const json& e = *weightEntry(s->summary, -2.0);
    const json& split = e["variance_split"]["violation_fraction"];
    std::string means;
    for (const json& m : e["per_roadmap_mean"]["violation_fraction"])
      means +=
          (means.empty() ? "" : ", ") + (m.is_null() ? std::string("–") : num(m.get<double>()));
    md << "| " << s->name << " | " << s->summary["roadmap_seeds"].size() << " | " << means << " | "
       << num(split["roadmap"].get<double>()) << " | " << num(split["queries"].get<double>())
       << " | " << percent(split["roadmap_share"].get<double>()) << " | "
       << percent(split["roadmap_share_of_mean"].get<double>()) << " |\n";
  }
  md << "\n(one-way random-effects split of the per-query violation fraction: σ² roadmap is the "
        "variance of the roadmaps' true means, σ² queries that of queries around their roadmap's "
        "mean; the last column is the roadmap's part of the variance of the study's mean, what "
        "more roadmaps rather than more queries would shrink)\n";
}

/// The study's table: per weight every mean with its interval, the paired difference from the
/// agnostic weight on the same queries, and with replicates the roadmap's share of the spread.
void weightTable(std::ostream& md, const StudyOutcome& s) {
  const bool replicated = s.summary.contains("roadmap_seeds");
  md << "| weight | mean violation fraction | mean length | mean length ratio | violation "
        "fraction − agnostic (paired) |"
     << (replicated ? " roadmap share of the spread |" : "") << " solved |\n"
     << "| ---: | ---: | ---: | ---: | ---: |" << (replicated ? " ---: |" : "") << " ---: |\n";
  for (const json& e : s.summary["weights"]) {
    md << "| " << num(e["weight"].get<double>()) << " | "
       << withInterval(meanOf(e, "violation_fraction"), intervalOf(e, "violation_fraction"))
       << " | " << withInterval(meanOf(e, "length"), intervalOf(e, "length")) << " | "
       << withInterval(ratioMean(e), intervalJson(e.value("length_ratio_ci95", json()))) << " | "
       << (e.contains("vs_agnostic") ? pairedText(e["vs_agnostic"]["violation_fraction"])
                                     : std::string("–"))
       << " |";
    if (replicated)
      md << " " << percent(e["variance_split"]["violation_fraction"]["roadmap_share"].get<double>())
         << " |";
    md << " " << e["solved"].get<std::size_t>() << "/" << e["queries"].get<std::size_t>() << " |\n";
  }
  const json& iv = s.summary.value("intervals", json::object());
  if (iv.contains("method"))
    md << "\n(means with their " << num(100.0 * iv["confidence"].get<double>())
       << "% intervals: " << iv["method"].get<std::string>() << ", "
       << iv["resamples"].get<std::size_t>() << " resamples, seed "
       << iv["seed"].get<std::uint64_t>()
       << (replicated ? "; " + std::to_string(iv["roadmaps"].get<std::size_t>()) + " roadmaps, " +
                            std::to_string(iv["rows"].get<std::size_t>()) +
                            " queries in all; roadmap share: of the violation fraction's "
                            "variance across queries, the part between roadmaps"
                      : std::string())
       << "; docs/statistics.md)\n";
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
           << (!c.applies ? std::string("n/a") : verdictText(c.verdict) + " (" + c.value + ")")
           << " |";
      md << "\n";
    }
    md << "\n(each verdict on the 95% interval of the measure: holds when the whole interval is on "
          "the claim's side of the paper's threshold, does not hold when it is on the other "
          "side, inconclusive when it straddles the threshold)\n";
    spreadSection(md, sweeps);
  }
  comparisonSection(md, facts.comparisons);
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
    weightTable(md, s);
    frontSection(md, s);
    plannerSection(md, s);
    sensorSection(md, s);
  }
  return md.str();
}

}  // namespace privmap::batch
