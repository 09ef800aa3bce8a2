#include "privmap/labels/label_settings.hpp"

#include <nlohmann/json.hpp>

#include "privmap/foundation/input_error.hpp"

namespace privmap::batch {

std::optional<kernels::VisibilityModel> parseVisibilityModel(std::string_view word) {
  if (word == "rays") return kernels::VisibilityModel::Rays;
  if (word == "analytic") return kernels::VisibilityModel::Analytic;
  return std::nullopt;
}

const char* visibilityModelName(kernels::VisibilityModel model) noexcept {
  return model == kernels::VisibilityModel::Rays ? "rays" : "analytic";
}

kernels::VisibilitySettings visibilitySettings(const std::string& model,
                                               const std::string& occlusion, std::size_t rays) {
  kernels::VisibilitySettings s;
  const auto parsed = parseVisibilityModel(model);
  if (!parsed)
    throw InputError("--model: unknown model '" + model + "' (expected rays or analytic)");
  s.model = *parsed;
  if (occlusion != "on" && occlusion != "off")
    throw InputError("--occlusion: expected on or off, found '" + occlusion + "'");
  s.occlusion = occlusion == "on";
  if (rays == 0) throw InputError("--rays: the bundle needs at least 1 ray");
  s.rays = rays;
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
