#include "privmap/scenes/world_builder.hpp"

#include "privmap/scenes/mesh_loader.hpp"

namespace privmap::scenes {

SceneGeometry sceneGeometry(const Scene& scene) {
  SceneGeometry g;
  for (const Obstacle& o : scene.obstacles) {
    const std::string name = "obstacle '" + o.name + "'";
    switch (o.shape) {
      case Shape::Box:
        g.boxes.push_back(kernels::makeBox(o.pose, o.size));
        g.box_names.push_back(name);
        break;
      case Shape::Sphere:
        g.balls.push_back({o.pose.translation(), o.radius});
        g.ball_names.push_back(name);
        break;
      case Shape::Cylinder:
        g.cylinders.push_back(kernels::makeCylinder(o.pose, o.radius, o.length));
        g.cylinder_names.push_back(name);
        break;
      case Shape::Mesh:
        g.meshes.push_back(loadMesh(o.mesh, o.scale, o.pose));
        g.mesh_names.push_back(name);
        break;
    }
  }
  for (const Human& h : scene.humans) {
    g.meshes.push_back(loadMesh(h.mesh, h.scale, h.pose));
    g.mesh_names.push_back("human '" + h.name + "'");
  }
  return g;
}

SceneWorld buildWorld(const Scene& scene, std::shared_ptr<const kernels::EmbreeDevice> device) {
  SceneGeometry g = sceneGeometry(scene);
  auto world = std::make_shared<kernels::CollisionWorld>();
  if (scene.floor) world->floor_height = 0.0;
  world->boxes = std::move(g.boxes);
  world->balls = std::move(g.balls);
  world->cylinders = std::move(g.cylinders);
  SceneWorld out;
  for (const auto& m : g.meshes) out.triangle_count += m.triangles.size();
  if (!g.meshes.empty())
    world->meshes = std::make_shared<const kernels::TriangleScene>(device, g.meshes);
  out.world = std::move(world);
  out.box_names = std::move(g.box_names);
  out.ball_names = std::move(g.ball_names);
  out.cylinder_names = std::move(g.cylinder_names);
  out.mesh_names = std::move(g.mesh_names);
  return out;
}

std::string SceneWorld::describe(const kernels::ObstacleHit& hit) const {
  switch (hit.kind) {
    case kernels::ObstacleKind::Box:
      return box_names.at(hit.index);
    case kernels::ObstacleKind::Ball:
      return ball_names.at(hit.index);
    case kernels::ObstacleKind::Cylinder:
      return cylinder_names.at(hit.index);
    case kernels::ObstacleKind::Mesh:
      return mesh_names.at(hit.index);
    case kernels::ObstacleKind::Floor:
      return "the floor";
    case kernels::ObstacleKind::None:
      break;
  }
  return "nothing";
}

}  // namespace privmap::scenes
