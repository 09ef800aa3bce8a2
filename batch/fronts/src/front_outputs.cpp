#include "privmap/fronts/front_outputs.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "privmap/foundation/statistics.hpp"
#include "privmap/foundation/text_format.hpp"
#include "privmap/fronts/length_budgets.hpp"
#include "privmap/sweep/sweep_outputs.hpp"

namespace privmap::batch {

namespace {

using nlohmann::json;

constexpr double kMissing = std::numeric_limits<double>::quiet_NaN();

/// ",<v>" with infinities written out ("inf", "-inf": pandas reads them), "," for NaN.
void appendBound(std::string& row, double v) {
  row += ',';
  if (!std::isnan(v)) appendNumber(row, v);
}

/// A side's interval of signed w as (low, high): (from, to] on the preserving side,
/// [−to, −from) on the violating side; empty fields when the vertex is not optimal there.
void appendInterval(std::string& row, const WeightInterval& i, bool preserving) {
  const bool none = i.empty();
  appendBound(row, none ? kMissing : preserving ? i.from : -i.to);
  appendBound(row, none ? kMissing : preserving ? i.to : -i.from);
}

void appendPointRow(std::string& out, const QueryTradeOff& t, const FrontRow& row,
                    bool has_exposure) {
  const FrontPoint& p = *row.point;
  const double agnostic = t.hull.agnosticPoint().length();
  out += row.supported ? ",1,1" : ",1,0";
  appendCsvField(out, p.path.violationFraction());
  appendCsvField(out, p.length());
  appendCsvField(out, p.violation());
  appendCsvField(out, p.unseen);
  appendCsvField(out, has_exposure ? p.path.exposure : kMissing);
  appendCsvField(out, agnostic > 0.0 ? p.length() / agnostic : 1.0);
  out += ',' + std::to_string(p.path.vertices.size());
  const WeightInterval none;
  appendInterval(out, row.supported ? t.hull.preserving[row.hull_vertex] : none, true);
  appendInterval(out, row.supported ? t.hull.violating[row.hull_vertex] : none, false);
}

void appendChoice(std::string& out, const BudgetChoice& c) {
  appendCsvField(out, c.violation_fraction);
  appendCsvField(out, c.violation);
  appendCsvField(out, c.length_ratio);
  out += c.supported ? ",1" : ",0";
}

json sizeJson(const TradeOffResult& result, std::size_t (*size)(const QueryTradeOff&)) {
  return toJson(describe(perSolvedQuery(result, size)));
}

json budgetJson(const TradeOffResult& result, double budget) {
  std::vector<double> careful, agent, careful_ratio, agent_ratio, careful_hull, agent_hull;
  std::size_t careful_off_hull = 0, agent_off_hull = 0;
  for (const QueryTradeOff& t : result.queries) {
    if (!t.hull.solved) continue;
    const BudgetAnswer a = answerBudget(t, budget);
    careful.push_back(a.careful.violation_fraction);
    agent.push_back(a.agent.violation_fraction);
    careful_ratio.push_back(a.careful.length_ratio);
    agent_ratio.push_back(a.agent.length_ratio);
    careful_hull.push_back(a.careful_by_weight.violation_fraction);
    agent_hull.push_back(a.agent_by_weight.violation_fraction);
    careful_off_hull += !a.careful.supported;
    agent_off_hull += !a.agent.supported;
  }
  const auto mean = [](const std::vector<double>& v) {
    const Distribution d = describe(v);
    return d.count ? json(d.mean) : json(nullptr);
  };
  return {{"budget", budget},
          {"queries", careful.size()},
          {"careful_violation_fraction", toJson(describe(careful))},
          {"agent_violation_fraction", toJson(describe(agent))},
          {"careful_length_ratio_mean", mean(careful_ratio)},
          {"agent_length_ratio_mean", mean(agent_ratio)},
          {"careful_by_weight_violation_fraction_mean", mean(careful_hull)},
          {"agent_by_weight_violation_fraction_mean", mean(agent_hull)},
          {"careful_off_hull", careful_off_hull},
          {"agent_off_hull", agent_off_hull}};
}

}  // namespace

std::vector<FrontRow> frontRows(const QueryTradeOff& t) {
  std::vector<FrontRow> rows;
  for (std::size_t k = 0; k < t.hull.vertices.size(); ++k)
    rows.push_back({&t.hull.vertices[k], k, true});
  for (const FrontPoint& p : t.unsupported) rows.push_back({&p, 0, false});
  std::stable_sort(rows.begin(), rows.end(), [](const FrontRow& a, const FrontRow& b) {
    const FrontPoint &x = *a.point, &y = *b.point;
    return x.violation() != y.violation() ? x.violation() < y.violation() : x.unseen < y.unseen;
  });
  return rows;
}

std::string frontsCsv(const TradeOffResult& result, bool has_exposure) {
  std::string out =
      "query,point,solved,supported,violation_fraction,length,violation,unseen,exposure,"
      "length_ratio,path_vertices,preserving_w_low,preserving_w_high,violating_w_low,"
      "violating_w_high,ends_in_view\n";
  for (std::size_t q = 0; q < result.queries.size(); ++q) {
    const QueryTradeOff& t = result.queries[q];
    const std::string tail = ',' + std::to_string(result.ends_in_view[q]) + '\n';
    if (!t.hull.solved) {
      out += std::to_string(q) + ",0,0" + std::string(12, ',') + tail;  // 12 empty fields
      continue;
    }
    const std::vector<FrontRow> rows = frontRows(t);
    for (std::size_t k = 0; k < rows.size(); ++k) {
      out += std::to_string(q) + ',' + std::to_string(k);
      appendPointRow(out, t, rows[k], has_exposure);
      out += tail;
    }
  }
  return out;
}

std::string budgetsCsv(const TradeOffResult& result, std::span<const double> budgets) {
  std::string out =
      "query,budget,solved,length_limit,careful_violation_fraction,careful_violation,"
      "careful_length_ratio,careful_supported,agent_violation_fraction,agent_violation,"
      "agent_length_ratio,agent_supported,careful_by_weight_violation_fraction,"
      "agent_by_weight_violation_fraction,ends_in_view\n";
  for (std::size_t q = 0; q < result.queries.size(); ++q)
    for (const double b : budgets) {
      out += std::to_string(q) + ',';
      appendNumber(out, b);
      const QueryTradeOff& t = result.queries[q];
      if (!t.hull.solved) {
        out += ",0" + std::string(11, ',') + ',' + std::to_string(result.ends_in_view[q]) + '\n';
        continue;
      }
      const BudgetAnswer a = answerBudget(t, b);
      out += ",1";
      appendCsvField(out, a.length_limit);
      appendChoice(out, a.careful);
      appendChoice(out, a.agent);
      appendCsvField(out, a.careful_by_weight.violation_fraction);
      appendCsvField(out, a.agent_by_weight.violation_fraction);
      out += ',' + std::to_string(result.ends_in_view[q]) + '\n';
    }
  return out;
}

std::string curvesCsv(const std::vector<CurveStep>& steps) {
  std::string out =
      "side,w_from,w_to,solved,violation_fraction_mean,violation_fraction_median,"
      "length_ratio_mean,length_ratio_median\n";
  for (const CurveStep& s : steps) {
    const double sign = s.preserving ? 1.0 : -1.0;
    out += s.preserving ? "preserving" : "violating";
    appendBound(out, sign * s.from);
    appendBound(out, sign * s.to);
    out += ',' + std::to_string(s.solved);
    const bool any = s.solved > 0;
    appendCsvField(out, any ? s.violation_fraction_mean : kMissing);
    appendCsvField(out, any ? s.violation_fraction_median : kMissing);
    appendCsvField(out, any ? s.length_ratio_mean : kMissing);
    appendCsvField(out, any ? s.length_ratio_median : kMissing);
    out += '\n';
  }
  return out;
}

std::string frontTimingsCsv(const TradeOffResult& result) {
  std::string out =
      "query,hull_seconds,hull_searches,hull_settled_vertices,front_seconds,front_labels\n";
  for (std::size_t q = 0; q < result.queries.size(); ++q) {
    const QueryTradeOff& t = result.queries[q];
    out += std::to_string(q);
    appendCsvField(out, t.hull_seconds);
    out += ',' + std::to_string(t.hull.searches) + ',' + std::to_string(t.hull.settled);
    appendCsvField(out, result.full ? t.front_seconds : kMissing);
    out += ',' + (result.full ? std::to_string(t.front_labels) : std::string()) + '\n';
  }
  return out;
}

json frontSummary(const TradeOffResult& result, const HullSweep& at_weights,
                  std::span<const double> budgets, const std::vector<std::string>& regions,
                  bool has_exposure) {
  std::size_t solved = 0;
  for (const QueryTradeOff& t : result.queries) solved += t.hull.solved;
  json s = {
      {"format", "privmap-fronts-summary"},
      {"version", 1},
      {"queries", result.queries.size()},
      {"solved", solved},
      {"full", result.full},
      {"hull_vertices",
       sizeJson(result, [](const QueryTradeOff& t) { return t.hull.vertices.size(); })},
      {"hull_searches", sizeJson(result, [](const QueryTradeOff& t) { return t.hull.searches; })},
      {"weights", sweepSummary(at_weights.result, regions, has_exposure)["weights"]},
      {"weights_at_breakpoints", at_weights.at_breakpoints}};
  if (!result.full) return s;
  s["front_points"] = sizeJson(result, [](const QueryTradeOff& t) { return t.frontSize(); });
  s["unsupported_points"] =
      sizeJson(result, [](const QueryTradeOff& t) { return t.unsupported.size(); });
  s["budgets"] = json::array();
  for (const double b : budgets) s["budgets"].push_back(budgetJson(result, b));
  return s;
}

std::string frontPathsJsonl(const TradeOffResult& result, const roadmap::RoadmapGraph& graph,
                            std::span<const SweepQuery> queries) {
  std::string out;
  for (std::size_t q = 0; q < result.queries.size(); ++q) {
    const std::vector<FrontRow> rows = frontRows(result.queries[q]);
    for (std::size_t k = 0; k < rows.size(); ++k) {
      const PathRecord& path = rows[k].point->path;
      out += json{{"query", q},
                  {"point", k},
                  {"supported", rows[k].supported},
                  {"vertices", path.vertices},
                  {"configurations", pathConfigurations(path, graph, queries[q])}}
                 .dump();
      out += '\n';
    }
  }
  return out;
}

}  // namespace privmap::batch
