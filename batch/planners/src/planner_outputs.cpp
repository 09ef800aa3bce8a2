#include "privmap/planners/planner_outputs.hpp"

#include <cmath>
#include <limits>

#include "privmap/foundation/statistics.hpp"
#include "privmap/foundation/text_format.hpp"

namespace privmap::batch {

namespace {

using nlohmann::json;

constexpr double kMissing = std::numeric_limits<double>::quiet_NaN();

/// Quotes a header field when CSV needs it.
std::string csvName(const std::string& name) {
  if (name.find_first_of(",\"\n") == std::string::npos) return name;
  std::string q = "\"";
  for (const char c : name) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

json settingsJson(const PlannerStudySettings& s) {
  return {{"agnostic_planners", s.agnostic_planners},
          {"privacy_planners", s.privacy_planners},
          {"weights", s.weights},
          {"time_budget", s.time_budget},
          {"memory_limit", s.memory_limit},
          {"queries", s.queries},
          {"seed", s.seed},
          {"planner_seed", s.planner_seed},
          {"simplify", s.simplify},
          {"runs", s.runs}};
}

}  // namespace

std::string plannerRunsCsv(const PlannerStudyResult& result) {
  std::string out =
      "planner,objective,weight,query,run,solved,time,length,length_ratio,violation_fraction,"
      "violation_fraction_cone,exposure,front_gap";
  for (const std::string& r : result.regions) out += ',' + csvName("seen_" + r);
  out += '\n';
  for (const PlannerRun& run : result.runs) {
    const PlannerObjective& o = result.objectives[run.objective];
    out += run.planner + ',' + o.kind() + ',';
    appendNumber(out, o.weight);
    out += ',' + std::to_string(run.query) + ',' + std::to_string(run.run);
    out += run.solved ? ",1" : ",0";
    appendCsvField(out, run.time);
    const auto value = [&](double v) { return run.solved ? v : kMissing; };
    appendCsvField(out, value(run.privacy.length));
    appendCsvField(out, value(run.length_ratio));
    appendCsvField(out, value(run.privacy.violationFraction()));
    appendCsvField(out, value(run.cone.violationFraction()));
    appendCsvField(out, value(run.privacy.exposure));
    appendCsvField(out, value(run.front_gap));
    for (std::size_t r = 0; r < result.regions.size(); ++r)
      appendCsvField(out, run.solved ? run.privacy.seen[r] : kMissing);
    out += '\n';
  }
  return out;
}

json plannerSummary(const PlannerStudyResult& result) {
  json groups = json::array();
  for (std::size_t o = 0; o < result.objectives.size(); ++o) {
    const PlannerObjective& objective = result.objectives[o];
    for (const std::string& planner : result.plannersOf(objective)) {
      std::vector<double> fraction, cone, ratio, gap;
      std::size_t runs = 0, solved = 0;
      for (const PlannerRun& run : result.runs) {
        if (run.objective != o || run.planner != planner) continue;
        ++runs;
        if (!run.solved) continue;
        ++solved;
        fraction.push_back(run.privacy.violationFraction());
        cone.push_back(run.cone.violationFraction());
        ratio.push_back(run.length_ratio);
        gap.push_back(run.front_gap);
      }
      groups.push_back({{"planner", planner},
                        {"objective", objective.kind()},
                        {"weight", objective.weight},
                        {"runs", runs},
                        {"solved", solved},
                        {"solved_rate", runs ? json(double(solved) / double(runs)) : json()},
                        {"violation_fraction", toJson(describe(fraction))},
                        {"violation_fraction_cone", toJson(describe(cone))},
                        {"length_ratio", toJson(describe(ratio))},
                        {"front_gap", toJson(describe(gap))}});
    }
  }
  return {{"camera", result.camera},
          {"regions", result.regions},
          {"settings", settingsJson(result.settings)},
          {"queries", result.hulls.size()},
          {"seconds", result.seconds},
          {"planners", std::move(groups)}};
}

void writePlannerStudyFiles(const OutputFolder& folder, const PlannerStudyResult& result) {
  folder.write("runs.csv", plannerRunsCsv(result));
  folder.write("summary.json", plannerSummary(result).dump(2) + "\n");
  for (const PlannerLog& log : result.logs) folder.write("logs/" + log.file, log.text);
}

}  // namespace privmap::batch
