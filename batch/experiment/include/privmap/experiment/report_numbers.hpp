#pragma once
// Reading summary.json for the report: a weight's entry, a measure's mean and its bootstrap
// interval, and numbers as the report prints them ("0.537 [0.512, 0.561]").

#include <nlohmann/json.hpp>
#include <string>

#include "privmap/stats/bootstrap.hpp"

namespace privmap::batch {

/// The summary entry of weight w, or null.
const nlohmann::json* weightEntry(const nlohmann::json& summary, double w);

/// entry[metric]["mean"] (NaN when null or absent).
double meanOf(const nlohmann::json& entry, const char* metric);
/// entry[metric]["mean_ci95"].
stats::Interval intervalOf(const nlohmann::json& entry, const char* metric);
/// A [low, high] pair or null as an interval.
stats::Interval intervalJson(const nlohmann::json& pair);

/// 3 significant digits, fixed or scientific as suits the magnitude; "–" when not finite.
std::string num(double v);
/// "100 v %" with 2 decimals; "–" when not finite.
std::string percent(double v);
/// " [low, high]" printed by `format`; empty for an invalid interval.
std::string intervalText(const stats::Interval& i, std::string (*format)(double) = num);
/// A p-value: "p = 0.031", "p < 1e-10".
std::string pText(double p);

}  // namespace privmap::batch
