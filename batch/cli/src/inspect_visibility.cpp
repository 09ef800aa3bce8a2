#include "privmap/cli/inspect_visibility.hpp"

#include <nlohmann/json.hpp>

#include "privmap/cli/group_rows.hpp"
#include "privmap/cli/json_output.hpp"
#include "privmap/scenes/occluders.hpp"

namespace privmap::batch {

void inspectVisibility(const std::filesystem::path& file, const std::string& group_name,
                       const std::filesystem::path& configs,
                       const kernels::VisibilitySettings& settings, std::ostream& out) {
  using nlohmann::json;
  const GroupRows g = GroupRows::load(file, group_name, configs);
  const kernels::VisibilityKernel kernel =
      scenes::visibilityKernel(g.loaded.scene, g.loaded.device, settings);
  const auto& rows = g.rows;
  const bool rays = settings.model == kernels::VisibilityModel::Rays;

  auto ws = g.checker.makeWorkspace();
  auto vis_ws = kernel.makeWorkspace();
  kernels::PoseVisibility result = kernel.makeResult();
  std::vector<json> lines;
  lines.reserve(rows.size());
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const roadmap::CameraPose cam = g.place(r, ws);
    kernel.evaluate(cam.position, cam.frame, vis_ws, result);

    json line = {{"row", r},
                 {"config", rows[r]},
                 {"camera", cameraJson(g, cam)},
                 {"model", rays ? "rays" : "analytic"},
                 {"occlusion", rays && settings.occlusion},
                 {"rays", rays ? json(kernel.bundle().size()) : json(nullptr)},
                 {"seen", result.seen}};
    if (rays) {
      std::vector<std::uint32_t> per_region(kernel.regions().size(), 0);
      for (std::size_t i = 0; i < result.seen.size(); ++i)
        per_region[result.seen[i]] = result.rays_seen[i];
      line["exposure"] = result.exposure;
      line["rays_seen"] = per_region;
    } else {
      line["exposure"] = nullptr;
      line["rays_seen"] = nullptr;
    }
    line["rays_traced"] = result.rays_traced;
    lines.push_back(std::move(line));
  }
  if (kernel.occluders()) kernel.occluders()->device().throwIfError();
  writeJsonLines(lines, out);
}

}  // namespace privmap::batch
