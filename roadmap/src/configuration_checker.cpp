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
  for (std::size_t i = 0; i < group.dimension(); ++i)
    group_slot[group.variables[i]] = static_cast<std::int32_t>(i);
  std::vector<std::vector<bool>> above(tree.linkCount(),
                                       std::vector<bool>(group.dimension(), false));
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

Eigen::Vector3d centre(const kernels::WorldSpheres& s, std::uint32_t i) {
  return {s.x[i], s.y[i], s.z[i]};
}

}  // namespace

ConfigurationChecker::ConfigurationChecker(std::shared_ptr<const RobotModel> robot,
                                           PlanningGroup group,
                                           std::shared_ptr<const kernels::CollisionWorld> world,
                                           Eigen::VectorXd fixed)
    : robot_(std::move(robot)),
      group_(std::move(group)),
      world_(std::move(world)),
      fixed_(std::move(fixed)) {
  const auto& spheres = robot_->spheres();
  const auto above = groupVariablesAbove(*robot_, group_);

  // Each link's spheres are contiguous (the loader reads them link by link): find the ranges
  // and the bounding sphere of each.
  struct Range {
    std::int32_t link;
    std::uint32_t begin, end;
  };
  std::vector<Range> ranges;
  for (std::uint32_t i = 0; i < spheres.size(); ++i) {
    if (ranges.empty() || ranges.back().link != spheres.link[i])
      ranges.push_back({spheres.link[i], i, i});
    ranges.back().end = i + 1;
  }
  for (const Range& r : ranges) {
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (std::uint32_t i = r.begin; i < r.end; ++i) c += spheres.center[i];
    c /= static_cast<double>(r.end - r.begin);
    double radius = 0.0;
    for (std::uint32_t i = r.begin; i < r.end; ++i)
      radius = std::max(radius, (spheres.center[i] - c).norm() + spheres.radius[i]);
    link_bounds_.link.push_back(r.link);
    link_bounds_.center.push_back(c);
    link_bounds_.radius.push_back(radius);
  }

  // Links the group does not move are tested against the world once, here.
  Workspace ws = makeWorkspace();
  kernels::forwardKinematics(robot_->tree(), ws.full.data(), ws.link_poses.data());
  kernels::placeSpheres(spheres, ws.link_poses.data(), ws.spheres);
  for (std::uint32_t b = 0; b < ranges.size(); ++b) {
    const Range& r = ranges[b];
    const bool check_floor = !robot_->touchesFloor(r.link);
    if (anyTrue(above[r.link])) {
      moving_links_.push_back({b, r.begin, r.end, check_floor});
      continue;
    }
    for (std::uint32_t i = r.begin; i < r.end && static_contact_.valid(); ++i) {
      const auto hit =
          kernels::firstObstacleHit(*world_, centre(ws.spheres, i), ws.spheres.r[i], check_floor);
      if (hit) static_contact_ = {Contact::Kind::Obstacle, -1, r.link, -1, hit};
    }
  }

  // Self-collision: only link pairs the group moves relative to each other.
  kernels::LaneCollisionLayout layout;
  for (std::uint32_t a = 0; a < ranges.size(); ++a) {
    for (std::uint32_t b = a + 1; b < ranges.size(); ++b) {
      const std::int32_t la = ranges[a].link, lb = ranges[b].link;
      if (robot_->isCollisionAllowed(la, lb) || above[la] == above[lb]) continue;
      const auto begin = static_cast<std::uint32_t>(self_pairs_.size());
      for (std::uint32_t i = ranges[a].begin; i < ranges[a].end; ++i)
        for (std::uint32_t j = ranges[b].begin; j < ranges[b].end; ++j)
          self_pairs_.push_back({i, j});
      link_pairs_.push_back({{a, b}, begin, static_cast<std::uint32_t>(self_pairs_.size())});
    }
  }

  // The lanes test what check() tests: the moving links against the world, the link pairs.
  layout.spheres = spheres;
  layout.bounds = link_bounds_;
  for (const Range& r : ranges)
    layout.ranges.push_back({r.begin, r.end, !robot_->touchesFloor(r.link)});
  for (const MovingLink& l : moving_links_) layout.moving.push_back(l.bound);
  for (const LinkPair& p : link_pairs_)
    layout.range_pairs.push_back({p.bounds.a, p.bounds.b, p.pair_begin, p.pair_end});
  layout.pairs = self_pairs_;
  const std::span<const double> fixed_span(fixed_.data(), static_cast<std::size_t>(fixed_.size()));
  lanes_ = std::make_shared<const kernels::LaneCollision>(
      robot_->tree(), fixed_span, group_.variables, std::move(layout), world_);
  if (group_.camera.link >= 0) {
    camera_lanes_ = std::make_shared<const kernels::LaneKinematics>(
        robot_->tree(), fixed_span, group_.variables,
        std::span<const std::int32_t>(&group_.camera.link, 1));
  } else {
    camera_lanes_ = std::make_shared<const kernels::LaneKinematics>(robot_->tree(), fixed_span,
                                                                    group_.variables);
  }
}

std::size_t ConfigurationChecker::movingSphereCount() const noexcept {
  std::size_t n = 0;
  for (const auto& l : moving_links_) n += l.sphere_end - l.sphere_begin;
  return n;
}

ConfigurationChecker::Workspace ConfigurationChecker::makeWorkspace() const {
  Workspace ws;
  ws.full = fixed_;
  ws.link_poses.resize(robot_->tree().linkCount(), Eigen::Isometry3d::Identity());
  ws.spheres.resize(robot_->spheres().size());
  ws.link_bounds.resize(link_bounds_.size());
  return ws;
}

void ConfigurationChecker::toFull(std::span<const double> q, Eigen::VectorXd& full) const noexcept {
  for (std::size_t i = 0; i < group_.dimension(); ++i) full[group_.variables[i]] = q[i];
}

bool ConfigurationChecker::withinBounds(std::span<const double> q) const noexcept {
  for (std::size_t i = 0; i < group_.dimension(); ++i)
    if (!std::isfinite(q[i]) || q[i] < group_.lower[i] || q[i] > group_.upper[i]) return false;
  return true;
}

ConfigurationChecker::BatchWorkspace ConfigurationChecker::makeBatchWorkspace() const {
  return {lanes_->makeWorkspace(), makeWorkspace(),
          std::vector<double>(group_.dimension() * kernels::kLanes)};
}

bool ConfigurationChecker::gatherLanes(std::span<const double> states, std::size_t count,
                                       BatchWorkspace& ws, std::uint8_t* in_bounds) const noexcept {
  const std::size_t d = group_.dimension();
  std::size_t filler = count;  // a state in bounds, copied into the unused lanes
  for (std::size_t k = 0; k < count; ++k) {
    in_bounds[k] = withinBounds(states.subspan(k * d, d));
    if (in_bounds[k] && filler == count) filler = k;
  }
  if (filler == count) return false;
  for (std::size_t k = 0; k < kernels::kLanes; ++k) {
    const std::size_t from = k < count && in_bounds[k] ? k : filler;
    for (std::size_t i = 0; i < d; ++i) ws.q[i * kernels::kLanes + k] = states[from * d + i];
  }
  return true;
}

void ConfigurationChecker::checkBatch(std::span<const double> states, std::size_t count,
                                      BatchWorkspace& ws, std::uint8_t* valid) const noexcept {
  const std::size_t d = group_.dimension();
  if (kernels::laneIsa() == kernels::LaneIsa::Off) {
    for (std::size_t k = 0; k < count; ++k) valid[k] = isValid(states.subspan(k * d, d), ws.scalar);
    return;
  }
  std::uint8_t in_bounds[kernels::kLanes];
  if (!static_contact_.valid() || !gatherLanes(states, count, ws, in_bounds)) {
    for (std::size_t k = 0; k < count; ++k) valid[k] = 0;
    return;
  }
  kernels::LaneVerdict verdict[kernels::kLanes];
  lanes_->classify(ws.q.data(), ws.lanes, verdict, false);
  for (std::size_t k = 0; k < count; ++k) {
    valid[k] = in_bounds[k] && (verdict[k] == kernels::LaneVerdict::Unsure
                                    ? isValid(states.subspan(k * d, d), ws.scalar)
                                    : verdict[k] == kernels::LaneVerdict::Valid);
  }
}

bool ConfigurationChecker::allValid(std::span<const double> states, std::size_t count,
                                    BatchWorkspace& ws) const noexcept {
  const std::size_t d = group_.dimension();
  if (kernels::laneIsa() == kernels::LaneIsa::Off) {
    for (std::size_t k = 0; k < count; ++k)
      if (!isValid(states.subspan(k * d, d), ws.scalar)) return false;
    return true;
  }
  if (count == 0) return true;
  std::uint8_t in_bounds[kernels::kLanes];
  if (!static_contact_.valid() || !gatherLanes(states, count, ws, in_bounds)) return false;
  for (std::size_t k = 0; k < count; ++k)
    if (!in_bounds[k]) return false;
  kernels::LaneVerdict verdict[kernels::kLanes];
  if (lanes_->classify(ws.q.data(), ws.lanes, verdict, true)) return false;
  for (std::size_t k = 0; k < count; ++k)
    if (verdict[k] == kernels::LaneVerdict::Unsure && !isValid(states.subspan(k * d, d), ws.scalar))
      return false;
  return true;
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
  kernels::placeSpheres(link_bounds_, ws.link_poses.data(), ws.link_bounds);
  kernels::placeSpheres(robot_->spheres(), ws.link_poses.data(), ws.spheres);

  const auto& links = robot_->spheres().link;
  for (const MovingLink& l : moving_links_) {
    if (!kernels::firstObstacleHit(*world_, centre(ws.link_bounds, l.bound),
                                   ws.link_bounds.r[l.bound], l.check_floor))
      continue;
    for (std::uint32_t i = l.sphere_begin; i < l.sphere_end; ++i) {
      const auto hit =
          kernels::firstObstacleHit(*world_, centre(ws.spheres, i), ws.spheres.r[i], l.check_floor);
      if (hit) return {Contact::Kind::Obstacle, -1, links[i], -1, hit};
    }
  }
  for (const LinkPair& p : link_pairs_) {
    if (kernels::firstOverlappingPair(ws.link_bounds, {&p.bounds, 1}) < 0) continue;
    const std::span<const kernels::SpherePair> pairs(self_pairs_.data() + p.pair_begin,
                                                     p.pair_end - p.pair_begin);
    const std::int64_t k = kernels::firstOverlappingPair(ws.spheres, pairs);
    if (k >= 0) return {Contact::Kind::SelfCollision, -1, links[pairs[k].a], links[pairs[k].b], {}};
  }
  return {};
}

std::string describeContact(
    const Contact& contact, const ConfigurationChecker& checker,
    const std::function<std::string(const kernels::ObstacleHit&)>& obstacle_name) {
  const RobotModel& robot = checker.robot();
  const PlanningGroup& group = checker.group();
  std::ostringstream out;
  switch (contact.kind) {
    case Contact::Kind::None:
      return "valid";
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
