#include "privmap/scenes/world_builder.hpp"

#include "privmap/scenes/mesh_loader.hpp"

namespace privmap::scenes {

SceneWorld buildWorld(const Scene& scene, std::shared_ptr<const kernels::EmbreeDevice> device) {
  auto world = std::make_shared<kernels::CollisionWorld>();
  SceneWorld out;
  if (scene.floor) world->floor_height = 0.0;

  std::vector<kernels::TriangleMesh> meshes;
  for (const Obstacle& o : scene.obstacles) {
    switch (o.shape) {
      case Shape::Box:
        world->boxes.push_back(kernels::makeBox(o.pose, o.size));
        out.box_names.push_back("obstacle '" + o.name + "'");
        break;
      case Shape::Sphere:
        world->balls.push_back({o.pose.translation(), o.radius});
        out.ball_names.push_back("obstacle '" + o.name + "'");
        break;
      case Shape::Cylinder:
        world->cylinders.push_back(kernels::makeCylinder(o.pose, o.radius, o.length));
        out.cylinder_names.push_back("obstacle '" + o.name + "'");
        break;
      case Shape::Mesh:
        meshes.push_back(loadMesh(o.mesh, o.scale, o.pose));
        out.mesh_names.push_back("obstacle '" + o.name + "'");
        break;
    }
  }
  for (const Human& h : scene.humans) {
    meshes.push_back(loadMesh(h.mesh, h.scale, h.pose));
    out.mesh_names.push_back("human '" + h.name + "'");
  }
  for (const auto& m : meshes) out.triangle_count += m.triangles.size();
  if (!meshes.empty()) world->meshes = std::make_shared<const kernels::TriangleScene>(device, meshes);
  out.world = std::move(world);
  return out;
}

std::string SceneWorld::describe(const kernels::ObstacleHit& hit) const {
  switch (hit.kind) {
    case kernels::ObstacleKind::Box: return box_names.at(hit.index);
    case kernels::ObstacleKind::Ball: return ball_names.at(hit.index);
    case kernels::ObstacleKind::Cylinder: return cylinder_names.at(hit.index);
    case kernels::ObstacleKind::Mesh: return mesh_names.at(hit.index);
    case kernels::ObstacleKind::Floor: return "the floor";
    case kernels::ObstacleKind::None: break;
  }
  return "nothing";
}

}  // namespace privmap::scenes
