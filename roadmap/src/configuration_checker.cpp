#include "privmap/roadmap/configuration_checker.hpp"

#include <cmath>
#include <sstream>

#include "privmap/kernels/kinematic_tree.hpp"

namespace privmap::roadmap {

namespace {

/// For every link, which group variables lie on its path to the root.
std::vector<std::vector<bool>> groupVariablesAbove(const RobotModel& robot,
                                                   const PlanningGroup& group) {
  const auto& tree = robot.tree();
  std::vector<std::int32_t> group_slot(robot.variableCount(), -1);
  for (std::size_t i = 0; i < group.dimension(); ++i) group_slot[group.variables[i]] = static_cast<std::int32_t>(i);
  std::vector<std::vector<bool>> above(tree.linkCount(), std::vector<bool>(group.dimension(), false));
  for (std::size_t link = 0; link < tree.linkCount(); ++link) {
    if (tree.parent[link] >= 0) above[link] = above[tree.parent[link]];
    const std::int32_t var = tree.variable[link];
    if (var >= 0 && group_slot[var] >= 0) above[link][group_slot[var]] = true;
  }
  return above;
}

bool anyTrue(const std::vector<bool>& v) {
  for (bool b : v)
    if (b) return true;
  return false;
}

}  // namespace

ConfigurationChecker::ConfigurationChecker(std::shared_ptr<const RobotModel> robot,
                                           PlanningGroup group,
                                           std::shared_ptr<const kernels::CollisionWorld> world,
                                           Eigen::VectorXd fixed)
    : robot_(std::move(robot)), group_(std::move(group)), world_(std::move(world)),
      fixed_(std::move(fixed)) {
  const auto& spheres = robot_->spheres();
  const auto above = groupVariablesAbove(*robot_, group_);

  // Evaluate everything the group cannot change once, at the fixed configuration.
  Workspace ws = makeWorkspace();
  ws.full = fixed_;
  kernels::forwardKinematics(robot_->tree(), ws.full.data(), ws.link_poses.data());
  kernels::placeSpheres(spheres, ws.link_poses.data(), ws.spheres);

  for (std::uint32_t i = 0; i < spheres.size(); ++i) {
    const std::int32_t link = spheres.link[i];
    if (anyTrue(above[link])) {
      moving_spheres_.push_back(i);
    } else if (static_contact_.valid()) {
      const auto hit = kernels::firstObstacleHit(
          *world_, {ws.spheres.x[i], ws.spheres.y[i], ws.spheres.z[i]}, ws.spheres.r[i],
          !robot_->touchesFloor(link));
      if (hit) static_contact_ = {Contact::Kind::Obstacle, -1, link, -1, hit};
    }
  }

  std::vector<kernels::SpherePair> static_pairs;
  for (std::uint32_t i = 0; i < spheres.size(); ++i) {
    for (std::uint32_t j = i + 1; j < spheres.size(); ++j) {
      const std::int32_t a = spheres.link[i], b = spheres.link[j];
      if (robot_->isCollisionAllowed(a, b)) continue;
      bool relative_motion = false;
      for (std::size_t k = 0; k < group_.dimension() && !relative_motion; ++k)
        relative_motion = above[a][k] != above[b][k];
      (relative_motion ? self_pairs_ : static_pairs).push_back({i, j});
    }
  }
  if (static_contact_.valid()) {
    const std::int64_t hit = kernels::firstOverlappingPair(ws.spheres, static_pairs);
    if (hit >= 0)
      static_contact_ = {Contact::Kind::SelfCollision, -1, spheres.link[static_pairs[hit].a],
                         spheres.link[static_pairs[hit].b], {}};
  }
}

ConfigurationChecker::Workspace ConfigurationChecker::makeWorkspace() const {
  Workspace ws;
  ws.full = fixed_;
  ws.link_poses.resize(robot_->tree().linkCount(), Eigen::Isometry3d::Identity());
  ws.spheres.resize(robot_->spheres().size());
  return ws;
}

void ConfigurationChecker::toFull(std::span<const double> q, Eigen::VectorXd& full) const noexcept {
  for (std::size_t i = 0; i < group_.dimension(); ++i) full[group_.variables[i]] = q[i];
}

Contact ConfigurationChecker::check(std::span<const double> q, Workspace& ws) const noexcept {
  for (std::size_t i = 0; i < group_.dimension(); ++i) {
    if (!std::isfinite(q[i])) return {Contact::Kind::NotFinite, static_cast<std::int32_t>(i)};
    if (q[i] < group_.lower[i] || q[i] > group_.upper[i])
      return {Contact::Kind::OutOfBounds, static_cast<std::int32_t>(i)};
  }
  if (!static_contact_.valid()) return static_contact_;

  toFull(q, ws.full);
  kernels::forwardKinematics(robot_->tree(), ws.full.data(), ws.link_poses.data());
  kernels::placeSpheres(robot_->spheres(), ws.link_poses.data(), ws.spheres);

  const auto& links = robot_->spheres().link;
  for (const std::uint32_t i : moving_spheres_) {
    const auto hit = kernels::firstObstacleHit(
        *world_, {ws.spheres.x[i], ws.spheres.y[i], ws.spheres.z[i]}, ws.spheres.r[i],
        !robot_->touchesFloor(links[i]));
    if (hit) return {Contact::Kind::Obstacle, -1, links[i], -1, hit};
  }
  const std::int64_t pair = kernels::firstOverlappingPair(ws.spheres, self_pairs_);
  if (pair >= 0)
    return {Contact::Kind::SelfCollision, -1, links[self_pairs_[pair].a],
            links[self_pairs_[pair].b], {}};
  return {};
}

std::string describeContact(const Contact& contact, const ConfigurationChecker& checker,
                            const std::function<std::string(const kernels::ObstacleHit&)>& obstacle_name) {
  const RobotModel& robot = checker.robot();
  const PlanningGroup& group = checker.group();
  std::ostringstream out;
  switch (contact.kind) {
    case Contact::Kind::None: return "valid";
    case Contact::Kind::NotFinite:
      out << "joint '" << robot.variables()[group.variables[contact.variable]].name
          << "' is not a finite number";
      break;
    case Contact::Kind::OutOfBounds:
      out << "joint '" << robot.variables()[group.variables[contact.variable]].name
          << "' is outside its bounds [" << group.lower[contact.variable] << ", "
          << group.upper[contact.variable] << "]";
      break;
    case Contact::Kind::SelfCollision:
      out << "self-collision between '" << robot.linkNames()[contact.link_a] << "' and '"
          << robot.linkNames()[contact.link_b] << "'";
      break;
    case Contact::Kind::Obstacle: {
      std::string name = obstacle_name ? obstacle_name(contact.obstacle) : std::string();
      if (name.empty()) name = "obstacle #" + std::to_string(contact.obstacle.index);
      out << "link '" << robot.linkNames()[contact.link_a] << "' penetrates " << name;
      break;
    }
  }
  return out.str();
}

}  // namespace privmap::roadmap
