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
#include <vector>

#include "privmap/foundation/setting_check.hpp"
#include "privmap/kernels/visibility.hpp"
#include "privmap/roadmap/roadmap_graph.hpp"

namespace privmap::batch {

struct LabelSettings {
  kernels::VisibilitySettings visibility;  ///< model, occlusion, rays
  std::optional<double> resolution;        ///< unset: the roadmap's motion-check resolution
  /// The cameras to look through, by name (empty: the group's own; docs/cameras.md).
  std::vector<std::string> cameras;
  std::size_t threads = 0;   ///< 0: all cores
  bool allow_large = false;  ///< lift the default work-size limits (below)
};

/// Rays in a bundle: 1 to 16384 (16 times the default), at most 4194304 with allow_large (each
/// thread holds the whole bundle's rays and hits).
SettingCheck checkRayCount(double rays, bool allow_large);
/// The longest segment: a finite number greater than 0.
SettingCheck checkResolution(double resolution);
/// The segments labelling `graph` at `resolution` evaluates: at most 4294967295 on one edge (a
/// label's counts are 32-bit) and 200 million in all by default (about 100 times the shipped
/// roadmaps' at their default resolution; each segment costs a forward-kinematics pose and
/// a ray bundle).
SettingCheck checkSegmentCount(const roadmap::RoadmapGraph& graph, double resolution,
                               bool allow_large);

/// "rays" or "analytic"; nullopt for any other word.
std::optional<kernels::VisibilityModel> parseVisibilityModel(std::string_view word);
/// "rays" / "analytic".
const char* visibilityModelName(kernels::VisibilityModel model) noexcept;

/// Command-line words into settings: InputError "--model: …", "--occlusion: …" or "--rays: …"
/// (checkRayCount, lifted by --allow-large).
kernels::VisibilitySettings visibilitySettings(const std::string& model,
                                               const std::string& occlusion, double rays,
                                               bool allow_large = false);

/// "rays 1024, occlusion on" / "analytic".
std::string describeVisibility(const kernels::VisibilitySettings& settings);

/// {"model", "occlusion", "rays"} as manifests and exports record them: occlusion false and
/// rays null for the analytic model.
nlohmann::json visibilityJson(const kernels::VisibilitySettings& settings);

}  // namespace privmap::batch
