#include "privmap/scenes/crowd.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>
#include <unordered_map>

#include "privmap/foundation/input_error.hpp"
#include "privmap/foundation/text_format.hpp"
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

/// The people placed so far, bucketed in square cells of side min_spacing: someone too close to
/// a candidate stands in its cell or one of the 8 around it, so a check costs O(1) instead of
/// O(people), and placing a crowd costs what its attempts cost.
class SpacingGrid {
 public:
  explicit SpacingGrid(double spacing) : spacing_(spacing) {}

  void add(const Eigen::Vector2d& p) { cells_[key(cell(p.x()), cell(p.y()))].push_back(p); }

  bool clear(const Eigen::Vector2d& p) const {
    const std::int64_t cx = cell(p.x()), cy = cell(p.y());
    for (std::int64_t dx = -1; dx <= 1; ++dx)
      for (std::int64_t dy = -1; dy <= 1; ++dy) {
        const auto it = cells_.find(key(cx + dx, cy + dy));
        if (it == cells_.end()) continue;
        for (const Eigen::Vector2d& q : it->second)
          if ((p - q).norm() < spacing_) return false;
      }
    return true;
  }

 private:
  std::int64_t cell(double v) const {
    return static_cast<std::int64_t>(std::clamp(std::floor(v / spacing_), -1e15, 1e15));
  }
  // Cells that share a key share a bucket: more points to compare, never a missed one.
  static std::uint64_t key(std::int64_t x, std::int64_t y) {
    return (static_cast<std::uint64_t>(x) << 32) ^ static_cast<std::uint64_t>(y);
  }

  double spacing_;
  std::unordered_map<std::uint64_t, std::vector<Eigen::Vector2d>> cells_;
};

std::string metres(double v) { return numberText(v) + " m"; }

}  // namespace

std::size_t crowdCapacity(const Workspace& region, double min_spacing) {
  const double w = region.x_max - region.x_min, h = region.y_max - region.y_min;
  const double d = min_spacing;
  const double bound = 2.0 * w * h / (std::sqrt(3.0) * d * d) + (w + h) / d + 1.0;
  return static_cast<std::size_t>(std::min(std::floor(bound), 1e15));
}

std::string crowdCapacityProblem(const CrowdSpec& spec) {
  const std::size_t fit = crowdCapacity(spec.region, spec.min_spacing);
  if (spec.count <= fit) return {};
  return "cannot place " + std::to_string(spec.count) + " people at least " +
         metres(spec.min_spacing) + " apart in the " +
         metres(spec.region.x_max - spec.region.x_min) + " x " +
         metres(spec.region.y_max - spec.region.y_min) + " region: at most " + std::to_string(fit) +
         " fit (lower the count, enlarge the region or reduce min_spacing)";
}

std::vector<Human> generateCrowd(const CrowdSpec& spec, const std::vector<Human>& existing,
                                 const std::string& source, std::span<const Obstacle> avoid) {
  if (const std::string problem = crowdCapacityProblem(spec); !problem.empty())
    throw InputError(source + ": " + problem);
  std::mt19937_64 rng(spec.seed);
  SpacingGrid taken(spec.min_spacing);
  for (const Human& h : existing) taken.add(h.pose.translation().head<2>());

  std::vector<Human> crowd;
  // The count is at most what fits, so this bounds the work by the region, not by the count.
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
    bool free = taken.clear(p);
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
    taken.add(p);
  }
  return crowd;
}

}  // namespace privmap::scenes
