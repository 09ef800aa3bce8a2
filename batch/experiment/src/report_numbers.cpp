#include "privmap/experiment/report_numbers.hpp"

#include <cmath>
#include <cstdio>

#include "privmap/foundation/text_format.hpp"

namespace privmap::batch {

using nlohmann::json;

const json* weightEntry(const json& summary, double w) {
  if (!summary.contains("weights")) return nullptr;
  for (const json& entry : summary["weights"])
    if (entry["weight"].get<double>() == w) return &entry;
  return nullptr;
}

double meanOf(const json& entry, const char* metric) {
  if (!entry.contains(metric)) return std::nan("");
  const json& m = entry[metric]["mean"];
  return m.is_null() ? std::nan("") : m.get<double>();
}

stats::Interval intervalJson(const json& pair) {
  if (!pair.is_array() || pair.size() != 2 || !pair[0].is_number()) return {};
  return {pair[0].get<double>(), pair[1].get<double>()};
}

stats::Interval intervalOf(const json& entry, const char* metric) {
  if (!entry.contains(metric) || !entry[metric].contains("mean_ci95")) return {};
  return intervalJson(entry[metric]["mean_ci95"]);
}

std::string num(double v) {
  if (!std::isfinite(v)) return "–";
  char text[32];
  std::snprintf(text, sizeof text, std::abs(v) >= 1e-3 || v == 0.0 ? "%.3g" : "%.2e", v);
  return text;
}

std::string percent(double v) { return std::isfinite(v) ? fixed(100.0 * v, 2) + "%" : "–"; }

std::string intervalText(const stats::Interval& i, std::string (*format)(double)) {
  if (!i.valid()) return {};
  return " [" + format(i.low) + ", " + format(i.high) + "]";
}

std::string pText(double p) {
  if (!std::isfinite(p)) return "–";
  if (p < 1e-10) return "p < 1e-10";
  char text[32];
  std::snprintf(text, sizeof text, p < 1e-3 ? "p = %.1e" : "p = %.3f", p);
  return text;
}

}  // namespace privmap::batch
