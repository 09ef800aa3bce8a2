#include "privmap/experiment/study_comparison.hpp"

#include <stdexcept>

#include "privmap/experiment/report_numbers.hpp"
#include "privmap/foundation/text_format.hpp"
#include "privmap/stats/paired_difference.hpp"

namespace privmap::batch {

namespace {

using nlohmann::json;

std::string pairedCell(const json& p) {
  const json& m = p["mean_difference"];
  return num(m.is_null() ? std::nan("") : m.get<double>()) +
         intervalText(intervalJson(p.value("ci95", json()))) + " | " +
         pText(p["wilcoxon"]["p_value"].get<double>());
}

}  // namespace

json compareStudies(const std::string& first, const RunTable& a, const std::string& second,
                    const RunTable& b, const std::string& what,
                    const stats::BootstrapSettings& settings) {
  if (a.weights != b.weights || a.roadmap_rows != b.roadmap_rows)
    throw std::invalid_argument("compareStudies: " + first + " and " + second +
                                " are not on the same queries and weights");
  json weights = json::array();
  for (std::size_t w = 0; w < a.weights.size(); ++w) {
    const std::string name = first + " vs " + second + " weight " + numberText(a.weights[w]);
    const WeightColumns &x = a.columns[w], &y = b.columns[w];
    weights.push_back(
        {{"weight", a.weights[w]},
         {"violation_fraction", pairedDifferenceJson(stats::pairedDifference(
                                    x.violation_fraction, y.violation_fraction, a.roadmap_rows,
                                    settings, stats::streamOf(name + " violation_fraction")))},
         {"length",
          pairedDifferenceJson(stats::pairedDifference(x.length, y.length, a.roadmap_rows, settings,
                                                       stats::streamOf(name + " length")))}});
  }
  return {{"first", first}, {"second", second}, {"what", what}, {"weights", std::move(weights)}};
}

void comparisonSection(std::ostream& md, const json& comparisons) {
  if (!comparisons.is_array() || comparisons.empty()) return;
  md << "\n## Paired comparisons on the same queries\n\n"
        "Each row: the mean over the same queries of (second − first), its 95% interval and the "
        "Wilcoxon signed-rank test of a zero median difference (`comparisons.json` has them "
        "all).\n";
  for (const json& c : comparisons) {
    md << "\n**" << c["second"].get<std::string>() << " − " << c["first"].get<std::string>()
       << "** (" << c["what"].get<std::string>() << ")\n\n"
       << "| weight | violation fraction | Wilcoxon | length | Wilcoxon | pairs |\n"
          "| ---: | ---: | ---: | ---: | ---: | ---: |\n";
    for (const json& w : c["weights"])
      md << "| " << num(w["weight"].get<double>()) << " | " << pairedCell(w["violation_fraction"])
         << " | " << pairedCell(w["length"]) << " | "
         << w["violation_fraction"]["pairs"].get<std::size_t>() << " |\n";
  }
}

}  // namespace privmap::batch
