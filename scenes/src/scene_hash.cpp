#include "privmap/scenes/scene_hash.hpp"

#include <map>
#include <stdexcept>

#include "privmap/foundation/input_error.hpp"

namespace privmap::scenes {

namespace {

/// Hashes each distinct file once (the shipped human is shared by every human of a crowd).
class FileHashes {
 public:
  explicit FileHashes(const Scene& scene) : scene_(scene) {}
  const ContentHash& of(const std::filesystem::path& file, const std::string& field) {
    auto it = cache_.find(file);
    if (it != cache_.end()) return it->second;
    try {
      Hasher h;
      h.fileBytes(file);
      return cache_.emplace(file, h.digest()).first->second;
    } catch (const std::runtime_error& e) {
      throw InputError(scene_.file.string() + ": " + field + ": " + e.what());
    }
  }

 private:
  const Scene& scene_;
  std::map<std::filesystem::path, ContentHash> cache_;
};

void pose(Hasher& h, const Eigen::Isometry3d& p) { h.f64s({p.matrix().data(), 16}); }

/// The solid geometry: what collides with the robot and what hides people from the camera.
void hashGeometry(Hasher& h, const Scene& scene, FileHashes& files) {
  h.u64(scene.floor ? 1 : 0);
  h.u64(scene.obstacles.size());
  for (const Obstacle& o : scene.obstacles) {
    h.u64(static_cast<std::uint64_t>(o.shape));
    pose(h, o.pose);
    h.f64(o.size.x()).f64(o.size.y()).f64(o.size.z()).f64(o.radius).f64(o.length).f64(o.scale);
    if (o.shape == Shape::Mesh) h.hash(files.of(o.mesh, "obstacles." + o.name + ".path"));
  }
  h.u64(scene.humans.size());
  for (const Human& person : scene.humans) {
    h.hash(files.of(person.mesh, "humans." + person.name + ".mesh"));
    pose(h, person.pose);
    h.f64(person.scale);
  }
}

}  // namespace

ContentHash validityHash(const Scene& scene, const std::string& group_name) {
  const roadmap::PlanningGroup group = scene.group(group_name);  // throws for an unknown group
  const roadmap::RobotModel& robot = *scene.robot;
  FileHashes files(scene);
  Hasher h;
  h.string("privmap scene validity v1");

  h.hash(files.of(robot.descriptionPath(), "robot"));
  h.hash(files.of(robot.urdfPath(), "robot (urdf)"));
  // The allowed pairs as the checker uses them (they come from the allowed-collision file,
  // whose bytes are covered this way too).
  h.u64(robot.allowedCollisions().size());
  for (const auto& a : robot.allowedCollisions())
    h.u64(static_cast<std::uint64_t>(a.link_a)).u64(static_cast<std::uint64_t>(a.link_b));

  h.string(group.name);
  h.u64(group.dimension());
  for (std::size_t i = 0; i < group.dimension(); ++i)
    h.u64(static_cast<std::uint64_t>(group.variables[i]));
  h.f64s({group.lower.data(), static_cast<std::size_t>(group.lower.size())});
  h.f64s({group.upper.data(), static_cast<std::size_t>(group.upper.size())});
  h.f64s({scene.fixed_configuration.data(),
          static_cast<std::size_t>(scene.fixed_configuration.size())});
  hashGeometry(h, scene, files);
  return h.digest();
}

ContentHash visibilityHash(const Scene& scene, const kernels::VisibilitySettings& settings,
                           std::span<const SceneCamera> cameras) {
  FileHashes files(scene);
  Hasher h;
  h.string("privmap scene visibility v1");
  const bool rays = settings.model == kernels::VisibilityModel::Rays;
  h.u64(rays ? 1 : 0);
  h.u64(rays ? settings.rays : 0);
  const bool occlusion = rays && settings.occlusion;
  h.u64(occlusion ? 1 : 0);
  h.f64(scene.camera.fov_deg).f64(scene.camera.range);
  h.u64(scene.regions.size());
  for (const PrivacyRegion& r : scene.regions)
    h.f64(r.center.x()).f64(r.center.y()).f64(r.center.z()).f64(r.radius);
  if (occlusion) hashGeometry(h, scene, files);
  // The group's own camera alone hashes as before several cameras, so its labels stay valid.
  const bool own_alone =
      cameras.empty() || (cameras.size() == 1 && cameras[0].name == kGroupCamera);
  if (!own_alone) {
    h.string("cameras");
    h.u64(cameras.size());
    for (const SceneCamera& c : cameras) {
      h.string(c.name).u64(static_cast<std::uint64_t>(c.mount.link));
      h.f64(c.mount.axis.x()).f64(c.mount.axis.y()).f64(c.mount.axis.z());
      h.f64(c.spec.fov_deg).f64(c.spec.range);
    }
  }
  return h.digest();
}

}  // namespace privmap::scenes
