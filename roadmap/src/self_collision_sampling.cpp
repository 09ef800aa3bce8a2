#include "privmap/roadmap/self_collision_sampling.hpp"

#include <algorithm>
#include <cmath>
#include <random>

#include "privmap/kernels/kinematic_tree.hpp"

namespace privmap::roadmap {

namespace {

/// Two different, non-adjacent links with spheres, and how often they collided.
struct LinkPair {
  std::int32_t a, b;
  std::vector<kernels::SpherePair> spheres;  ///< every sphere of a against every sphere of b
  std::size_t collisions = 0;
};

/// The candidate pairs, ordered by their first sphere pair (the order of the robot's spheres).
std::vector<LinkPair> candidatePairs(const RobotModel& robot) {
  const std::size_t links = robot.linkNames().size();
  const auto& spheres = robot.spheres();
  std::vector<std::vector<bool>> adjacent(links, std::vector<bool>(links, false));
  for (const auto& [a, b] : robot.adjacentLinkPairs()) adjacent[a][b] = adjacent[b][a] = true;

  std::vector<LinkPair> pairs;
  std::vector<std::vector<std::int64_t>> slot(links, std::vector<std::int64_t>(links, -1));
  for (std::uint32_t i = 0; i < spheres.size(); ++i) {
    for (std::uint32_t j = i + 1; j < spheres.size(); ++j) {
      std::int32_t a = spheres.link[i], b = spheres.link[j];
      if (a == b || adjacent[a][b]) continue;
      if (a > b) std::swap(a, b);
      if (slot[a][b] < 0) {
        slot[a][b] = static_cast<std::int64_t>(pairs.size());
        pairs.push_back({a, b, {}, 0});
      }
      pairs[slot[a][b]].spheres.push_back({i, j});
    }
  }
  return pairs;
}

/// Only variables some planning group moves are drawn; the rest (grippers, bellows, wheels)
/// stay at their defaults, so pairs they keep overlapping come out as "always".
std::vector<bool> sampledVariables(const RobotModel& robot) {
  std::vector<bool> sampled(robot.variableCount(), robot.groups().empty());
  for (const auto& [name, g] : robot.groups())
    for (const std::int32_t v : g.variables) sampled[v] = true;
  return sampled;
}

/// The allowed list: adjacent pairs, then each candidate by its collision count (never, always)
/// or its overlap in the default configuration, sorted by link pair.
std::vector<AllowedCollision> classifyPairs(const RobotModel& robot,
                                            const std::vector<LinkPair>& pairs,
                                            const std::vector<bool>& in_default,
                                            const SelfCollisionSampling& settings) {
  std::vector<AllowedCollision> out;
  for (const auto& [a, b] : robot.adjacentLinkPairs())
    out.push_back({std::min(a, b), std::max(a, b), "adjacent"});
  const double always = settings.always_fraction * static_cast<double>(settings.samples);
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const LinkPair& p = pairs[k];
    if (p.collisions == 0)
      out.push_back({p.a, p.b, "never"});
    else if (static_cast<double>(p.collisions) >= always)
      out.push_back({p.a, p.b, "always"});
    else if (in_default[k])
      out.push_back({p.a, p.b, "default"});
  }
  std::sort(out.begin(), out.end(), [](const AllowedCollision& x, const AllowedCollision& y) {
    return std::tie(x.link_a, x.link_b) < std::tie(y.link_a, y.link_b);
  });
  return out;
}

}  // namespace

SettingCheck checkSampleCount(double samples) {
  return checkSize(samples, {10000, 1e8, 1e8, "samples"}, false);
}

std::vector<AllowedCollision> sampleAllowedCollisions(const RobotModel& robot,
                                                      const SelfCollisionSampling& settings) {
  require(checkSampleCount(static_cast<double>(settings.samples)), "samples", {});
  const auto& spheres = robot.spheres();
  std::vector<LinkPair> pairs = candidatePairs(robot);
  const std::vector<bool> sampled = sampledVariables(robot);

  std::vector<Eigen::Isometry3d> poses(robot.tree().linkCount());
  kernels::WorldSpheres world;
  world.resize(spheres.size());

  // Pairs overlapping in the default configuration (as MoveIt's "Default" reason): parts like
  // the bellows, modelled rigid, that touch their neighbours on the real robot too.
  Eigen::VectorXd q = robot.defaultConfiguration();
  kernels::forwardKinematics(robot.tree(), q.data(), poses.data());
  kernels::placeSpheres(spheres, poses.data(), world);
  std::vector<bool> in_default(pairs.size(), false);
  for (std::size_t k = 0; k < pairs.size(); ++k)
    in_default[k] = kernels::firstOverlappingPair(world, pairs[k].spheres) >= 0;

  std::mt19937_64 rng(settings.seed);
  for (std::size_t s = 0; s < settings.samples; ++s) {
    for (std::size_t v = 0; v < robot.variableCount(); ++v) {
      const Variable& var = robot.variables()[v];
      if (!sampled[v] || !std::isfinite(var.lower) || !std::isfinite(var.upper)) continue;
      const double u = static_cast<double>(rng() >> 11) * 0x1.0p-53;
      q[v] = var.lower + u * (var.upper - var.lower);
    }
    kernels::forwardKinematics(robot.tree(), q.data(), poses.data());
    kernels::placeSpheres(spheres, poses.data(), world);
    for (auto& p : pairs)
      if (kernels::firstOverlappingPair(world, p.spheres) >= 0) ++p.collisions;
  }
  return classifyPairs(robot, pairs, in_default, settings);
}

}  // namespace privmap::roadmap
