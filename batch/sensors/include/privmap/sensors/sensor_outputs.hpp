#pragma once
// The cameras-and-targets study's tables (docs/cameras.md lists every column): cameras.csv
// (one row per query, weight and planning view), targets.csv (one row per query, violating
// weight, person and mode) and summary.json (their means with bootstrap intervals).

#include <nlohmann/json.hpp>
#include <string>

#include "privmap/sensors/sensor_study.hpp"
#include "privmap/stats/bootstrap.hpp"

namespace privmap::batch {

std::string camerasCsv(const SensorRun& run);
std::string targetsCsv(const SensorRun& run);

/// {"cameras": [...], "views": [...], "people": [...], "weights": [...],
///  "camera_views": [{"weight", "plan", "seen_by": {view: {"mean", "mean_ci95"}}, "length_ratio"}],
///  "targets": [{"weight", "person", "mode", "target_fraction", "untargeted_target_fraction",
///   "capture_gain", "others_fraction", "length_ratio", "untargeted_length_ratio"}, ...],
///  "intervals": {...}}; every mean over the solved queries, with its percentile-bootstrap
/// interval.
nlohmann::json sensorSummary(const SensorRun& run, const stats::BootstrapSettings& intervals);

}  // namespace privmap::batch
