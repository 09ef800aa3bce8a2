#include "privmap/experiment/planner_report.hpp"

#include <cmath>
#include <string>

namespace privmap::batch {

namespace {

using nlohmann::json;

double mean(const json& group, const char* field) {
  const json& d = group[field];
  return d.is_object() && d["mean"].is_number() ? d["mean"].get<double>() : std::nan("");
}

std::string num(double v) {
  if (!std::isfinite(v)) return "–";
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", v);
  return text;
}

std::string objectiveOf(const json& g) {
  if (g["objective"] == "length") return "path length";
  return "privacy, w = " + num(g["weight"].get<double>());
}

/// Mean over the groups of one objective kind (and weight sign) of a field's mean, by runs.
double pooled(const json& groups, const char* field, int sign) {
  double sum = 0.0, n = 0.0;
  for (const json& g : groups) {
    const double w = g["weight"].get<double>();
    const int s = g["objective"] == "length" ? 0 : (w > 0 ? 1 : -1);
    const double m = mean(g, field), solved = g["solved"].get<double>();
    if (s != sign || !std::isfinite(m)) continue;
    sum += m * solved;
    n += solved;
  }
  return n > 0 ? sum / n : std::nan("");
}

}  // namespace

void plannerSection(std::ostream& md, const StudyOutcome& s) {
  if (!s.planners.is_object()) return;
  const json& p = s.planners;
  const json& settings = p["settings"];
  md << "\n### OMPL planners\n\n";
  if (!s.planners_figure.empty())
    md << "![" << s.name << " planners](" << s.planners_figure << ")\n\n";
  md << "OMPL's planners through `ompl::tools::Benchmark` on the study's first "
     << p["queries"].get<std::size_t>() << " queries, "
     << num(settings["time_budget"].get<double>()) << " s per solve"
     << (settings["simplify"].get<bool>() ? ", paths simplified as SimpleSetup does" : "")
     << "; every path labelled densely (" << p["camera"].get<std::string>()
     << ", and the exact cone). Length ratio: over the roadmap's shortest path for the query; "
        "front gap: the path's violation minus the least the roadmap's hull reaches at no greater "
        "length (0 on the front, > 0 seen more than its length needs). Files: [`"
     << s.planners_folder << "/runs.csv`](" << s.planners_folder << "/runs.csv), OMPL logs in [`"
     << s.planners_folder << "/logs/`](" << s.planners_folder << "/logs/).\n\n";
  md << "| planner | objective | solved | violation fraction | (cone) | length ratio | front gap "
        "|\n| --- | --- | ---: | ---: | ---: | ---: | ---: |\n";
  for (const json& g : p["planners"])
    md << "| " << g["planner"].get<std::string>() << " | " << objectiveOf(g) << " | "
       << g["solved"].get<std::size_t>() << "/" << g["runs"].get<std::size_t>() << " | "
       << num(mean(g, "violation_fraction")) << " | " << num(mean(g, "violation_fraction_cone"))
       << " | " << num(mean(g, "length_ratio")) << " | " << num(mean(g, "front_gap")) << " |\n";
  const json& groups = p["planners"];
  const auto line = [&](int sign) {
    return "violation fraction " + num(pooled(groups, "violation_fraction", sign)) +
           ", length ratio " + num(pooled(groups, "length_ratio", sign)) + ", front gap " +
           num(pooled(groups, "front_gap", sign));
  };
  md << "\nBy accident, the path-length planners: " << line(0) << ".";
  if (std::isfinite(pooled(groups, "violation_fraction", 1)))
    md << " With the privacy objective at a preserving weight: " << line(1) << ".";
  if (std::isfinite(pooled(groups, "violation_fraction", -1)))
    md << " At a violating weight: " << line(-1) << ".";
  md << " (Means over the solved runs; a negative front gap is less seen length than any roadmap "
        "path no longer than the planner's.)";
  if (s.summary.contains("weights") && !s.summary["weights"].empty()) {
    md << " The roadmap itself, over the sweep's " << s.summary["weights"][0]["queries"].dump()
       << " queries, mean violation fraction";
    const char* separator = " ";
    for (const json& e : s.summary["weights"]) {
      md << separator << num(mean(e, "violation_fraction"))
         << " at w = " << num(e["weight"].get<double>());
      separator = ", ";
    }
    md << ".";
  }
  md << "\n";
}

}  // namespace privmap::batch
