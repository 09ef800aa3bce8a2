#include "privmap/batch/inspect_visibility.hpp"

#include <nlohmann/json.hpp>

#include "privmap/batch/config_csv.hpp"
#include "privmap/batch/json_output.hpp"
#include "privmap/batch/loaded_scene.hpp"
#include "privmap/kernels/kinematic_tree.hpp"
#include "privmap/scenes/occluders.hpp"

namespace privmap::batch {

void inspectVisibility(const std::filesystem::path& file, const std::string& group_name,
                       const std::filesystem::path& configs,
                       const kernels::VisibilitySettings& settings, std::ostream& out) {
  using nlohmann::json;
  const LoadedScene s = LoadedScene::load(file);
  const roadmap::ConfigurationChecker checker = s.checker(group_name);
  const auto rows = readConfigurations(configs, *s.scene.robot, checker.group());
  const kernels::VisibilityKernel kernel = scenes::visibilityKernel(s.scene, s.device, settings);
  const roadmap::RobotModel& robot = *s.scene.robot;
  const bool rays = settings.model == kernels::VisibilityModel::Rays;

  auto ws = checker.makeWorkspace();
  auto vis_ws = kernel.makeWorkspace();
  kernels::PoseVisibility result = kernel.makeResult();
  std::vector<json> lines;
  lines.reserve(rows.size());
  for (std::size_t r = 0; r < rows.size(); ++r) {
    checker.toFull(rows[r], ws.full);
    kernels::forwardKinematics(robot.tree(), ws.full.data(), ws.link_poses.data());
    const roadmap::CameraPose cam =
        roadmap::cameraPose(checker.group().camera, ws.link_poses.data());
    kernel.evaluate(cam.position, cam.frame, vis_ws, result);

    json line = {{"row", r},
                 {"config", rows[r]},
                 {"camera",
                  {{"link", robot.linkNames()[checker.group().camera.link]},
                   {"xyz", toJson(cam.position)},
                   {"quat_wxyz", toJsonWxyz(cam.orientation)},
                   {"axis", toJson(cam.axis)}}},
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
