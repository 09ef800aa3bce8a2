#include "privmap/labels/label_settings.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "privmap/foundation/input_error.hpp"
#include "privmap/foundation/text_format.hpp"

namespace privmap::batch {

std::optional<kernels::VisibilityModel> parseVisibilityModel(std::string_view word) {
  if (word == "rays") return kernels::VisibilityModel::Rays;
  if (word == "analytic") return kernels::VisibilityModel::Analytic;
  return std::nullopt;
}

const char* visibilityModelName(kernels::VisibilityModel model) noexcept {
  return model == kernels::VisibilityModel::Rays ? "rays" : "analytic";
}

SettingCheck checkRayCount(double rays, bool allow_large) {
  return checkSize(rays, {1, 16384, 4194304, "rays"}, allow_large);
}

SettingCheck checkResolution(double resolution) {
  if (std::isfinite(resolution) && resolution > 0.0) return std::nullopt;
  return SettingProblem{"must be a finite number greater than 0, found " + numberText(resolution)};
}

SettingCheck checkSegmentCount(const roadmap::RoadmapGraph& graph, double resolution,
                               bool allow_large) {
  if (auto bad = checkResolution(resolution)) return bad;
  double total = 0.0, longest = 0.0;
  for (std::size_t e = 0; e < graph.edgeCount(); ++e) {
    const double n = std::ceil(graph.length(e) / resolution);
    total += n;
    longest = std::max(longest, n);
  }
  const std::string at = "at resolution " + numberText(resolution);
  if (longest > 4294967295.0)
    return SettingProblem{at + " one edge alone has " + numberText(longest) +
                          " segments, more than a label can count (4294967295)"};
  return checkSize(total, {0, 2e8, 1e13, "segments"}, allow_large, at);
}

kernels::VisibilitySettings visibilitySettings(const std::string& model,
                                               const std::string& occlusion, double rays,
                                               bool allow_large) {
  kernels::VisibilitySettings s;
  const auto parsed = parseVisibilityModel(model);
  if (!parsed)
    throw InputError("--model: unknown model '" + model + "' (expected rays or analytic)");
  s.model = *parsed;
  if (occlusion != "on" && occlusion != "off")
    throw InputError("--occlusion: expected on or off, found '" + occlusion + "'");
  s.occlusion = occlusion == "on";
  require(checkRayCount(rays, allow_large), "--rays", kCommandLineLiftHint);
  s.rays = static_cast<std::size_t>(rays);
  return s;
}

std::string describeVisibility(const kernels::VisibilitySettings& s) {
  if (s.model == kernels::VisibilityModel::Analytic) return "analytic";
  return "rays " + std::to_string(s.rays) + ", occlusion " + (s.occlusion ? "on" : "off");
}

nlohmann::json visibilityJson(const kernels::VisibilitySettings& s) {
  const bool rays = s.model == kernels::VisibilityModel::Rays;
  return {{"model", visibilityModelName(s.model)},
          {"occlusion", rays && s.occlusion},
          {"rays", rays ? nlohmann::json(s.rays) : nlohmann::json(nullptr)}};
}

}  // namespace privmap::batch
