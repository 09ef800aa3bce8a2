#include "privmap/sweep/run_table.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "privmap/foundation/statistics.hpp"
#include "privmap/foundation/text_format.hpp"
#include "privmap/stats/paired_difference.hpp"
#include "privmap/stats/variance_split.hpp"

namespace privmap::batch {

namespace {

using nlohmann::json;
constexpr double kMissing = std::numeric_limits<double>::quiet_NaN();

json intervalJson(const stats::Interval& i) {
  return i.valid() ? json::array({i.low, i.high}) : json(nullptr);
}

json meanOrNull(std::span<const double> values) {
  const Distribution d = describe(values);
  return d.count ? json(d.mean) : json(nullptr);
}

/// The paired differences b − a of violation fraction and length on the same rows.
json pairedMeasures(const RunTable& t, const WeightColumns& a, const WeightColumns& b,
                    const stats::BootstrapSettings& settings, const std::string& name) {
  return {{"violation_fraction", pairedDifferenceJson(stats::pairedDifference(
                                     a.violation_fraction, b.violation_fraction, t.roadmap_rows,
                                     settings, stats::streamOf(name + " violation_fraction")))},
          {"length",
           pairedDifferenceJson(stats::pairedDifference(
               a.length, b.length, t.roadmap_rows, settings, stats::streamOf(name + " length")))}};
}

/// Each roadmap's mean of `values` (null for a roadmap with none).
json perRoadmapMeans(const RunTable& t, const std::vector<double>& values) {
  json out = json::array();
  std::size_t start = 0;
  for (const std::size_t n : t.roadmap_rows) {
    out.push_back(meanOrNull(std::span(values).subspan(start, n)));
    start += n;
  }
  return out;
}

json varianceJson(const stats::VarianceSplit& s) {
  return {{"roadmap", s.between},
          {"queries", s.within},
          {"roadmap_share", s.roadmap_share},
          {"roadmap_share_of_mean", s.roadmap_share_of_mean}};
}

std::string weightName(double w) { return "weight " + numberText(w); }

}  // namespace

json pairedDifferenceJson(const stats::PairedDifference& p) {
  return {{"pairs", p.pairs},
          {"mean_difference", std::isfinite(p.mean) ? json(p.mean) : json(nullptr)},
          {"ci95", intervalJson(p.interval)},
          {"wilcoxon",
           {{"n", p.test.n},
            {"statistic", p.test.statistic},
            {"p_value", p.test.p_value},
            {"exact", p.test.exact}}}};
}

std::size_t RunTable::rows() const {
  std::size_t n = 0;
  for (const std::size_t r : roadmap_rows) n += r;
  return n;
}

void RunTable::addRow(std::size_t regions) {
  for (WeightColumns& c : columns) {
    for (auto* v : {&c.violation_fraction, &c.violation_fraction_ends_out_of_view, &c.length,
                    &c.length_ratio, &c.exposure})
      v->push_back(kMissing);
    c.seen.resize(regions);
    for (auto& s : c.seen) s.push_back(kMissing);
  }
}

RunTable runTable(const SweepResult& result, std::size_t regions, std::uint64_t roadmap_seed) {
  RunTable t;
  t.weights = result.weights;
  t.columns.resize(result.weights.size());
  if (result.queries > 0) {  // an empty cluster is none
    t.roadmap_rows = {result.queries};
    t.roadmap_seeds = {roadmap_seed};
  }
  for (std::size_t q = 0; q < result.queries; ++q) {
    t.addRow(regions);
    for (std::size_t w = 0; w < result.weights.size(); ++w) {
      const PathRecord& r = result.at(q, w);
      if (!r.solved) continue;
      WeightColumns& c = t.columns[w];
      ++c.solved;
      c.violation_fraction[q] = r.violationFraction();
      if (result.ends_in_view[q] == 0)
        c.violation_fraction_ends_out_of_view[q] = r.violationFraction();
      c.length[q] = r.length;
      c.length_ratio[q] = result.lengthRatio(q, w);
      c.exposure[q] = r.exposure;
      for (std::size_t i = 0; i < regions; ++i) c.seen[i][q] = r.seen[i];
    }
  }
  return t;
}

json intervalsJson(const RunTable& t, const stats::BootstrapSettings& s) {
  return {{"method", stats::bootstrapMethod(t.roadmap_rows.size())},
          {"confidence", s.confidence},
          {"resamples", s.resamples},
          {"seed", s.seed},
          {"roadmaps", t.roadmap_rows.size()},
          {"rows", t.rows()}};
}

json runTableSummary(const RunTable& t, const std::vector<std::string>& regions, bool has_exposure,
                     const stats::BootstrapSettings& settings) {
  const bool several = t.roadmap_rows.size() > 1;
  const auto agnostic =
      std::find_if(t.weights.begin(), t.weights.end(), [](double w) { return std::abs(w) == 1.0; });
  json weights = json::array();
  for (std::size_t w = 0; w < t.weights.size(); ++w) {
    const WeightColumns& c = t.columns[w];
    // Every measure of the weight resampled with the same draws (one table, one stream).
    std::vector<std::span<const double>> columns = {c.violation_fraction,
                                                    c.violation_fraction_ends_out_of_view, c.length,
                                                    c.length_ratio, c.exposure};
    for (const auto& s : c.seen) columns.push_back(s);
    std::vector<stats::Interval> ci(columns.size());
    if (t.rows() > 0)
      ci = stats::bootstrapMeanIntervals(columns, t.roadmap_rows, settings,
                                         stats::streamOf(weightName(t.weights[w])));
    const auto distribution = [&](const std::vector<double>& v, std::size_t i) {
      json d = toJson(describe(v));
      d["mean_ci95"] = intervalJson(ci[i]);
      return d;
    };
    json seen_mean = json::object(), seen_ci = json::object();
    for (std::size_t i = 0; i < regions.size(); ++i) {
      seen_mean[regions[i]] = meanOrNull(c.seen[i]);
      seen_ci[regions[i]] = intervalJson(ci[5 + i]);
    }
    const double weight = t.weights[w];
    json entry = {{"weight", weight},
                  {"kind", weight > 1    ? "preserving"
                           : weight < -1 ? "violating"
                                         : "agnostic"},
                  {"queries", t.rows()},
                  {"solved", c.solved},
                  {"violation_fraction", distribution(c.violation_fraction, 0)},
                  {"violation_fraction_ends_out_of_view",
                   distribution(c.violation_fraction_ends_out_of_view, 1)},
                  {"length", distribution(c.length, 2)},
                  {"length_ratio_mean", meanOrNull(c.length_ratio)},
                  {"length_ratio_ci95", intervalJson(ci[3])},
                  {"exposure_mean", has_exposure ? meanOrNull(c.exposure) : json(nullptr)},
                  {"exposure_ci95", has_exposure ? intervalJson(ci[4]) : json(nullptr)},
                  {"seen_length_mean", std::move(seen_mean)},
                  {"seen_length_ci95", std::move(seen_ci)}};
    if (agnostic != t.weights.end() && std::abs(weight) != 1.0) {
      const WeightColumns& a = t.columns[static_cast<std::size_t>(agnostic - t.weights.begin())];
      entry["vs_agnostic"] = pairedMeasures(t, a, c, settings, weightName(weight) + " vs agnostic");
    }
    if (several) {
      entry["per_roadmap_mean"] = {{"violation_fraction", perRoadmapMeans(t, c.violation_fraction)},
                                   {"length", perRoadmapMeans(t, c.length)}};
      entry["variance_split"] = {
          {"violation_fraction",
           varianceJson(stats::splitVariance(c.violation_fraction, t.roadmap_rows))},
          {"length", varianceJson(stats::splitVariance(c.length, t.roadmap_rows))}};
    }
    weights.push_back(std::move(entry));
  }

  // Successive violating weights by growing |w|, each against the one before on the same rows.
  std::vector<std::size_t> violating;
  for (std::size_t w = 0; w < t.weights.size(); ++w)
    if (t.weights[w] < -1.0) violating.push_back(w);
  std::sort(violating.begin(), violating.end(),
            [&](std::size_t a, std::size_t b) { return t.weights[a] > t.weights[b]; });
  json steps = json::array();
  for (std::size_t i = 1; i < violating.size(); ++i) {
    const double from = t.weights[violating[i - 1]], to = t.weights[violating[i]];
    json step = pairedMeasures(t, t.columns[violating[i - 1]], t.columns[violating[i]], settings,
                               weightName(from) + " to " + numberText(to));
    step["from"] = from;
    step["to"] = to;
    steps.push_back(std::move(step));
  }
  json summary = {{"format", "privmap-sweep-summary"},
                  {"version", 1},
                  {"weights", std::move(weights)},
                  {"violating_steps", std::move(steps)},
                  {"intervals", intervalsJson(t, settings)}};
  if (several) summary["roadmap_seeds"] = t.roadmap_seeds;
  return summary;
}

}  // namespace privmap::batch
