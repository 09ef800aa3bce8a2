#include "privmap/kernels/triangle_scene.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include "embree_mesh.hpp"
#include "privmap/kernels/collision_primitives.hpp"
#include "privmap/kernels/embree_device.hpp"

namespace privmap::kernels {

namespace {

using detail::MeshBuffers;

struct SphereQuery {
  const MeshBuffers* meshes;
  Eigen::Vector3d center;
  double radius;
  int hit = -1;
};

bool sphereQueryCallback(RTCPointQueryFunctionArguments* args) noexcept {
  auto& query = *static_cast<SphereQuery*>(args->userPtr);
  // Radius 0 still admits leaves whose bounds contain the point; those must not re-test.
  if (query.hit >= 0) return false;
  const MeshBuffers& mesh = query.meshes[args->geomID];
  const std::uint32_t* tri = mesh.index.data() + 3 * static_cast<std::size_t>(args->primID);
  if (!sphereOverlapsTriangle(query.center, query.radius, mesh.vertex(tri[0]), mesh.vertex(tri[1]),
                              mesh.vertex(tri[2]))) {
    return false;
  }
  query.hit = static_cast<int>(args->geomID);
  args->query->radius = 0.0f;  // culls the rest of the traversal
  return true;                 // tells Embree the radius changed
}

}  // namespace

struct TriangleScene::Impl {
  std::shared_ptr<const EmbreeDevice> device;  // the scene's device must outlive it
  std::vector<detail::MeshBuffers> meshes;     // read by Embree until the scene is released
  std::size_t triangle_count = 0;
  RTCScene scene = nullptr;

  ~Impl() {
    if (scene) rtcReleaseScene(scene);
  }
};

TriangleScene::TriangleScene(std::shared_ptr<const EmbreeDevice> device,
                             std::span<const TriangleMesh> meshes)
    : impl_(std::make_unique<Impl>()) {
  if (!device) throw std::invalid_argument("TriangleScene: null EmbreeDevice");
  if (meshes.size() > std::numeric_limits<int>::max()) {
    throw std::invalid_argument("TriangleScene: too many meshes");
  }
  Impl& impl = *impl_;
  impl.device = std::move(device);

  // Validate and copy everything before Embree sees any of it.
  impl.meshes.reserve(meshes.size());
  for (std::size_t m = 0; m < meshes.size(); ++m) {
    impl.meshes.push_back(detail::copyMesh(meshes[m], m, "TriangleScene"));
    impl.triangle_count += meshes[m].triangles.size();
  }

  detail::SceneRef scene = detail::newStaticScene(*impl.device, "TriangleScene");
  for (std::size_t m = 0; m < impl.meshes.size(); ++m) {  // geomID == mesh index
    detail::attachMesh(*impl.device, scene.h, impl.meshes[m], static_cast<unsigned>(m),
                       "TriangleScene");
  }
  detail::commitScene(*impl.device, scene.h);
  impl.scene = scene.release();
}

TriangleScene::~TriangleScene() = default;

std::size_t TriangleScene::meshCount() const noexcept { return impl_->meshes.size(); }

std::size_t TriangleScene::triangleCount() const noexcept { return impl_->triangle_count; }

int TriangleScene::meshOverlappingSphere(const Eigen::Vector3d& center,
                                         double radius) const noexcept {
  if (!(radius > 0.0) || !center.allFinite()) return -1;
  const double extent = center.cwiseAbs().maxCoeff();
  if (extent > 1e18) return -1;  // Embree rejects query points beyond ~1.8e18

  // Embree culls in float around a float centre. Widen the query so that rounding (centre to
  // float, Embree's box distances) can only add candidates; the callback's double-precision
  // test decides. Relative 1e-6 is ~10x the worst float error here.
  constexpr float kInf = std::numeric_limits<float>::infinity();
  const double reach = radius + 1e-6 * (radius + extent);
  RTCPointQuery query;
  query.x = static_cast<float>(center.x());
  query.y = static_cast<float>(center.y());
  query.z = static_cast<float>(center.z());
  query.time = 0.0f;
  query.radius = reach < std::numeric_limits<float>::max()
                     ? std::nextafter(static_cast<float>(reach), kInf)
                     : kInf;

  RTCPointQueryContext context;
  rtcInitPointQueryContext(&context);
  SphereQuery state{impl_->meshes.data(), center, radius};
  rtcPointQuery(impl_->scene, &query, &context, sphereQueryCallback, &state);
  return state.hit;
}

std::array<double, 6> TriangleScene::meshBounds(std::size_t mesh) const noexcept {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  std::array<double, 6> box{kInf, kInf, kInf, -kInf, -kInf, -kInf};
  const detail::MeshBuffers& m = impl_->meshes[mesh];
  for (const std::uint32_t v : m.index) {
    const Eigen::Vector3d p = m.vertex(v);
    for (int k = 0; k < 3; ++k) {
      box[k] = std::min(box[k], p[k]);
      box[3 + k] = std::max(box[3 + k], p[k]);
    }
  }
  return box;
}

void* TriangleScene::handle() const noexcept { return impl_->scene; }

}  // namespace privmap::kernels
