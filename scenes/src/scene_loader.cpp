#include <algorithm>
#include <cmath>
#include <fstream>
#include <initializer_list>
#include <map>
#include <numbers>
#include <string>
#include <vector>

#include "privmap/foundation/input_error.hpp"
#include "privmap/foundation/number_range.hpp"
#include "privmap/foundation/utf8_text.hpp"
#include "privmap/foundation/yaml_input.hpp"
#include "privmap/scenes/crowd.hpp"
#include "privmap/scenes/data_dir.hpp"
#include "privmap/scenes/scene.hpp"

namespace privmap::scenes {

namespace {

using yaml::YamlNode;

// What is meaningful in a room-scale robot scene. A value beyond is a typo or garbage, and
// left in it would overflow the geometry (a size of 1e308) or the work (a crowd's region).
constexpr NumberRange kCoordinate = closedRange(-1000, 1000, "m");
constexpr NumberRange kExtent = positiveUpTo(100, "m");  ///< sizes, radii, lengths, ranges
constexpr NumberRange kAngle = closedRange(-2 * std::numbers::pi, 2 * std::numbers::pi, "rad");
constexpr NumberRange kPersonHeight = positiveUpTo(3, "m");
constexpr NumberRange kMeshScale = positiveUpTo(1000);
constexpr NumberRange kJointValue = closedRange(-1000, 1000);  ///< before the joint's own limits
constexpr NumberRange kSpacing = closedRange(0.1, 100, "m");

/// Names of one kind of thing in the outputs, each with where the file gave it, so that a name
/// used twice is refused naming both places.
class NameRegistry {
 public:
  /// Fails at `where` when `name` is no fine name (privmap/foundation/utf8_text.hpp) or is
  /// taken already.
  void claim(const std::string& name, const YamlNode& where) {
    if (const std::string problem = nameProblem(name); !problem.empty())
      where.fail("the name " + problem);
    const auto [it, inserted] = first_.emplace(name, where);
    if (!inserted)
      where.fail("the name '" + name + "' is used twice: first by " + it->second.field() +
                 " (line " + std::to_string(it->second.line()) + ")");
  }

 private:
  std::map<std::string, YamlNode> first_;
};

/// Obstacles and humans share one namespace (they name hits in the outputs); privacy regions,
/// the humans' and the free-standing ones, another (they name `seen:` columns and JSON keys).
struct SceneNames {
  NameRegistry bodies, regions;
};

/// Where a listed item's name comes from: its `name` field, else the item (a default name).
YamlNode nameSource(const YamlNode& item) { return item.has("name") ? item["name"] : item; }

/// {xyz: [x, y, z], rpy: [r, p, y]} or {xyz: [...], yaw: y}; both parts optional.
Eigen::Isometry3d readPose(const YamlNode& node) {
  node.allowOnly({"xyz", "rpy", "yaw"});
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  if (const auto xyz = node.optional("xyz")) pose.translation() = xyz->asVector3In(kCoordinate);
  if (node.has("rpy") && node.has("yaw")) node["yaw"].fail("give either rpy or yaw, not both");
  if (const auto rpy = node.optional("rpy")) {
    const Eigen::Vector3d a = rpy->asVector3In(kAngle);
    // URDF convention: fixed-axis roll, pitch, yaw, i.e. R = Rz(yaw) Ry(pitch) Rx(roll).
    pose.linear() = (Eigen::AngleAxisd(a.z(), Eigen::Vector3d::UnitZ()) *
                     Eigen::AngleAxisd(a.y(), Eigen::Vector3d::UnitY()) *
                     Eigen::AngleAxisd(a.x(), Eigen::Vector3d::UnitX()))
                        .toRotationMatrix();
  }
  if (const auto yaw = node.optional("yaw"))
    pose.linear() =
        Eigen::AngleAxisd(yaw->asDoubleIn(kAngle), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return pose;
}

/// [min, max], both within `limits`.
std::pair<double, double> readRange(const YamlNode& node, const NumberRange& limits) {
  const std::vector<YamlNode> v = node.items();
  if (v.size() != 2) node.fail("expected [min, max]");
  const double lo = v[0].asDoubleIn(limits), hi = v[1].asDoubleIn(limits);
  if (!(lo < hi)) node.fail("expected min < max");
  return {lo, hi};
}

Workspace readRectangle(const YamlNode& node) {
  node.allowOnly({"x", "y"});
  const auto [x0, x1] = readRange(node["x"], kCoordinate);
  const auto [y0, y1] = readRange(node["y"], kCoordinate);
  return {x0, x1, y0, y1};
}

std::filesystem::path readMeshPath(const YamlNode& node) {
  const std::filesystem::path p = node.asPath();
  if (!std::ifstream(p)) node.fail("cannot read mesh file '" + p.string() + "'");
  return p;
}

Obstacle readObstacle(const YamlNode& node, std::size_t index) {
  node.allowOnly({"name", "type", "size", "radius", "length", "path", "scale", "pose"});
  Obstacle o;
  o.name = node.get("name", "obstacle_" + std::to_string(index));
  const YamlNode type = node["type"];
  const std::string t = type.asString();
  if (const auto pose = node.optional("pose")) o.pose = readPose(*pose);
  auto forbid = [&](std::initializer_list<const char*> keys) {
    for (const char* k : keys)
      if (node.has(k)) node[k].fail(std::string("not a field of a ") + t + " obstacle");
  };
  if (t == "box") {
    forbid({"radius", "length", "path", "scale"});
    o.shape = Shape::Box;
    o.size = node["size"].asVector3In(kExtent);
  } else if (t == "sphere") {
    forbid({"size", "length", "path", "scale"});
    o.shape = Shape::Sphere;
    o.radius = node["radius"].asDoubleIn(kExtent);
  } else if (t == "cylinder") {
    forbid({"size", "path", "scale"});
    o.shape = Shape::Cylinder;
    o.radius = node["radius"].asDoubleIn(kExtent);
    o.length = node["length"].asDoubleIn(kExtent);
  } else if (t == "mesh") {
    forbid({"size", "radius", "length"});
    o.shape = Shape::Mesh;
    o.mesh = readMeshPath(node["path"]);
    if (const auto scale = node.optional("scale")) o.scale = scale->asDoubleIn(kMeshScale);
  } else {
    type.fail("unknown obstacle type '" + t + "' (expected box, sphere, cylinder or mesh)");
  }
  return o;
}

Human readHuman(const YamlNode& node, std::size_t index) {
  node.allowOnly({"name", "mesh", "pose", "height", "head", "privacy_radius"});
  Human h;
  h.name = node.get("name", "human_" + std::to_string(index));
  h.mesh = node.has("mesh") ? readMeshPath(node["mesh"]) : shippedHumanMesh();
  if (const auto pose = node.optional("pose")) h.pose = readPose(*pose);
  if (const auto height = node.optional("height"))
    h.scale = height->asDoubleIn(kPersonHeight) / kShippedHumanHeight;
  h.head_local = node.has("head") ? node["head"].asVector3In(kCoordinate) : shippedHumanHead();
  if (node.has("mesh") && !node.has("head"))
    node["mesh"].fail("a human with its own mesh needs 'head' (head centre in the mesh frame)");
  if (const auto r = node.optional("privacy_radius")) h.privacy_radius = r->asDoubleIn(kExtent);
  return h;
}

/// The fields of a `crowd:` block, in the order an unknown field's message lists them.
constexpr std::initializer_list<const char*> kCrowdFields = {
    "count", "region", "min_spacing", "seed", "height", "facing", "privacy_radius", "mesh"};

/// YamlNode::allowOnly over kCrowdFields (without count and seed unless `count_and_seed`) and
/// the caller's extra fields. allowOnly takes a list fixed in the source, so a list built here
/// is checked entry by entry; its message then names the line of the entry's value, which is
/// the key's unless the value starts on a line below it.
void allowCrowdFields(const YamlNode& node, std::initializer_list<const char*> extra_keys,
                      bool count_and_seed) {
  if (count_and_seed && extra_keys.size() == 0) {
    node.allowOnly(kCrowdFields);
    return;
  }
  std::vector<std::string> allowed;
  for (const char* k : kCrowdFields)
    if (count_and_seed || (std::string(k) != "count" && std::string(k) != "seed"))
      allowed.emplace_back(k);
  allowed.insert(allowed.end(), extra_keys.begin(), extra_keys.end());
  for (const auto& [key, value] : node.entries()) {
    if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) continue;
    std::string list;
    for (const auto& k : allowed) list += (list.empty() ? "" : ", ") + k;
    value.fail("unknown field (expected one of: " + list + ")");
  }
}

/// The scene's `groups:` list; each must be a group of the robot, and there must be one.
std::vector<std::string> readSceneGroups(const YamlNode& root, const roadmap::RobotModel& robot) {
  std::vector<std::string> groups;
  for (const auto& g : root["groups"].items()) {
    const std::string name = g.asString();
    if (!robot.groups().count(name)) {
      std::string known;
      for (const auto& [n, grp] : robot.groups()) known += (known.empty() ? "" : ", ") + n;
      g.fail("unknown group '" + name + "' (the robot has: " + known + ")");
    }
    groups.push_back(name);
  }
  if (groups.empty()) root["groups"].fail("list at least one planning group");
  return groups;
}

/// Full configuration: robot defaults, then a named state, then joint values, then the base.
Eigen::VectorXd readFixedConfiguration(const YamlNode& root, const roadmap::RobotModel& robot) {
  Eigen::VectorXd q = robot.defaultConfiguration();
  if (const auto state = root.optional("state")) {
    const auto it = robot.namedStates().find(state->asString());
    if (it == robot.namedStates().end())
      state->fail("unknown named state '" + state->asString() + "'");
    q = it->second;
  }
  auto setVariable = [&](const YamlNode& node, const std::string& name, double value) {
    const std::int32_t var = robot.variableIndex(name);
    if (var < 0) node.fail("unknown joint '" + name + "'");
    const auto& spec = robot.variables()[var];
    if (value < spec.lower || value > spec.upper)
      node.fail("value " + std::to_string(value) + " is outside the joint's limits");
    q[var] = value;
  };
  if (const auto joints = root.optional("joints"))
    for (const auto& [name, value] : joints->entries())
      setVariable(value, name, value.asDoubleIn(kJointValue));
  if (const auto base = root.optional("base_pose")) {
    base->allowOnly({"x", "y", "yaw"});
    for (const char* key : {"x", "y", "yaw"})
      if (const auto v = base->optional(key))
        setVariable(*v, std::string("base_") + key,
                    v->asDoubleIn(std::string(key) == "yaw" ? kAngle : kCoordinate));
  }
  return q;
}

/// A group that moves the planar base samples x and y inside the workspace (Scene::group),
/// so such a group cannot be set up without one.
void requireWorkspaceForBase(const YamlNode& root, const Scene& scene) {
  for (const auto& name : scene.groups) {
    for (const std::int32_t var : scene.robot->group(name).variables) {
      const std::string& v = scene.robot->variables()[var].name;
      if ((v == "base_x" || v == "base_y") && !scene.workspace)
        root["groups"].fail("group '" + name + "' moves the base: the scene needs 'workspace'");
    }
  }
}

/// `fov_deg` and `range` override the defaults already in `camera` field by field.
void readConeFields(const YamlNode& node, CameraSpec& camera) {
  if (const auto fov = node.optional("fov_deg")) {
    camera.fov_deg = fov->asDoubleIn(positiveUpTo(180, "degrees"));
    if (camera.fov_deg >= 180.0) fov->fail("must be below 180 degrees");
  }
  if (const auto range = node.optional("range")) camera.range = range->asDoubleIn(kExtent);
}

/// `camera:`, the group's camera's cone.
void readCamera(const YamlNode& node, CameraSpec& camera) {
  node.allowOnly({"fov_deg", "range"});
  readConeFields(node, camera);
}

/// The robot's named cameras with the scene's cone, then `cameras:`, a list of {name, link,
/// axis, fov_deg, range}: a robot camera's name re-aims or re-cones it (every field optional),
/// a new name needs link and axis.
void readSceneCameras(const YamlNode* node, const roadmap::RobotModel& robot, Scene& scene) {
  for (const roadmap::NamedCamera& c : robot.cameras())
    scene.cameras.push_back({c.name, c.mount, scene.camera});
  if (!node) return;
  std::vector<std::string> listed;
  for (const YamlNode& item : node->items()) {
    item.allowOnly({"name", "link", "axis", "fov_deg", "range"});
    const std::string name = item["name"].asString();
    if (const std::string problem = nameProblem(name); !problem.empty())
      item["name"].fail("the camera name " + problem);
    if (name == kGroupCamera)
      item["name"].fail("'camera' names the group's own camera; choose another name");
    if (std::find(listed.begin(), listed.end(), name) != listed.end())
      item["name"].fail("camera '" + name + "' is listed twice");
    listed.push_back(name);
    auto it = std::find_if(scene.cameras.begin(), scene.cameras.end(),
                           [&](const SceneCamera& c) { return c.name == name; });
    if (it == scene.cameras.end()) {
      if (!item.has("link") || !item.has("axis"))
        item.fail("camera '" + name + "' is not one of the robot's: it needs link and axis");
      it = scene.cameras.insert(scene.cameras.end(), {name, {}, scene.camera});
    }
    if (item.has("link") || item.has("axis")) {
      if (!item.has("link") || !item.has("axis"))
        item.fail("camera '" + name + "': give link and axis together");
      it->mount = roadmap::readCameraMount(item, robot);
    }
    readConeFields(item, it->spec);
  }
}

/// A human's name is a body's and its privacy region's.
void claimHuman(SceneNames& names, const std::string& name, const YamlNode& where) {
  names.bodies.claim(name, where);
  names.regions.claim(name, where);
}

/// Obstacles, listed humans, then the crowd, which is placed clear of both.
void readObstaclesAndPeople(const YamlNode& root, Scene& scene, SceneNames& names) {
  if (const auto obstacles = root.optional("obstacles")) {
    const auto items = obstacles->items();
    for (std::size_t i = 0; i < items.size(); ++i) {
      scene.obstacles.push_back(readObstacle(items[i], i));
      names.bodies.claim(scene.obstacles.back().name, nameSource(items[i]));
    }
  }
  if (const auto humans = root.optional("humans")) {
    const auto items = humans->items();
    for (std::size_t i = 0; i < items.size(); ++i) {
      scene.humans.push_back(readHuman(items[i], i));
      claimHuman(names, scene.humans.back().name, nameSource(items[i]));
    }
  }
  if (const auto crowd = root.optional("crowd")) {
    scene.crowd = readCrowdSpec(*crowd);
    for (Human& h : generateCrowd(*scene.crowd, scene.humans, scene.file.string() + ": crowd",
                                  scene.obstacles)) {
      claimHuman(names, h.name, *crowd);
      scene.humans.push_back(std::move(h));
    }
  }
}

/// Each human's privacy region, in the humans' order.
void addHumanRegions(Scene& scene) {
  for (const auto& h : scene.humans)
    scene.regions.push_back({h.name, h.headCenter(), h.privacy_radius,
                             static_cast<std::int32_t>(&h - scene.humans.data())});
}

/// `privacy_regions:` spheres owned by no human, after the humans' own regions.
void addFreeRegions(const YamlNode& node, Scene& scene, SceneNames& names) {
  const auto items = node.items();
  for (std::size_t i = 0; i < items.size(); ++i) {
    items[i].allowOnly({"name", "center", "radius"});
    PrivacyRegion r;
    r.name = items[i].get("name", "region_" + std::to_string(i));
    names.regions.claim(r.name, nameSource(items[i]));
    r.center = items[i]["center"].asVector3In(kCoordinate);
    r.radius = items[i].has("radius") ? items[i]["radius"].asDoubleIn(kExtent) : 0.4;
    scene.regions.push_back(std::move(r));
  }
}

}  // namespace

CrowdSpec readCrowdSpec(const YamlNode& node, std::initializer_list<const char*> extra_keys,
                        bool count_and_seed) {
  allowCrowdFields(node, extra_keys, count_and_seed);
  CrowdSpec c;
  if (count_and_seed) {
    const long long count = node["count"].asInteger();
    if (count < 0) node["count"].fail("must not be negative");
    c.count = static_cast<std::size_t>(count);
  }
  c.region = readRectangle(node["region"]);
  if (const auto s = node.optional("min_spacing")) c.min_spacing = s->asDoubleIn(kSpacing);
  if (const auto seed = node.optional("seed")) {  // allowed only with count_and_seed
    const long long v = seed->asInteger();
    if (v < 0) seed->fail("must not be negative");
    c.seed = static_cast<std::uint64_t>(v);
  }
  if (const auto height = node.optional("height")) {
    if (height->isSequence())
      std::tie(c.height_min, c.height_max) = readRange(*height, kPersonHeight);
    else
      c.height_min = c.height_max = height->asDoubleIn(kPersonHeight);
  }
  if (const auto facing = node.optional("facing")) {
    if (facing->isSequence()) {
      const std::vector<YamlNode> p = facing->items();
      if (p.size() != 2) facing->fail("expected 'random' or a point [x, y] to face");
      c.face_point = Eigen::Vector2d(p[0].asDoubleIn(kCoordinate), p[1].asDoubleIn(kCoordinate));
    } else if (facing->asString() != "random") {
      facing->fail("expected 'random' or a point [x, y] to face");
    }
  }
  if (const auto r = node.optional("privacy_radius")) c.privacy_radius = r->asDoubleIn(kExtent);
  c.mesh = node.has("mesh") ? readMeshPath(node["mesh"]) : shippedHumanMesh();
  if (count_and_seed)
    if (const std::string problem = crowdCapacityProblem(c); !problem.empty())
      node["count"].fail(problem);
  return c;
}

double CameraSpec::halfAngle() const noexcept { return 0.5 * fov_deg * std::numbers::pi / 180.0; }

Eigen::Vector3d shippedHumanHead() { return {0.0, 0.0, 1.64}; }

roadmap::PlanningGroup Scene::group(const std::string& name) const {
  if (std::find(groups.begin(), groups.end(), name) == groups.end()) {
    std::string known;
    for (const auto& g : groups) known += (known.empty() ? "" : ", ") + g;
    throw InputError(file.string() + ": groups: the scene does not set up group '" + name +
                     "' (it has: " + known + ")");
  }
  roadmap::PlanningGroup g = robot->group(name);
  for (std::size_t i = 0; i < g.dimension(); ++i) {
    const std::string& var = robot->variables()[g.variables[i]].name;
    if (var != "base_x" && var != "base_y") continue;
    // Scene loading guarantees a workspace whenever a group moves the base.
    const bool x = var == "base_x";
    g.lower[i] = x ? workspace->x_min : workspace->y_min;
    g.upper[i] = x ? workspace->x_max : workspace->y_max;
  }
  return g;
}

Scene loadScene(const std::filesystem::path& file) {
  const YamlNode root = YamlNode::loadFile(file);
  root.allowOnly({"name", "description", "robot", "groups", "base_pose", "state", "joints",
                  "workspace", "floor", "camera", "cameras", "obstacles", "humans",
                  "privacy_regions", "crowd"});
  Scene scene;
  scene.file = file;

  const std::filesystem::path robot_file =
      root.has("robot") ? root["robot"].asPath() : shippedFetch();
  scene.robot = std::make_shared<const roadmap::RobotModel>(roadmap::RobotModel::load(robot_file));
  const roadmap::RobotModel& robot = *scene.robot;

  // The steps below run in this order so that a broken file reports the same first error.
  scene.groups = readSceneGroups(root, robot);
  scene.fixed_configuration = readFixedConfiguration(root, robot);
  if (const auto ws = root.optional("workspace")) scene.workspace = readRectangle(*ws);
  requireWorkspaceForBase(root, scene);
  if (const auto floor = root.optional("floor")) scene.floor = floor->asBool();
  if (const auto cam = root.optional("camera")) readCamera(*cam, scene.camera);
  const auto cameras = root.optional("cameras");
  readSceneCameras(cameras ? &*cameras : nullptr, robot, scene);
  SceneNames names;
  readObstaclesAndPeople(root, scene, names);
  addHumanRegions(scene);
  if (const auto regions = root.optional("privacy_regions")) addFreeRegions(*regions, scene, names);
  return scene;
}

}  // namespace privmap::scenes
