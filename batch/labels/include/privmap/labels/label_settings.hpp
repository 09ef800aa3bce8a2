#pragma once
// How a roadmap's edges are labelled: the camera model (the exact occlusion-free cone or a ray
// bundle that people and obstacles block), and the longest segment whose midpoint stands for
// it. One place turns the words users write ("rays", "analytic", "on", "off") into settings
// and settings back into words, for the command line, experiment files, manifests and logs.

#include <cstddef>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <string>
#include <string_view>

#include "privmap/kernels/visibility.hpp"

namespace privmap::batch {

struct LabelSettings {
  kernels::VisibilitySettings visibility;  ///< model, occlusion, rays
  std::optional<double> resolution;        ///< unset: the roadmap's motion-check resolution
  std::size_t threads = 0;                 ///< 0: all cores
};

/// "rays" or "analytic"; nullopt for any other word.
std::optional<kernels::VisibilityModel> parseVisibilityModel(std::string_view word);
/// "rays" / "analytic".
const char* visibilityModelName(kernels::VisibilityModel model) noexcept;

/// Command-line words into settings: InputError "--model: …", "--occlusion: …" or "--rays: …".
kernels::VisibilitySettings visibilitySettings(const std::string& model,
                                               const std::string& occlusion, std::size_t rays);

/// "rays 1024, occlusion on" / "analytic".
std::string describeVisibility(const kernels::VisibilitySettings& settings);

/// {"model", "occlusion", "rays"} as manifests and exports record them: occlusion false and
/// rays null for the analytic model.
nlohmann::json visibilityJson(const kernels::VisibilitySettings& settings);

}  // namespace privmap::batch
