#include "privmap/sensors/sensor_outputs.hpp"

#include <cmath>
#include <functional>

#include "privmap/foundation/text_format.hpp"
#include "privmap/sweep/sweep_outputs.hpp"

namespace privmap::batch {

namespace {

using nlohmann::json;

/// {"mean", "mean_ci95": [low, high]} of the values (null when there are none).
json meanJson(const std::vector<double>& values, const stats::BootstrapSettings& settings,
              const std::string& table) {
  if (values.empty()) return nullptr;
  double sum = 0.0;
  for (const double v : values) sum += v;
  const stats::Interval ci = stats::bootstrapMeanInterval(values, settings, stats::streamOf(table));
  return {{"mean", sum / static_cast<double>(values.size())},
          {"mean_ci95", ci.valid() ? json::array({ci.low, ci.high}) : json(nullptr)}};
}

/// The values of the solved records that `keep` selects.
template <class Record>
std::vector<double> column(const std::vector<Record>& records,
                           const std::function<bool(const Record&)>& keep,
                           const std::function<double(const Record&)>& value) {
  std::vector<double> out;
  for (const Record& r : records)
    if (r.solved && keep(r)) out.push_back(value(r));
  return out;
}

}  // namespace

std::string camerasCsv(const SensorRun& run) {
  std::string out = "query,weight,plan,solved,length,length_ratio";
  for (const std::string& v : run.views) out += "," + csvName("seen_by:" + v);
  out += '\n';
  for (const CameraRecord& r : run.camera_records) {
    out += std::to_string(r.query) + ",";
    appendNumber(out, run.weights[r.weight]);
    out += "," + csvName(run.views[r.plan]) + (r.solved ? ",1" : ",0");
    appendCsvField(out, r.solved ? r.length : kMissing);
    appendCsvField(out, r.solved ? r.length_ratio : kMissing);
    for (std::size_t v = 0; v < run.views.size(); ++v)
      appendCsvField(out, r.solved ? r.fraction[v] : kMissing);
    out += '\n';
  }
  return out;
}

std::string targetsCsv(const SensorRun& run) {
  std::string out =
      "query,weight,view,person,others,solved,target_fraction,others_fraction,length_ratio,"
      "untargeted_target_fraction,untargeted_length_ratio\n";
  for (const TargetRecord& r : run.target_records) {
    out += std::to_string(r.query) + ",";
    appendNumber(out, run.weights[r.weight]);
    out += "," + csvName(run.views[r.view]) + "," + csvName(run.people[r.person]) +
           (r.avoids_others ? ",avoided" : ",ignored") + (r.solved ? ",1" : ",0");
    for (const double v : {r.target_fraction, r.others_fraction, r.length_ratio,
                           r.untargeted_target_fraction, r.untargeted_length_ratio})
      appendCsvField(out, r.solved ? v : kMissing);
    out += '\n';
  }
  return out;
}

json sensorSummary(const SensorRun& run, const stats::BootstrapSettings& intervals) {
  json cameras = json::array();
  for (std::size_t w = 0; w < run.weights.size(); ++w)
    for (std::size_t p = 0; p < run.views.size(); ++p) {
      const auto mine = [&](const CameraRecord& r) { return r.weight == w && r.plan == p; };
      const std::string table =
          "sensors cameras w" + numberText(run.weights[w]) + " " + run.views[p];
      json seen = json::object();
      for (std::size_t v = 0; v < run.views.size(); ++v)
        seen[run.views[v]] =
            meanJson(column<CameraRecord>(run.camera_records, mine,
                                          [&](const CameraRecord& r) { return r.fraction[v]; }),
                     intervals, table + " seen by " + run.views[v]);
      cameras.push_back({{"weight", run.weights[w]},
                         {"plan", run.views[p]},
                         {"seen_by", seen},
                         {"length_ratio", meanJson(column<CameraRecord>(run.camera_records, mine,
                                                                        [](const CameraRecord& r) {
                                                                          return r.length_ratio;
                                                                        }),
                                                   intervals, table + " length ratio")}});
    }
  json targets = json::array();
  for (const double weight : run.violating_weights)
    for (std::size_t view = 0; view < run.views.size(); ++view)
      for (std::size_t person = 0; person < run.people.size(); ++person)
        for (const bool avoids : {false, true}) {
          const auto mine = [&](const TargetRecord& r) {
            return run.weights[r.weight] == weight && r.view == view && r.person == person &&
                   r.avoids_others == avoids;
          };
          const std::string table = "sensors targets w" + numberText(weight) + " " +
                                    run.views[view] + " " + run.people[person] +
                                    (avoids ? " avoided" : " ignored");
          const auto mean = [&](const char* name, double TargetRecord::*field) {
            return meanJson(column<TargetRecord>(run.target_records, mine,
                                                 [&](const TargetRecord& r) { return r.*field; }),
                            intervals, table + " " + name);
          };
          targets.push_back(
              {{"weight", weight},
               {"view", run.views[view]},
               {"person", run.people[person]},
               {"others", avoids ? "avoided" : "ignored"},
               {"target_fraction", mean("target", &TargetRecord::target_fraction)},
               {"untargeted_target_fraction",
                mean("untargeted target", &TargetRecord::untargeted_target_fraction)},
               {"capture_gain", meanJson(column<TargetRecord>(run.target_records, mine,
                                                              [](const TargetRecord& r) {
                                                                return r.target_fraction -
                                                                       r.untargeted_target_fraction;
                                                              }),
                                         intervals, table + " gain")},
               {"others_fraction", mean("others", &TargetRecord::others_fraction)},
               {"length_ratio", mean("length", &TargetRecord::length_ratio)},
               {"untargeted_length_ratio",
                mean("untargeted length", &TargetRecord::untargeted_length_ratio)}});
        }
  return {{"cameras", run.cameras},
          {"views", run.views},
          {"people", run.people},
          {"weights", run.weights},
          {"queries", run.queries.size()},
          {"camera_views", cameras},
          {"targets", targets},
          {"intervals",
           {{"method", stats::bootstrapMethod(1)},
            {"resamples", intervals.resamples},
            {"confidence", intervals.confidence},
            {"seed", intervals.seed}}}};
}

}  // namespace privmap::batch
