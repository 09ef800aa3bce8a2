#include "privmap/cli/inspect.hpp"

#include <nlohmann/json.hpp>
#include <sstream>

#include "privmap/cli/group_rows.hpp"
#include "privmap/cli/json_output.hpp"

namespace privmap::batch {

namespace {

using nlohmann::json;

const char* shapeName(scenes::Shape s) {
  switch (s) {
    case scenes::Shape::Box:
      return "box";
    case scenes::Shape::Sphere:
      return "sphere";
    case scenes::Shape::Cylinder:
      return "cylinder";
    case scenes::Shape::Mesh:
      return "mesh";
  }
  return "?";
}

}  // namespace

void inspectScene(const std::filesystem::path& file, std::ostream& out) {
  const scenes::LoadedScene s = scenes::LoadedScene::load(file);
  const scenes::Scene& scene = s.scene;
  const roadmap::RobotModel& robot = *scene.robot;
  std::vector<json> lines;
  lines.push_back({{"type", "scene"},
                   {"file", file.string()},
                   {"robot", robot.name()},
                   {"groups", scene.groups},
                   {"obstacles", scene.obstacles.size()},
                   {"humans", scene.humans.size()},
                   {"privacy_regions", scene.regions.size()},
                   {"triangles", s.world.triangle_count},
                   {"robot_spheres", robot.spheres().size()},
                   {"floor", scene.floor},
                   {"camera",
                    {{"fov_deg", scene.camera.fov_deg},
                     {"half_angle_rad", scene.camera.halfAngle()},
                     {"range", scene.camera.range}}}});
  for (const auto& name : scene.groups) {
    const roadmap::PlanningGroup g = scene.group(name);
    json joints = json::array();
    for (std::size_t i = 0; i < g.dimension(); ++i) {
      const auto& v = robot.variables()[g.variables[i]];
      joints.push_back({{"name", v.name},
                        {"lower", g.lower[i]},
                        {"upper", g.upper[i]},
                        {"continuous", v.continuous}});
    }
    lines.push_back(
        {{"type", "group"},
         {"name", name},
         {"dimension", g.dimension()},
         {"joints", joints},
         {"camera",
          {{"link", robot.linkNames()[g.camera.link]}, {"axis", toJson(g.camera.axis)}}}});
  }
  for (std::size_t i = 0; i < scene.regions.size(); ++i) {
    const auto& r = scene.regions[i];
    lines.push_back({{"type", "region"},
                     {"index", i},
                     {"name", r.name},
                     {"center", toJson(r.center)},
                     {"radius", r.radius},
                     {"human", r.human >= 0 ? json(scene.humans[r.human].name) : json(nullptr)}});
  }
  for (const auto& o : scene.obstacles) {
    json line = {{"type", "obstacle"},
                 {"name", o.name},
                 {"shape", shapeName(o.shape)},
                 {"pose", poseJson(o.pose)}};
    if (o.shape == scenes::Shape::Mesh) line["mesh"] = o.mesh.string();
    lines.push_back(line);
  }
  for (const auto& h : scene.humans)
    lines.push_back({{"type", "human"},
                     {"name", h.name},
                     {"mesh", h.mesh.string()},
                     {"pose", poseJson(h.pose)},
                     {"height", h.scale * scenes::kShippedHumanHeight},
                     {"head_center", toJson(h.headCenter())},
                     {"privacy_radius", h.privacy_radius}});
  writeJsonLines(lines, out);
}

void inspectFk(const std::filesystem::path& file, const std::string& group_name,
               const std::filesystem::path& configs, std::ostream& out) {
  const GroupRows g = GroupRows::load(file, group_name, configs);
  const roadmap::RobotModel& robot = *g.loaded.scene.robot;
  auto ws = g.checker.makeWorkspace();
  std::vector<json> lines;
  for (std::size_t r = 0; r < g.rows.size(); ++r) {
    const roadmap::CameraPose cam = g.place(r, ws);
    json links = json::object();
    for (std::size_t l = 0; l < robot.linkNames().size(); ++l)
      if (!robot.isVirtualLink(static_cast<std::int32_t>(l)))
        links[robot.linkNames()[l]] = poseJson(ws.link_poses[l]);
    lines.push_back(
        {{"row", r}, {"config", g.rows[r]}, {"links", links}, {"camera", cameraJson(g, cam)}});
  }
  writeJsonLines(lines, out);
}

void inspectCollision(const std::filesystem::path& file, const std::string& group_name,
                      const std::filesystem::path& configs, std::ostream& out) {
  const GroupRows g = GroupRows::load(file, group_name, configs);
  const roadmap::RobotModel& robot = *g.loaded.scene.robot;
  const scenes::SceneWorld& world = g.loaded.world;
  auto ws = g.checker.makeWorkspace();
  std::vector<json> lines;
  for (std::size_t r = 0; r < g.rows.size(); ++r) {
    const roadmap::Contact c = g.checker.check(g.rows[r], ws);
    json line = {{"row", r}, {"valid", c.valid()}};
    using Kind = roadmap::Contact::Kind;
    switch (c.kind) {
      case Kind::None:
        break;
      case Kind::NotFinite:
      case Kind::OutOfBounds:
        line["reason"] = c.kind == Kind::NotFinite ? "not_finite" : "out_of_bounds";
        line["joint"] = robot.variables()[g.checker.group().variables[c.variable]].name;
        break;
      case Kind::SelfCollision:
        line["reason"] = "self_collision";
        line["links"] = {robot.linkNames()[c.link_a], robot.linkNames()[c.link_b]};
        break;
      case Kind::Obstacle:
        line["reason"] = "obstacle";
        line["link"] = robot.linkNames()[c.link_a];
        line["obstacle"] = world.describe(c.obstacle);
        break;
    }
    if (!c.valid())
      line["message"] = roadmap::describeContact(
          c, g.checker, [&](const kernels::ObstacleHit& h) { return world.describe(h); });
    lines.push_back(line);
  }
  writeJsonLines(lines, out);
}

}  // namespace privmap::batch
