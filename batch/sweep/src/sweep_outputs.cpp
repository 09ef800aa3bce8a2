#include "privmap/sweep/sweep_outputs.hpp"

#include <cmath>
#include <limits>

#include "privmap/foundation/statistics.hpp"
#include "privmap/foundation/text_format.hpp"

namespace privmap::batch {

namespace {

using nlohmann::json;

/// Quotes a header field when CSV needs it.
std::string csvName(const std::string& name) {
  if (name.find_first_of(",\"\n") == std::string::npos) return name;
  std::string q = "\"";
  for (const char c : name) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

constexpr double kMissing = std::numeric_limits<double>::quiet_NaN();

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
                  bool has_exposure) {
  json weights = json::array();
  for (std::size_t w = 0; w < result.weights.size(); ++w) {
    std::vector<double> fraction, length, ratio, exposure, fraction_clear;
    std::vector<std::vector<double>> seen(regions.size());
    std::size_t solved = 0;
    for (std::size_t q = 0; q < result.queries; ++q) {
      const PathRecord& r = result.at(q, w);
      if (!r.solved) continue;
      ++solved;
      fraction.push_back(r.violationFraction());
      if (result.ends_in_view[q] == 0) fraction_clear.push_back(r.violationFraction());
      length.push_back(r.length);
      ratio.push_back(result.lengthRatio(q, w));
      exposure.push_back(r.exposure);
      for (std::size_t i = 0; i < regions.size(); ++i) seen[i].push_back(r.seen[i]);
    }
    json seen_mean = json::object();
    for (std::size_t i = 0; i < regions.size(); ++i) {
      const Distribution d = describe(seen[i]);
      seen_mean[regions[i]] = d.count ? json(d.mean) : json(nullptr);
    }
    const Distribution ratio_d = describe(ratio);
    const Distribution exposure_d = describe(exposure);
    weights.push_back({{"weight", result.weights[w]},
                       {"kind", result.weights[w] > 1    ? "preserving"
                                : result.weights[w] < -1 ? "violating"
                                                         : "agnostic"},
                       {"queries", result.queries},
                       {"solved", solved},
                       {"violation_fraction", toJson(describe(fraction))},
                       {"violation_fraction_ends_out_of_view", toJson(describe(fraction_clear))},
                       {"length", toJson(describe(length))},
                       {"length_ratio_mean", ratio_d.count ? json(ratio_d.mean) : json(nullptr)},
                       {"exposure_mean",
                        has_exposure && exposure_d.count ? json(exposure_d.mean) : json(nullptr)},
                       {"seen_length_mean", std::move(seen_mean)}});
  }
  return {{"format", "privmap-sweep-summary"}, {"version", 1}, {"weights", std::move(weights)}};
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
