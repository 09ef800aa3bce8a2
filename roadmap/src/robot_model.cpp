#include "privmap/roadmap/robot_model.hpp"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <numbers>
#include <optional>

#include "privmap/foundation/input_error.hpp"
#include "privmap/foundation/utf8_text.hpp"
#include "privmap/foundation/yaml_input.hpp"

namespace privmap::roadmap {

namespace {

using kernels::JointKind;

constexpr double kInf = std::numeric_limits<double>::infinity();

Eigen::Isometry3d toIsometry(const urdf::Pose& pose) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  t.linear() =
      Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z)
          .normalized()
          .toRotationMatrix();
  return t;
}

/// Collects urdfdom's console messages while it parses, so that a rejected URDF becomes one
/// line saying why instead of urdfdom's own lines on stderr.
class UrdfMessages : public console_bridge::OutputHandler {
 public:
  UrdfMessages() : previous_(console_bridge::getOutputHandler()) {
    console_bridge::useOutputHandler(this);
  }
  ~UrdfMessages() override { console_bridge::useOutputHandler(previous_); }
  UrdfMessages(const UrdfMessages&) = delete;
  UrdfMessages& operator=(const UrdfMessages&) = delete;

  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level < console_bridge::CONSOLE_BRIDGE_LOG_ERROR || !first_error_.empty()) return;
    first_error_ = text;
    for (char& c : first_error_)
      if (c == '\n' || c == '\r') c = ' ';
  }
  const std::string& firstError() const noexcept { return first_error_; }

 private:
  console_bridge::OutputHandler* previous_;
  std::string first_error_;
};

const char* geometryName(int type) {
  switch (type) {
    case urdf::Geometry::BOX:
      return "box";
    case urdf::Geometry::CYLINDER:
      return "cylinder";
    case urdf::Geometry::MESH:
      return "mesh";
    default:
      return "sphere";
  }
}

/// urdfdom's parse of the file, or an InputError with the first reason urdfdom gave.
urdf::ModelInterfaceSharedPtr parseUrdf(const std::filesystem::path& urdf_path) {
  const std::string file = urdf_path.string();
  if (!std::ifstream(urdf_path)) throw InputError(file + ": cannot read the URDF file");
  urdf::ModelInterfaceSharedPtr urdf;
  std::string why;
  {
    const UrdfMessages messages;  // only while urdfdom parses
    urdf = urdf::parseURDFFile(file);
    why = messages.firstError();
  }
  if (!urdf)
    throw InputError(file + ": urdfdom rejected the URDF: " +
                     (why.empty() ? "not a valid robot description" : why));
  return urdf;
}

/// The URDF's root link; a planar base can only carry the root, as it moves the whole robot.
urdf::LinkConstSharedPtr requireRoot(const urdf::ModelInterface& urdf, const std::string& file,
                                     const std::string& planar_base_link) {
  const urdf::LinkConstSharedPtr root = urdf.getRoot();
  if (!root) throw InputError(file + ": the URDF has no root link");
  if (!planar_base_link.empty() && planar_base_link != root->name)
    throw InputError(file + ": planar_base: link '" + planar_base_link +
                     "' must be the URDF's root link ('" + root->name + "')");
  return root;
}

/// The kinematic tree with its per-link names and flags and the variables, kept in step as
/// links are added; RobotModel::fromUrdf moves them into the model.
struct TreeParts {
  kernels::KinematicTree tree;
  std::vector<std::string> link_names, joint_names;
  std::vector<bool> link_is_virtual;
  std::vector<Variable> variables;

  /// `variable` null for a fixed joint; otherwise it becomes the next configuration variable.
  std::int32_t addLink(std::int32_t parent, const Eigen::Isometry3d& origin, JointKind kind,
                       const Eigen::Vector3d& axis, const std::string& link_name,
                       const std::string& joint_name, bool is_virtual, const Variable* variable) {
    std::int32_t var = -1;
    if (variable) {
      var = static_cast<std::int32_t>(variables.size());
      variables.push_back(*variable);
    }
    const std::int32_t index = tree.addLink(parent, origin, kind, axis, var);
    link_names.push_back(link_name);
    joint_names.push_back(joint_name);
    link_is_virtual.push_back(is_virtual);
    return index;
  }
};

/// Where the URDF's root link hangs and the joint that moves it.
struct BaseJoint {
  std::int32_t attach = -1;
  JointKind kind = JointKind::Fixed;
  std::optional<Variable> variable;
};

/// The world link and, for a planar base, virtual x and y slides; the root's own joint is then
/// the base's yaw. Without a planar base the root is fixed to the world.
BaseJoint addWorldAndBase(TreeParts& parts, bool planar_base) {
  const Eigen::Isometry3d identity = Eigen::Isometry3d::Identity();
  BaseJoint base;
  base.attach = parts.addLink(-1, identity, JointKind::Fixed, Eigen::Vector3d::UnitZ(), "world", "",
                              true, nullptr);
  if (planar_base) {
    const Variable bx{"base_x", -kInf, kInf, false, 0.0};
    const Variable by{"base_y", -kInf, kInf, false, 0.0};
    base.attach = parts.addLink(base.attach, identity, JointKind::Prismatic,
                                Eigen::Vector3d::UnitX(), "base_x_virtual", "base_x", true, &bx);
    base.attach = parts.addLink(base.attach, identity, JointKind::Prismatic,
                                Eigen::Vector3d::UnitY(), "base_y_virtual", "base_y", true, &by);
    base.kind = JointKind::Revolute;
    base.variable = Variable{"base_yaw", -std::numbers::pi, std::numbers::pi, true, 0.0};
  }
  return base;
}

/// A URDF joint as the tree stores it: kind, variable (none when fixed), unit axis.
struct JointSpec {
  JointKind kind = JointKind::Fixed;
  std::optional<Variable> variable;
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
};

/// Validates one URDF joint; `where` prefixes every error ("file: joint 'name'").
JointSpec readJoint(const urdf::Joint& joint, const std::string& where) {
  JointSpec spec;
  switch (joint.type) {
    case urdf::Joint::FIXED:
      break;
    case urdf::Joint::REVOLUTE:
    case urdf::Joint::PRISMATIC:
      spec.kind = joint.type == urdf::Joint::REVOLUTE ? JointKind::Revolute : JointKind::Prismatic;
      if (!joint.limits) throw InputError(where + ": limit: missing lower/upper limits");
      if (!(joint.limits->lower <= joint.limits->upper))
        throw InputError(where + ": limit: lower is above upper");
      spec.variable = Variable{joint.name, joint.limits->lower, joint.limits->upper, false, 0.0};
      break;
    case urdf::Joint::CONTINUOUS:
      spec.kind = JointKind::Revolute;
      spec.variable = Variable{joint.name, -std::numbers::pi, std::numbers::pi, true, 0.0};
      break;
    default:
      throw InputError(where +
                       ": type: only fixed, revolute, continuous and prismatic joints "
                       "are supported");
  }
  if (joint.mimic) throw InputError(where + ": mimic: mimic joints are not supported");
  const Eigen::Vector3d axis(joint.axis.x, joint.axis.y, joint.axis.z);
  if (spec.kind != JointKind::Fixed && axis.norm() < 1e-12)
    throw InputError(where + ": axis: must not be zero");
  if (spec.kind != JointKind::Fixed) spec.axis = axis.normalized();
  if (spec.variable)
    spec.variable->default_value = std::clamp(0.0, spec.variable->lower, spec.variable->upper);
  return spec;
}

/// Adds the URDF's links under `base`, depth-first so that parents precede children (the
/// tree's invariant). Returns the URDF link of every tree index (null for virtual links).
std::vector<urdf::LinkConstSharedPtr> addUrdfLinks(TreeParts& parts,
                                                   const urdf::LinkConstSharedPtr& root,
                                                   const BaseJoint& base, const std::string& file) {
  struct Pending {
    urdf::LinkConstSharedPtr link;
    std::int32_t parent;
  };
  std::vector<urdf::LinkConstSharedPtr> link_by_index(parts.link_names.size());
  const std::int32_t root_index = parts.addLink(
      base.attach, Eigen::Isometry3d::Identity(), base.kind, Eigen::Vector3d::UnitZ(), root->name,
      base.variable ? base.variable->name : "", false, base.variable ? &*base.variable : nullptr);
  link_by_index.push_back(root);
  std::vector<Pending> stack;
  for (auto it = root->child_links.rbegin(); it != root->child_links.rend(); ++it)
    stack.push_back({*it, root_index});
  while (!stack.empty()) {
    const Pending p = stack.back();
    stack.pop_back();
    const urdf::JointConstSharedPtr joint = p.link->parent_joint;
    const JointSpec spec = readJoint(*joint, file + ": joint '" + joint->name + "'");
    const std::int32_t index = parts.addLink(
        p.parent, toIsometry(joint->parent_to_joint_origin_transform), spec.kind, spec.axis,
        p.link->name, joint->name, false, spec.variable ? &*spec.variable : nullptr);
    link_by_index.push_back(p.link);
    for (auto it = p.link->child_links.rbegin(); it != p.link->child_links.rend(); ++it)
      stack.push_back({*it, index});
  }
  return link_by_index;
}

/// The collision spheres of every link, by tree index; any other collision shape is an error,
/// as privmap checks collisions with spheres only.
kernels::LinkSpheres collectSpheres(const std::vector<urdf::LinkConstSharedPtr>& link_by_index,
                                    const std::string& file) {
  kernels::LinkSpheres spheres;
  for (std::size_t i = 0; i < link_by_index.size(); ++i) {
    const auto& link = link_by_index[i];
    if (!link) continue;
    for (const auto& collision : link->collision_array) {
      if (!collision || !collision->geometry) continue;
      if (collision->geometry->type != urdf::Geometry::SPHERE)
        throw InputError(file + ": link '" + link->name +
                         "': collision: geometry must be spheres "
                         "(found " +
                         geometryName(collision->geometry->type) +
                         "); privmap checks collisions with spheres");
      const auto& sphere = static_cast<const urdf::Sphere&>(*collision->geometry);
      if (!(sphere.radius > 0.0))
        throw InputError(file + ": link '" + link->name +
                         "': collision: sphere radius must be > 0");
      const auto& pos = collision->origin.position;
      spheres.link.push_back(static_cast<std::int32_t>(i));
      spheres.center.emplace_back(pos.x, pos.y, pos.z);
      spheres.radius.push_back(sphere.radius);
    }
  }
  return spheres;
}

std::int32_t requireLink(const yaml::YamlNode& node, const RobotModel& m) {
  const std::int32_t link = m.linkIndex(node.asString());
  if (link < 0)
    node.fail("unknown link '" + node.asString() + "' (not in " + m.urdfPath().string() + ")");
  return link;
}

std::int32_t requireVariable(const yaml::YamlNode& node, const std::string& name,
                             const RobotModel& m) {
  const std::int32_t var = m.variableIndex(name);
  if (var < 0) node.fail("unknown joint '" + name + "' (not a moving joint of the robot)");
  return var;
}

}  // namespace

CameraMount readCameraMount(const yaml::YamlNode& camera, const RobotModel& m) {
  CameraMount mount;
  mount.link = requireLink(camera["link"], m);
  const Eigen::Vector3d axis = camera["axis"].asVector3();
  if (axis.norm() < 1e-9) camera["axis"].fail("the viewing axis must not be zero");
  mount.axis = axis.normalized();
  mount.camera_in_link =
      Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), mount.axis).toRotationMatrix();
  return mount;
}

namespace {

/// One `groups:` entry: its joints (each once, at least one) with their limits, and its camera.
PlanningGroup readGroup(const std::string& name, const yaml::YamlNode& node, const RobotModel& m) {
  node.allowOnly({"joints", "camera"});
  PlanningGroup g;
  g.name = name;
  for (const auto& joint : node["joints"].items()) {
    const std::int32_t var = requireVariable(joint, joint.asString(), m);
    if (std::find(g.variables.begin(), g.variables.end(), var) != g.variables.end())
      joint.fail("joint '" + joint.asString() + "' is listed twice");
    g.variables.push_back(var);
  }
  if (g.variables.empty()) node["joints"].fail("a group needs at least one joint");
  g.lower.resize(g.dimension());
  g.upper.resize(g.dimension());
  for (std::size_t i = 0; i < g.dimension(); ++i) {
    g.lower[i] = m.variables()[g.variables[i]].lower;
    g.upper[i] = m.variables()[g.variables[i]].upper;
  }
  node["camera"].allowOnly({"link", "axis"});
  g.camera = readCameraMount(node["camera"], m);
  return g;
}

/// `cameras:`: name -> {link, axis}, each name a plain word and not "camera" (the word for a
/// group's own camera).
std::vector<NamedCamera> readCameras(const yaml::YamlNode& node, const RobotModel& m) {
  std::vector<NamedCamera> cameras;
  for (const auto& [name, entry] : node.entries()) {
    if (const std::string problem = nameProblem(name); !problem.empty())
      entry.fail("the camera name " + problem);
    if (name == "camera") entry.fail("'camera' names a group's own camera; choose another name");
    entry.allowOnly({"link", "axis"});
    cameras.push_back({name, readCameraMount(entry, m)});
  }
  return cameras;
}

std::map<std::string, PlanningGroup> readGroups(const yaml::YamlNode& node, const RobotModel& m) {
  std::map<std::string, PlanningGroup> groups;
  for (const auto& [name, entry] : node.entries()) groups.emplace(name, readGroup(name, entry, m));
  return groups;
}

/// `named_states:` configurations: the robot's defaults with the listed joints set, each
/// within its limits.
std::map<std::string, Eigen::VectorXd> readNamedStates(const yaml::YamlNode& node,
                                                       const RobotModel& m) {
  std::map<std::string, Eigen::VectorXd> states;
  for (const auto& [name, entry] : node.entries()) {
    Eigen::VectorXd q = m.defaultConfiguration();
    for (const auto& [joint, value] : entry.entries()) {
      const std::int32_t var = requireVariable(value, joint, m);
      const double v = value.asDouble();
      const Variable& spec = m.variables()[var];
      if (v < spec.lower || v > spec.upper)
        value.fail("value " + std::to_string(v) + " is outside the joint's limits [" +
                   std::to_string(spec.lower) + ", " + std::to_string(spec.upper) + "]");
      q[var] = v;
    }
    states.emplace(name, std::move(q));
  }
  return states;
}

/// Appends the pairs of the allowed-collision file that `path_node` names.
void readAllowedCollisions(const yaml::YamlNode& path_node, const RobotModel& m,
                           std::vector<AllowedCollision>& allowed) {
  const yaml::YamlNode list = yaml::YamlNode::loadFile(path_node.asPath());
  list.allowOnly({"generated_by", "samples", "seed", "pairs"});
  for (const auto& pair : list["pairs"].items()) {
    const auto names = pair.items();
    if (names.size() != 3) pair.fail("expected [link_a, link_b, reason]");
    allowed.push_back({requireLink(names[0], m), requireLink(names[1], m), names[2].asString()});
  }
}

}  // namespace

RobotModel RobotModel::fromUrdf(const std::filesystem::path& urdf_path,
                                const std::string& planar_base_link) {
  const std::string file = urdf_path.string();
  const urdf::ModelInterfaceSharedPtr urdf = parseUrdf(urdf_path);
  const urdf::LinkConstSharedPtr root = requireRoot(*urdf, file, planar_base_link);

  RobotModel m;
  m.name_ = urdf->getName();
  m.urdf_path_ = urdf_path;

  TreeParts parts;
  const BaseJoint base = addWorldAndBase(parts, !planar_base_link.empty());
  const std::vector<urdf::LinkConstSharedPtr> link_by_index = addUrdfLinks(parts, root, base, file);
  m.spheres_ = collectSpheres(link_by_index, file);

  m.tree_ = std::move(parts.tree);
  m.link_names_ = std::move(parts.link_names);
  m.joint_names_ = std::move(parts.joint_names);
  m.link_is_virtual_ = std::move(parts.link_is_virtual);
  m.variables_ = std::move(parts.variables);
  const std::size_t n = m.link_names_.size();
  m.allowed_matrix_.assign(n, std::vector<bool>(n, false));
  m.floor_contact_.assign(n, false);
  return m;
}

RobotModel RobotModel::load(const std::filesystem::path& description,
                            bool with_allowed_collisions) {
  const yaml::YamlNode root = yaml::YamlNode::loadFile(description);
  root.allowOnly({"name", "urdf", "planar_base", "groups", "cameras", "named_states",
                  "floor_contact", "allowed_collisions"});
  RobotModel m = fromUrdf(root["urdf"].asPath(), root.get("planar_base", std::string()));
  m.description_path_ = description;
  if (root.has("name")) m.name_ = root["name"].asString();

  // Sections in file order, so that a broken description reports the same first error.
  if (const auto groups = root.optional("groups")) m.groups_ = readGroups(*groups, m);
  if (const auto cameras = root.optional("cameras")) m.cameras_ = readCameras(*cameras, m);
  if (const auto states = root.optional("named_states"))
    m.named_states_ = readNamedStates(*states, m);
  if (const auto floor = root.optional("floor_contact"))
    for (const auto& link : floor->items()) m.floor_contact_[requireLink(link, m)] = true;

  std::vector<AllowedCollision> allowed;
  for (const auto& [a, b] : m.adjacentLinkPairs()) allowed.push_back({a, b, "adjacent"});
  const auto acm = with_allowed_collisions ? root.optional("allowed_collisions") : std::nullopt;
  if (acm) readAllowedCollisions(*acm, m, allowed);
  m.setAllowedCollisions(std::move(allowed));
  return m;
}

std::int32_t RobotModel::linkIndex(const std::string& name) const noexcept {
  const auto it = std::find(link_names_.begin(), link_names_.end(), name);
  return it == link_names_.end() ? -1 : static_cast<std::int32_t>(it - link_names_.begin());
}

std::int32_t RobotModel::variableIndex(const std::string& name) const noexcept {
  const auto it = std::find_if(variables_.begin(), variables_.end(),
                               [&](const Variable& v) { return v.name == name; });
  return it == variables_.end() ? -1 : static_cast<std::int32_t>(it - variables_.begin());
}

const PlanningGroup& RobotModel::group(const std::string& name) const {
  const auto it = groups_.find(name);
  if (it != groups_.end()) return it->second;
  std::string known;
  for (const auto& [n, g] : groups_) known += (known.empty() ? "" : ", ") + n;
  throw InputError(description_path_.string() + ": groups: unknown group '" + name +
                   "' (known: " + known + ")");
}

Eigen::VectorXd RobotModel::defaultConfiguration() const {
  Eigen::VectorXd q(variables_.size());
  for (std::size_t i = 0; i < variables_.size(); ++i) q[i] = variables_[i].default_value;
  return q;
}

bool RobotModel::isCollisionAllowed(std::int32_t a, std::int32_t b) const noexcept {
  return a == b || allowed_matrix_[a][b];
}

std::vector<std::pair<std::int32_t, std::int32_t>> RobotModel::adjacentLinkPairs() const {
  std::vector<bool> has_spheres(link_names_.size(), false);
  for (const std::int32_t link : spheres_.link) has_spheres[link] = true;
  std::vector<std::pair<std::int32_t, std::int32_t>> pairs;
  for (std::size_t i = 0; i < link_names_.size(); ++i) {
    if (!has_spheres[i]) continue;
    std::int32_t up = tree_.parent[i];
    while (up >= 0 && !has_spheres[up]) up = tree_.parent[up];
    if (up >= 0) pairs.emplace_back(up, static_cast<std::int32_t>(i));
  }
  return pairs;
}

void RobotModel::setAllowedCollisions(std::vector<AllowedCollision> allowed) {
  const std::size_t n = link_names_.size();
  allowed_matrix_.assign(n, std::vector<bool>(n, false));
  for (const auto& a : allowed)
    allowed_matrix_[a.link_a][a.link_b] = allowed_matrix_[a.link_b][a.link_a] = true;
  allowed_ = std::move(allowed);
}

CameraPose cameraPose(const CameraMount& mount, const Eigen::Isometry3d* link_poses) noexcept {
  return cameraPose(mount, link_poses[mount.link]);
}

CameraPose cameraPose(const CameraMount& mount, const Eigen::Isometry3d& t) noexcept {
  const Eigen::Matrix3d r = t.rotation();
  return {t.translation(), Eigen::Quaterniond(r), r * mount.axis, r * mount.camera_in_link};
}

}  // namespace privmap::roadmap
