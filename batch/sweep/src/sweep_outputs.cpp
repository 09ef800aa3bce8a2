#include "privmap/sweep/sweep_outputs.hpp"

#include <cmath>
#include <limits>

#include "privmap/foundation/text_format.hpp"
#include "privmap/sweep/run_table.hpp"

namespace privmap::batch {

namespace {

using nlohmann::json;

}  // namespace

std::string runsCsv(const SweepResult& result, const std::vector<std::string>& regions,
                    bool has_exposure) {
  std::string out =
      "query,weight,solved,violation_fraction,length,violation,exposure,length_ratio,"
      "path_vertices,cost,ends_in_view";
  for (const auto& r : regions) {
    out += ',';
    out += csvName("seen:" + r);
  }
  out += '\n';
  for (std::size_t q = 0; q < result.queries; ++q) {
    for (std::size_t w = 0; w < result.weights.size(); ++w) {
      const PathRecord& r = result.at(q, w);
      out += std::to_string(q);
      out += ',';
      appendNumber(out, result.weights[w]);
      out += r.solved ? ",1" : ",0";
      const auto value = [&](double v) { return r.solved ? v : kMissing; };
      appendCsvField(out, value(r.violationFraction()));
      appendCsvField(out, value(r.length));
      appendCsvField(out, value(r.violation));
      appendCsvField(out, has_exposure ? value(r.exposure) : kMissing);
      appendCsvField(out, result.lengthRatio(q, w));
      out += ',';
      if (r.solved) out += std::to_string(r.vertices.size());
      appendCsvField(out, value(r.cost));
      out += ',' + std::to_string(result.ends_in_view[q]);
      for (std::size_t i = 0; i < regions.size(); ++i) appendCsvField(out, value(r.seen[i]));
      out += '\n';
    }
  }
  return out;
}

std::string timingsCsv(const SweepResult& result) {
  std::string out = "query,weight,search_seconds,settled_vertices\n";
  for (std::size_t q = 0; q < result.queries; ++q)
    for (std::size_t w = 0; w < result.weights.size(); ++w) {
      const PathRecord& r = result.at(q, w);
      out += std::to_string(q) + ',';
      appendNumber(out, result.weights[w]);
      appendCsvField(out, r.search_seconds);
      out += ',' + std::to_string(r.settled) + '\n';
    }
  return out;
}

json sweepSummary(const SweepResult& result, const std::vector<std::string>& regions,
                  bool has_exposure, const stats::BootstrapSettings& intervals) {
  return runTableSummary(runTable(result, regions.size()), regions, has_exposure, intervals);
}

json pathConfigurations(const PathRecord& path, const roadmap::RoadmapGraph& graph,
                        const SweepQuery& query) {
  json configurations = json::array();
  configurations.push_back(query.start.q);
  for (const std::uint32_t v : path.vertices) {
    const auto s = graph.state(v);
    configurations.push_back(std::vector<double>(s.begin(), s.end()));
  }
  configurations.push_back(query.goal.q);
  return configurations;
}

std::string pathsJsonl(const SweepResult& result, const roadmap::RoadmapGraph& graph,
                       const std::vector<SweepQuery>& queries) {
  std::string out;
  for (std::size_t q = 0; q < result.queries; ++q)
    for (std::size_t w = 0; w < result.weights.size(); ++w) {
      const PathRecord& r = result.at(q, w);
      if (!r.solved) continue;
      out += json{{"query", q},
                  {"weight", result.weights[w]},
                  {"vertices", r.vertices},
                  {"configurations", pathConfigurations(r, graph, queries[q])}}
                 .dump();
      out += '\n';
    }
  return out;
}

}  // namespace privmap::batch
