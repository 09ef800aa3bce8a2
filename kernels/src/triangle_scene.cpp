#include "privmap/kernels/triangle_scene.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include "embree_handles.hpp"
#include "privmap/kernels/collision_primitives.hpp"
#include "privmap/kernels/embree_device.hpp"

namespace privmap::kernels {

namespace {

// One mesh as Embree reads it, shared with the BVH (not copied by Embree) and read back by the
// point-query callback. xyz carries one float of tail padding: Embree loads vertices with
// 16-byte SSE reads.
struct MeshBuffers {
  std::vector<float> xyz;
  std::vector<std::uint32_t> index;

  Eigen::Vector3d vertex(std::uint32_t v) const noexcept {
    const float* p = xyz.data() + 3 * static_cast<std::size_t>(v);
    return {p[0], p[1], p[2]};
  }
};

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

MeshBuffers copyMesh(const TriangleMesh& mesh, std::size_t mesh_index) {
  const std::size_t vertex_count = mesh.vertices.size();
  if (vertex_count > std::numeric_limits<std::uint32_t>::max() ||
      mesh.triangles.size() > std::numeric_limits<std::uint32_t>::max()) {
    throw std::invalid_argument("TriangleScene: mesh " + std::to_string(mesh_index) +
                                " is too large for 32-bit indices");
  }
  MeshBuffers out;
  out.xyz.reserve(3 * vertex_count + 1);
  for (const Eigen::Vector3f& v : mesh.vertices) {
    out.xyz.insert(out.xyz.end(), {v.x(), v.y(), v.z()});
  }
  out.xyz.push_back(0.0f);

  out.index.reserve(3 * mesh.triangles.size());
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    for (const std::uint32_t v : mesh.triangles[t]) {
      if (v >= vertex_count) {
        throw std::invalid_argument("TriangleScene: mesh " + std::to_string(mesh_index) +
                                    " triangle " + std::to_string(t) + " references vertex " +
                                    std::to_string(v) + " of " + std::to_string(vertex_count));
      }
      out.index.push_back(v);
    }
  }
  return out;
}

// Owns one reference to an Embree object; released on every exit path.
template <typename Handle, void (*Release)(Handle)>
struct Ref {
  Handle h = nullptr;
  explicit Ref(Handle handle) : h(handle) {}
  ~Ref() {
    if (h) Release(h);
  }
  Ref(const Ref&) = delete;
  Ref& operator=(const Ref&) = delete;
  Handle release() noexcept { return std::exchange(h, nullptr); }
};
using SceneRef = Ref<RTCScene, rtcReleaseScene>;
using GeometryRef = Ref<RTCGeometry, rtcReleaseGeometry>;

}  // namespace

struct TriangleScene::Impl {
  std::shared_ptr<const EmbreeDevice> device;  // the scene's device must outlive it
  std::vector<MeshBuffers> meshes;             // read by Embree until the scene is released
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
    impl.meshes.push_back(copyMesh(meshes[m], m));
    impl.triangle_count += meshes[m].triangles.size();
  }

  RTCDevice rtc_device = detail::rtcDeviceOf(*impl.device);
  SceneRef scene(rtcNewScene(rtc_device));
  if (!scene.h) {
    impl.device->throwIfError();
    throw EmbreeError("TriangleScene: rtcNewScene failed");
  }
  // Robust traversal: visibility rays must not slip through shared edges. The scene never
  // changes, so spend build time for a high-quality (spatial split) BVH.
  rtcSetSceneFlags(scene.h, RTC_SCENE_FLAG_ROBUST);
  rtcSetSceneBuildQuality(scene.h, RTC_BUILD_QUALITY_HIGH);

  for (std::size_t m = 0; m < impl.meshes.size(); ++m) {
    const MeshBuffers& mesh = impl.meshes[m];
    GeometryRef geom(rtcNewGeometry(rtc_device, RTC_GEOMETRY_TYPE_TRIANGLE));
    if (!geom.h) {
      impl.device->throwIfError();
      throw EmbreeError("TriangleScene: rtcNewGeometry failed");
    }
    rtcSetGeometryBuildQuality(geom.h, RTC_BUILD_QUALITY_HIGH);
    rtcSetSharedGeometryBuffer(geom.h, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                               mesh.xyz.data(), 0, 3 * sizeof(float), mesh.xyz.size() / 3);
    rtcSetSharedGeometryBuffer(geom.h, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                               mesh.index.data(), 0, 3 * sizeof(std::uint32_t),
                               mesh.index.size() / 3);
    rtcCommitGeometry(geom.h);
    rtcAttachGeometryByID(scene.h, geom.h, static_cast<unsigned>(m));  // geomID == mesh index
  }
  impl.device->throwIfError();
  rtcCommitScene(scene.h);
  impl.device->throwIfError();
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

void* TriangleScene::handle() const noexcept { return impl_->scene; }

}  // namespace privmap::kernels
