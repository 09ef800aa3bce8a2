#include "privmap/experiment/sensor_report.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>
#include <vector>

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
    for (const json& v : summary["views"])
      md << " " << percent(row["seen_by"][v.get<std::string>()]) << " |";
    md << " " << ratio(row["length_ratio"]) << " |\n";
  }
  md << "\n(mean violation fraction of the paths each view plans, measured through every view, "
        "with 95% intervals; length ratio: to the same view's agnostic path)\n";
}

/// The mean over people of one field's per-person means (each person counts once).
double overPeople(const std::vector<const json*>& rows, const char* field) {
  double sum = 0.0;
  std::size_t n = 0;
  for (const json* row : rows) {
    const double v = value((*row)[field]["mean"]);
    if (std::isfinite(v)) sum += v, ++n;
  }
  return n ? sum / static_cast<double>(n) : std::nan("");
}

void targetsTable(std::ostream& md, const json& summary) {
  md << "\n| w | through | others | target seen, targeted | target seen, untargeted | gain | "
        "others seen | length ratio (untargeted) | best captured |\n"
        "| ---: | --- | --- | ---: | ---: | ---: | ---: | ---: | --- |\n";
  // One row per weight, view and mode, over the people (each person's detail: summary.json).
  std::vector<std::tuple<json, std::string, std::string>> keys;
  for (const json& row : summary["targets"]) {
    const auto key = std::make_tuple(row["weight"], row["view"].get<std::string>(),
                                     row["others"].get<std::string>());
    if (std::find(keys.begin(), keys.end(), key) == keys.end()) keys.push_back(key);
  }
  const auto pct = [](double v) { return std::isfinite(v) ? fixed(100.0 * v, 2) + "%" : "–"; };
  for (const auto& [weight, view, others] : keys) {
    std::vector<const json*> rows;
    const json* best = nullptr;
    for (const json& row : summary["targets"])
      if (row["weight"] == weight && row["view"] == view && row["others"] == others) {
        rows.push_back(&row);
        if (!best || value(row["capture_gain"]["mean"]) > value((*best)["capture_gain"]["mean"]))
          best = &row;
      }
    md << "| " << weightText(weight) << " | " << view << " | " << others << " | "
       << pct(overPeople(rows, "target_fraction")) << " | "
       << pct(overPeople(rows, "untargeted_target_fraction")) << " | "
       << pct(overPeople(rows, "capture_gain")) << " | " << pct(overPeople(rows, "others_fraction"))
       << " | " << fixed(overPeople(rows, "length_ratio"), 3) << " ("
       << fixed(overPeople(rows, "untargeted_length_ratio"), 3) << ") | "
       << (best ? (*best)["person"].get<std::string>() + " " + percent((*best)["capture_gain"])
                : std::string("–"))
       << " |\n";
  }
  md << "\n(\"target seen\": the fraction of the path's length that sees the target, for the "
        "agent seeking that person alone and for the one seeking anyone at the same weight "
        "through the same view, on the same queries, averaged over the people; gain: their "
        "paired difference; others seen: the fraction seeing someone else but not the target; "
        "others ignored, or avoided with |w| of their own; best captured: the person whose "
        "capture grows most, with the 95% interval of the gain. Per person: `summary.json`, "
        "`targets.csv`)\n";
}

}  // namespace

void sensorSection(std::ostream& md, const StudyOutcome& s) {
  if (!s.sensors.is_object()) return;
  const json& summary = s.sensors;
  md << "\n### Several cameras and targeted double agents\n\n";
  if (!s.sensors_figure.empty())
    md << "![" << s.name << " sensors](" << s.sensors_figure << ")\n\n";
  md << "Cameras ";
  for (std::size_t i = 0; i < summary["cameras"].size(); ++i)
    md << (i ? ", " : "") << "`" << summary["cameras"][i].get<std::string>() << "`";
  md << "; " << summary["queries"].get<std::size_t>() << " queries. Files: [`" << s.sensors_folder
     << "/cameras.csv`](" << s.sensors_folder << "/cameras.csv), [`targets.csv`]("
     << s.sensors_folder << "/targets.csv).\n\n";
  camerasTable(md, summary);
  if (!summary["targets"].empty()) targetsTable(md, summary);
}

}  // namespace privmap::batch
