#include "privmap/view/view_scene.hpp"

#include "privmap/scenes/mesh_loader.hpp"
#include "tessellation.hpp"

namespace privmap::view {

namespace {

constexpr Colour kObstacleColour{0.62f, 0.64f, 0.68f};
constexpr Colour kFreeRegionColour{0.55f, 0.55f, 0.55f};

kernels::TriangleMesh obstacleMesh(const scenes::Obstacle& o) {
  switch (o.shape) {
    case scenes::Shape::Box:
      return detail::boxMesh(o.size, o.pose);
    case scenes::Shape::Sphere:
      return detail::sphereMesh(o.pose.translation(), o.radius);
    case scenes::Shape::Cylinder:
      return detail::cylinderMesh(o.radius, o.length, o.pose);
    case scenes::Shape::Mesh:
      break;
  }
  return scenes::loadMesh(o.mesh, o.scale, o.pose);
}

void extend(Eigen::AlignedBox3d& box, const kernels::TriangleMesh& mesh) {
  for (const Eigen::Vector3f& v : mesh.vertices) box.extend(v.cast<double>());
}

}  // namespace

Colour personColour(std::size_t person) noexcept {
  // Distinct from the pink cone, the grey obstacles and each other.
  static constexpr Colour kPalette[] = {
      {0.12f, 0.47f, 0.71f}, {1.00f, 0.50f, 0.05f}, {0.17f, 0.63f, 0.17f}, {0.58f, 0.40f, 0.74f},
      {0.55f, 0.34f, 0.29f}, {0.09f, 0.75f, 0.81f}, {0.74f, 0.74f, 0.13f}, {0.84f, 0.15f, 0.16f}};
  return kPalette[person % std::size(kPalette)];
}

std::vector<Eigen::Isometry3d> linkPoses(const roadmap::ConfigurationChecker& checker,
                                         std::span<const double> q) {
  Eigen::VectorXd full = checker.fixedConfiguration();
  checker.toFull(q, full);
  const kernels::KinematicTree& tree = checker.robot().tree();
  std::vector<Eigen::Isometry3d> poses(tree.linkCount());
  kernels::forwardKinematics(tree, full.data(), poses.data());
  return poses;
}

ViewScene viewScene(const scenes::LoadedScene& loaded, const std::string& group) {
  const scenes::Scene& scene = loaded.scene;
  const roadmap::ConfigurationChecker checker = loaded.checker(group);
  const roadmap::RobotModel& robot = checker.robot();
  ViewScene v;
  v.name = scene.file.stem().string();
  v.group = group;
  for (const std::int32_t var : checker.group().variables)
    v.joints.push_back(robot.variables()[var].name);
  v.floor = scene.floor;
  for (const scenes::Obstacle& o : scene.obstacles)
    v.meshes.push_back({o.name, ViewMesh::Kind::Obstacle, -1, kObstacleColour, obstacleMesh(o)});
  for (std::size_t h = 0; h < scene.humans.size(); ++h) {
    const scenes::Human& person = scene.humans[h];
    v.meshes.push_back({person.name, ViewMesh::Kind::Human, static_cast<std::int32_t>(h),
                        personColour(h), scenes::loadMesh(person.mesh, person.scale, person.pose)});
  }
  for (const scenes::PrivacyRegion& r : scene.regions)
    v.regions.push_back(
        {r.name, r.center, r.radius, r.human,
         r.human >= 0 ? personColour(static_cast<std::size_t>(r.human)) : kFreeRegionColour});
  const kernels::KinematicTree& tree = robot.tree();
  for (std::size_t l = 0; l < tree.linkCount(); ++l)
    v.links.push_back({robot.linkNames()[l], tree.parent[l]});
  const kernels::LinkSpheres& spheres = robot.spheres();
  for (std::size_t s = 0; s < spheres.size(); ++s)
    v.spheres.push_back({spheres.link[s], spheres.center[s], spheres.radius[s]});
  const roadmap::CameraMount& mount = checker.group().camera;
  v.camera = {mount.link, mount.camera_in_link, scene.camera.halfAngle(), scene.camera.range};

  v.rest_poses.resize(tree.linkCount());
  kernels::forwardKinematics(tree, checker.fixedConfiguration().data(), v.rest_poses.data());
  for (const ViewMesh& m : v.meshes) extend(v.bounds, m.mesh);
  for (const ViewRegion& r : v.regions) {
    v.bounds.extend(r.center - Eigen::Vector3d::Constant(r.radius));
    v.bounds.extend(r.center + Eigen::Vector3d::Constant(r.radius));
  }
  for (const ViewSphere& s : v.spheres) {
    const Eigen::Vector3d c = v.rest_poses[s.link] * s.center;
    v.bounds.extend(c - Eigen::Vector3d::Constant(s.radius));
    v.bounds.extend(c + Eigen::Vector3d::Constant(s.radius));
  }
  return v;
}

}  // namespace privmap::view
