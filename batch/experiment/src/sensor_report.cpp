#include "privmap/experiment/sensor_report.hpp"

#include <cmath>

#include "privmap/foundation/text_format.hpp"

namespace privmap::batch {

namespace {

using nlohmann::json;

double value(const json& j) { return j.is_number() ? j.get<double>() : std::nan(""); }

/// "2.17% [1.96, 2.39]" of a {"mean", "mean_ci95"} entry, as percentages; "–" when missing.
std::string percent(const json& entry) {
  if (!entry.is_object() || !entry["mean"].is_number()) return "–";
  std::string out = fixed(100.0 * value(entry["mean"]), 2) + "%";
  if (const json& ci = entry["mean_ci95"]; ci.is_array())
    out += " [" + fixed(100.0 * value(ci[0]), 2) + ", " + fixed(100.0 * value(ci[1]), 2) + "]";
  return out;
}

std::string ratio(const json& entry) {
  if (!entry.is_object() || !entry["mean"].is_number()) return "–";
  return fixed(value(entry["mean"]), 3);
}

std::string weightText(const json& w) { return numberText(value(w)); }

void camerasTable(std::ostream& md, const json& summary) {
  md << "| w | planned through |";
  for (const json& v : summary["views"]) md << " seen by " << v.get<std::string>() << " |";
  md << " length ratio |\n| ---: | --- |";
  for (std::size_t i = 0; i < summary["views"].size(); ++i) md << " ---: |";
  md << " ---: |\n";
  for (const json& row : summary["camera_views"]) {
    md << "| " << weightText(row["weight"]) << " | " << row["plan"].get<std::string>() << " |";
    for (const json& v : summary["views"]) md << " " << percent(row["seen_by"][v.get<std::string>()]) << " |";
    md << " " << ratio(row["length_ratio"]) << " |\n";
  }
  md << "\n(mean violation fraction of the paths each view plans, measured through every view, "
        "with 95% intervals; length ratio: to the same view's agnostic path)\n";
}

void targetsTable(std::ostream& md, const json& summary) {
  md << "\n| w | target | others | target seen, targeted | target seen, untargeted | gain | "
        "others seen | length ratio (untargeted) |\n"
        "| ---: | --- | --- | ---: | ---: | ---: | ---: | ---: |\n";
  for (const json& row : summary["targets"])
    md << "| " << weightText(row["weight"]) << " | " << row["person"].get<std::string>() << " | "
       << row["others"].get<std::string>() << " | " << percent(row["target_fraction"]) << " | "
       << percent(row["untargeted_target_fraction"]) << " | " << percent(row["capture_gain"])
       << " | " << percent(row["others_fraction"]) << " | " << ratio(row["length_ratio"]) << " ("
       << ratio(row["untargeted_length_ratio"]) << ") |\n";
  md << "\n(through every camera; \"target seen\": the fraction of the path's length that sees "
        "the target, for the agent seeking that person alone and for the one seeking anyone at "
        "the same weight, on the same queries; gain: their paired difference; others seen: the "
        "fraction that sees someone else but not the target; others ignored, or avoided with "
        "|w| of their own)\n";
}

}  // namespace

void sensorSection(std::ostream& md, const StudyOutcome& s) {
  if (!s.sensors.is_object()) return;
  const json& summary = s.sensors;
  md << "\n### Several cameras and targeted double agents\n\n";
  if (!s.sensors_figure.empty()) md << "![" << s.name << " sensors](" << s.sensors_figure << ")\n\n";
  md << "Cameras " ;
  for (std::size_t i = 0; i < summary["cameras"].size(); ++i)
    md << (i ? ", " : "") << "`" << summary["cameras"][i].get<std::string>() << "`";
  md << "; " << summary["queries"].get<std::size_t>() << " queries. Files: [`" << s.sensors_folder
     << "/cameras.csv`](" << s.sensors_folder << "/cameras.csv), [`targets.csv`]("
     << s.sensors_folder << "/targets.csv).\n\n";
  camerasTable(md, summary);
  if (!summary["targets"].empty()) targetsTable(md, summary);
}

}  // namespace privmap::batch
