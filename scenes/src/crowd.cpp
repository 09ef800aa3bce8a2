#include "privmap/scenes/crowd.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <random>

#include "privmap/foundation/input_error.hpp"
#include "privmap/scenes/mesh_loader.hpp"

namespace privmap::scenes {

namespace {

/// Uniform in [a, b) from the raw 64-bit engine: std:: distributions differ between
/// standard libraries, this does not, so a seed means the same crowd everywhere.
double uniform(std::mt19937_64& rng, double a, double b) {
  return a + (b - a) * static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

/// Horizontal distance from p to the obstacle's footprint (0 inside it).
double footprintDistance(const Obstacle& o, const Eigen::Vector2d& p) {
  const Eigen::Vector3d local =
      o.pose.inverse() * Eigen::Vector3d(p.x(), p.y(), o.pose.translation().z());
  switch (o.shape) {
    case Shape::Box: {
      const Eigen::Vector2d outside =
          (local.head<2>().cwiseAbs() - 0.5 * o.size.head<2>()).cwiseMax(0.0);
      return outside.norm();
    }
    case Shape::Sphere:
    case Shape::Cylinder:
      return std::max(0.0, (p - o.pose.translation().head<2>()).norm() - o.radius);
    case Shape::Mesh: {
      Eigen::AlignedBox2d box;
      for (const Eigen::Vector3f& v : loadMeshCached(o.mesh).vertices)
        box.extend((o.pose * (o.scale * v.cast<double>())).head<2>());
      return std::sqrt(box.squaredExteriorDistance(p));
    }
  }
  return 0.0;
}

}  // namespace

std::vector<Human> generateCrowd(const CrowdSpec& spec, const std::vector<Human>& existing,
                                 const std::string& source, std::span<const Obstacle> avoid) {
  std::mt19937_64 rng(spec.seed);
  std::vector<Eigen::Vector2d> taken;
  for (const Human& h : existing) taken.emplace_back(h.pose.translation().head<2>());

  std::vector<Human> crowd;
  const std::size_t max_attempts = 1000 * spec.count + 1000;
  std::size_t attempts = 0;
  while (crowd.size() < spec.count) {
    if (++attempts > max_attempts)
      throw InputError(source + ": cannot place " + std::to_string(spec.count) +
                       " people at least " + std::to_string(spec.min_spacing) +
                       " m apart in the region (placed " + std::to_string(crowd.size()) + ")");
    const Eigen::Vector2d p(uniform(rng, spec.region.x_min, spec.region.x_max),
                            uniform(rng, spec.region.y_min, spec.region.y_max));
    // Draw yaw and height for every candidate, so a rejection never shifts later draws' roles.
    double yaw = uniform(rng, -std::numbers::pi, std::numbers::pi);
    const double height = uniform(rng, spec.height_min, spec.height_max);
    bool free = true;
    for (const auto& q : taken) free = free && (p - q).norm() >= spec.min_spacing;
    for (const Obstacle& o : avoid) free = free && footprintDistance(o, p) >= kPersonRadius;
    if (!free) continue;
    if (spec.face_point) {
      const Eigen::Vector2d d = *spec.face_point - p;
      if (d.norm() > 1e-9) yaw = std::atan2(d.y(), d.x());
    }
    Human h;
    h.name = "crowd_" + std::to_string(crowd.size());
    h.mesh = spec.mesh;
    h.pose =
        Eigen::Translation3d(p.x(), p.y(), 0.0) * Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ());
    h.scale = height / kShippedHumanHeight;
    h.head_local = shippedHumanHead();
    h.privacy_radius = spec.privacy_radius;
    crowd.push_back(std::move(h));
    taken.push_back(p);
  }
  return crowd;
}

}  // namespace privmap::scenes
