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
#include "privmap/foundation/yaml_input.hpp"

namespace privmap::roadmap {

namespace {

using kernels::JointKind;

constexpr double kInf = std::numeric_limits<double>::infinity();

Eigen::Isometry3d toIsometry(const urdf::Pose& pose) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  t.linear() = Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y,
                                  pose.rotation.z)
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
    case urdf::Geometry::BOX: return "box";
    case urdf::Geometry::CYLINDER: return "cylinder";
    case urdf::Geometry::MESH: return "mesh";
    default: return "sphere";
  }
}

}  // namespace

RobotModel RobotModel::fromUrdf(const std::filesystem::path& urdf_path,
                                const std::string& planar_base_link) {
  const std::string file = urdf_path.string();
  if (!std::ifstream(urdf_path)) throw InputError(file + ": cannot read the URDF file");
  urdf::ModelInterfaceSharedPtr urdf;
  std::string why;
  {
    const UrdfMessages messages;
    urdf = urdf::parseURDFFile(file);
    why = messages.firstError();
  }
  if (!urdf)
    throw InputError(file + ": urdfdom rejected the URDF: " + (why.empty() ? "not a valid robot description" : why));
  const urdf::LinkConstSharedPtr root = urdf->getRoot();
  if (!root) throw InputError(file + ": the URDF has no root link");
  if (!planar_base_link.empty() && planar_base_link != root->name)
    throw InputError(file + ": planar_base: link '" + planar_base_link +
                     "' must be the URDF's root link ('" + root->name + "')");

  RobotModel m;
  m.name_ = urdf->getName();
  m.urdf_path_ = urdf_path;

  auto addLink = [&m](std::int32_t parent, const Eigen::Isometry3d& origin, JointKind kind,
                      const Eigen::Vector3d& axis, const std::string& link_name,
                      const std::string& joint_name, bool is_virtual,
                      const Variable* variable) -> std::int32_t {
    std::int32_t var = -1;
    if (variable) {
      var = static_cast<std::int32_t>(m.variables_.size());
      m.variables_.push_back(*variable);
    }
    const std::int32_t index = m.tree_.addLink(parent, origin, kind, axis, var);
    m.link_names_.push_back(link_name);
    m.joint_names_.push_back(joint_name);
    m.link_is_virtual_.push_back(is_virtual);
    return index;
  };

  const Eigen::Isometry3d identity = Eigen::Isometry3d::Identity();
  std::int32_t attach = addLink(-1, identity, JointKind::Fixed, Eigen::Vector3d::UnitZ(), "world",
                                "", true, nullptr);
  JointKind root_kind = JointKind::Fixed;
  std::optional<Variable> root_variable;
  if (!planar_base_link.empty()) {
    const Variable bx{"base_x", -kInf, kInf, false, 0.0};
    const Variable by{"base_y", -kInf, kInf, false, 0.0};
    attach = addLink(attach, identity, JointKind::Prismatic, Eigen::Vector3d::UnitX(),
                     "base_x_virtual", "base_x", true, &bx);
    attach = addLink(attach, identity, JointKind::Prismatic, Eigen::Vector3d::UnitY(),
                     "base_y_virtual", "base_y", true, &by);
    root_kind = JointKind::Revolute;
    root_variable = Variable{"base_yaw", -std::numbers::pi, std::numbers::pi, true, 0.0};
  }

  // Depth-first over the URDF tree, so parents precede children (the tree's invariant).
  struct Pending {
    urdf::LinkConstSharedPtr link;
    std::int32_t parent;
  };
  std::vector<urdf::LinkConstSharedPtr> link_by_index(m.link_names_.size());
  {
    const std::int32_t root_index =
        addLink(attach, identity, root_kind, Eigen::Vector3d::UnitZ(), root->name,
                root_variable ? root_variable->name : "", false,
                root_variable ? &*root_variable : nullptr);
    link_by_index.push_back(root);
    std::vector<Pending> stack;
    for (auto it = root->child_links.rbegin(); it != root->child_links.rend(); ++it)
      stack.push_back({*it, root_index});
    while (!stack.empty()) {
      const Pending p = stack.back();
      stack.pop_back();
      const urdf::JointConstSharedPtr joint = p.link->parent_joint;
      const std::string where = file + ": joint '" + joint->name + "'";
      JointKind kind = JointKind::Fixed;
      std::optional<Variable> var;
      switch (joint->type) {
        case urdf::Joint::FIXED: break;
        case urdf::Joint::REVOLUTE:
        case urdf::Joint::PRISMATIC:
          kind = joint->type == urdf::Joint::REVOLUTE ? JointKind::Revolute : JointKind::Prismatic;
          if (!joint->limits) throw InputError(where + ": limit: missing lower/upper limits");
          if (!(joint->limits->lower <= joint->limits->upper))
            throw InputError(where + ": limit: lower is above upper");
          var = Variable{joint->name, joint->limits->lower, joint->limits->upper, false, 0.0};
          break;
        case urdf::Joint::CONTINUOUS:
          kind = JointKind::Revolute;
          var = Variable{joint->name, -std::numbers::pi, std::numbers::pi, true, 0.0};
          break;
        default:
          throw InputError(where + ": type: only fixed, revolute, continuous and prismatic joints "
                           "are supported");
      }
      if (joint->mimic) throw InputError(where + ": mimic: mimic joints are not supported");
      Eigen::Vector3d axis(joint->axis.x, joint->axis.y, joint->axis.z);
      if (kind != JointKind::Fixed && axis.norm() < 1e-12)
        throw InputError(where + ": axis: must not be zero");
      if (kind == JointKind::Fixed) axis = Eigen::Vector3d::UnitZ();
      if (var) var->default_value = std::clamp(0.0, var->lower, var->upper);
      const std::int32_t index =
          addLink(p.parent, toIsometry(joint->parent_to_joint_origin_transform), kind,
                  axis.normalized(), p.link->name, joint->name, false, var ? &*var : nullptr);
      link_by_index.push_back(p.link);
      for (auto it = p.link->child_links.rbegin(); it != p.link->child_links.rend(); ++it)
        stack.push_back({*it, index});
    }
  }

  for (std::size_t i = 0; i < link_by_index.size(); ++i) {
    const auto& link = link_by_index[i];
    if (!link) continue;
    for (const auto& collision : link->collision_array) {
      if (!collision || !collision->geometry) continue;
      if (collision->geometry->type != urdf::Geometry::SPHERE)
        throw InputError(file + ": link '" + link->name + "': collision: geometry must be spheres "
                         "(found " + geometryName(collision->geometry->type) +
                         "); privmap checks collisions with spheres");
      const auto& sphere = static_cast<const urdf::Sphere&>(*collision->geometry);
      if (!(sphere.radius > 0.0))
        throw InputError(file + ": link '" + link->name + "': collision: sphere radius must be > 0");
      const auto& pos = collision->origin.position;
      m.spheres_.link.push_back(static_cast<std::int32_t>(i));
      m.spheres_.center.emplace_back(pos.x, pos.y, pos.z);
      m.spheres_.radius.push_back(sphere.radius);
    }
  }

  const std::size_t n = m.link_names_.size();
  m.allowed_matrix_.assign(n, std::vector<bool>(n, false));
  m.floor_contact_.assign(n, false);
  return m;
}

RobotModel RobotModel::load(const std::filesystem::path& description,
                             bool with_allowed_collisions) {
  const yaml::YamlNode root = yaml::YamlNode::loadFile(description);
  root.allowOnly({"name", "urdf", "planar_base", "groups", "named_states", "floor_contact",
                  "allowed_collisions"});
  RobotModel m = fromUrdf(root["urdf"].asPath(), root.get("planar_base", std::string()));
  m.description_path_ = description;
  if (root.has("name")) m.name_ = root["name"].asString();

  auto requireLink = [&m](const yaml::YamlNode& node) {
    const std::int32_t link = m.linkIndex(node.asString());
    if (link < 0) node.fail("unknown link '" + node.asString() + "' (not in " + m.urdf_path_.string() + ")");
    return link;
  };
  auto requireVariable = [&m](const yaml::YamlNode& node, const std::string& name) {
    const std::int32_t var = m.variableIndex(name);
    if (var < 0) node.fail("unknown joint '" + name + "' (not a moving joint of the robot)");
    return var;
  };

  if (const auto groups = root.optional("groups")) {
    for (const auto& [name, node] : groups->entries()) {
      node.allowOnly({"joints", "camera"});
      PlanningGroup g;
      g.name = name;
      for (const auto& joint : node["joints"].items()) {
        const std::int32_t var = requireVariable(joint, joint.asString());
        if (std::find(g.variables.begin(), g.variables.end(), var) != g.variables.end())
          joint.fail("joint '" + joint.asString() + "' is listed twice");
        g.variables.push_back(var);
      }
      if (g.variables.empty()) node["joints"].fail("a group needs at least one joint");
      g.lower.resize(g.dimension());
      g.upper.resize(g.dimension());
      for (std::size_t i = 0; i < g.dimension(); ++i) {
        g.lower[i] = m.variables_[g.variables[i]].lower;
        g.upper[i] = m.variables_[g.variables[i]].upper;
      }
      const yaml::YamlNode camera = node["camera"];
      camera.allowOnly({"link", "axis"});
      g.camera.link = requireLink(camera["link"]);
      const Eigen::Vector3d axis = camera["axis"].asVector3();
      if (axis.norm() < 1e-9) camera["axis"].fail("the viewing axis must not be zero");
      g.camera.axis = axis.normalized();
      g.camera.camera_in_link =
          Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), g.camera.axis).toRotationMatrix();
      m.groups_.emplace(name, std::move(g));
    }
  }

  if (const auto states = root.optional("named_states")) {
    for (const auto& [name, node] : states->entries()) {
      Eigen::VectorXd q = m.defaultConfiguration();
      for (const auto& [joint, value] : node.entries()) {
        const std::int32_t var = requireVariable(value, joint);
        const double v = value.asDouble();
        const Variable& spec = m.variables_[var];
        if (v < spec.lower || v > spec.upper)
          value.fail("value " + std::to_string(v) + " is outside the joint's limits [" +
                     std::to_string(spec.lower) + ", " + std::to_string(spec.upper) + "]");
        q[var] = v;
      }
      m.named_states_.emplace(name, std::move(q));
    }
  }

  if (const auto floor = root.optional("floor_contact"))
    for (const auto& link : floor->items()) m.floor_contact_[requireLink(link)] = true;

  std::vector<AllowedCollision> allowed;
  for (const auto& [a, b] : m.adjacentLinkPairs()) allowed.push_back({a, b, "adjacent"});
  const auto acm = with_allowed_collisions ? root.optional("allowed_collisions") : std::nullopt;
  if (acm) {
    const yaml::YamlNode list = yaml::YamlNode::loadFile(acm->asPath());
    list.allowOnly({"generated_by", "samples", "seed", "pairs"});
    for (const auto& pair : list["pairs"].items()) {
      const auto names = pair.items();
      if (names.size() != 3) pair.fail("expected [link_a, link_b, reason]");
      allowed.push_back({requireLink(names[0]), requireLink(names[1]), names[2].asString()});
    }
  }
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
  for (const auto& a : allowed) allowed_matrix_[a.link_a][a.link_b] = allowed_matrix_[a.link_b][a.link_a] = true;
  allowed_ = std::move(allowed);
}

CameraPose cameraPose(const CameraMount& mount, const Eigen::Isometry3d* link_poses) noexcept {
  const Eigen::Isometry3d& t = link_poses[mount.link];
  const Eigen::Matrix3d r = t.rotation();
  return {t.translation(), Eigen::Quaterniond(r), r * mount.axis, r * mount.camera_in_link};
}

}  // namespace privmap::roadmap
