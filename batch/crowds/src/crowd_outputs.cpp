#include "privmap/crowds/crowd_outputs.hpp"

#include <cmath>
#include <map>
#include <nlohmann/json.hpp>

#include "privmap/foundation/statistics.hpp"
#include "privmap/foundation/text_format.hpp"

namespace privmap::batch {

using nlohmann::json;

std::string crowdRunsCsv(std::span<const CrowdInstanceResult> instances) {
  std::string out =
      "crowd_size,crowd_seed,query,weight,planner,solved,length,length_ratio,violation_fraction,"
      "violation_fraction_unoccluded,overestimate,exposure,path_vertices,ends_in_view\n";
  for (const CrowdInstanceResult& i : instances)
    for (const CrowdRun& r : i.runs) {
      out += std::to_string(i.stats.size) + ',' + std::to_string(i.stats.seed) + ',' +
             std::to_string(r.query) + ',';
      appendNumber(out, r.weight);
      out += r.planned_with_occlusion ? ",occlusion" : ",no_occlusion";
      out += r.solved ? ",1" : ",0";
      const double missing = std::nan("");
      const auto value = [&](double v) { return r.solved ? v : missing; };
      appendCsvField(out, value(r.length));
      appendCsvField(out, value(r.length_ratio));
      appendCsvField(out, value(r.violation_fraction));
      appendCsvField(out, value(r.violation_fraction_unoccluded));
      appendCsvField(out, value(r.violation_fraction_unoccluded - r.violation_fraction));
      appendCsvField(out, value(r.exposure));
      out += ',';
      if (r.solved) out += std::to_string(r.path_vertices);
      out += ',' + std::to_string(r.ends_in_view) + '\n';
    }
  return out;
}

std::string crowdInstancesCsv(std::span<const CrowdInstanceResult> instances) {
  std::string out =
      "crowd_size,crowd_seed,people,blocked_edges,blocked_fraction,checked_edges,labelled_edges,"
      "mask_seconds,label_seconds,segments,rays_traced,violating_length_fraction,"
      "violating_length_fraction_unoccluded\n";
  for (const CrowdInstanceResult& i : instances) {
    const CrowdInstanceStats& s = i.stats;
    out += std::to_string(s.size) + ',' + std::to_string(s.seed) + ',' + std::to_string(s.people) +
           ',' + std::to_string(s.blocked_edges);
    appendCsvField(out, static_cast<double>(s.blocked_edges) /
                            static_cast<double>(std::max<std::size_t>(1, s.edges)));
    out += ',' + std::to_string(s.checked_edges) + ',' + std::to_string(s.labelled_edges);
    appendCsvField(out, s.mask_seconds);
    appendCsvField(out, s.label_seconds);
    out += ',' + std::to_string(s.segments) + ',' + std::to_string(s.rays_traced);
    appendCsvField(out, s.violating_length_fraction);
    appendCsvField(out, s.violating_length_fraction_unoccluded);
    out += '\n';
  }
  return out;
}

json crowdSummaryJson(std::span<const CrowdInstanceResult> instances,
                      const CrowdStudySettings& settings) {
  // (size, weight, planner) → samples over seeds and queries.
  struct Cell {
    std::vector<double> fraction, length, overestimate, ratio;
    std::size_t solved = 0, total = 0;
  };
  std::map<std::tuple<std::size_t, std::size_t, bool>, Cell> cells;
  for (const CrowdInstanceResult& i : instances)
    for (const CrowdRun& r : i.runs) {
      const auto w = static_cast<std::size_t>(
          std::find(settings.instance.weights.begin(), settings.instance.weights.end(), r.weight) -
          settings.instance.weights.begin());
      Cell& c = cells[{i.stats.size, w, r.planned_with_occlusion}];
      ++c.total;
      if (!r.solved) continue;
      ++c.solved;
      c.fraction.push_back(r.violation_fraction);
      c.length.push_back(r.length);
      c.overestimate.push_back(r.violation_fraction_unoccluded - r.violation_fraction);
      c.ratio.push_back(r.length_ratio);
    }
  json rows = json::array();
  for (const std::size_t size : settings.sizes)
    for (std::size_t w = 0; w < settings.instance.weights.size(); ++w)
      for (const bool occlusion : {true, false}) {
        const Cell& c = cells[{size, w, occlusion}];
        rows.push_back({{"crowd_size", size},
                        {"weight", settings.instance.weights[w]},
                        {"planner", occlusion ? "occlusion" : "no_occlusion"},
                        {"solved", c.solved},
                        {"runs", c.total},
                        {"violation_fraction", toJson(describe(c.fraction))},
                        {"overestimate", toJson(describe(c.overestimate))},
                        {"length", toJson(describe(c.length))},
                        {"length_ratio", toJson(describe(c.ratio))}});
      }
  json per_instance = json::array();
  for (const CrowdInstanceResult& i : instances)
    per_instance.push_back(
        {{"crowd_size", i.stats.size},
         {"crowd_seed", i.stats.seed},
         {"violating_length_fraction", i.stats.violating_length_fraction},
         {"violating_length_fraction_unoccluded", i.stats.violating_length_fraction_unoccluded}});
  return {{"format", "privmap-crowd-summary"},
          {"version", 1},
          {"sizes", settings.sizes},
          {"seeds", settings.seeds},
          {"weights", settings.instance.weights},
          {"cells", std::move(rows)},
          {"instances", std::move(per_instance)}};
}

}  // namespace privmap::batch
