#pragma once
// Internal to kernels/: what every Embree scene of privmap does the same way — owning
// references, the robust high-quality scene set-up, and triangle meshes copied into the
// buffers Embree shares with us.

#include <cstdint>
#include <utility>
#include <vector>

#include "embree_handles.hpp"
#include "privmap/kernels/triangle_scene.hpp"

namespace privmap::kernels::detail {

/// Owns one reference to an Embree object; released on every exit path.
template <typename Handle, void (*Release)(Handle)>
struct Ref {
  Handle h = nullptr;
  explicit Ref(Handle handle) : h(handle) {}
  ~Ref() {
    if (h) Release(h);
  }
  Ref(Ref&& other) noexcept : h(other.release()) {}
  Ref(const Ref&) = delete;
  Ref& operator=(const Ref&) = delete;
  Handle release() noexcept { return std::exchange(h, nullptr); }
};
using SceneRef = Ref<RTCScene, rtcReleaseScene>;
using GeometryRef = Ref<RTCGeometry, rtcReleaseGeometry>;

/// One mesh as Embree reads it, shared with the BVH (not copied by Embree). xyz carries one
/// float of tail padding: Embree loads vertices with 16-byte SSE reads.
struct MeshBuffers {
  std::vector<float> xyz;
  std::vector<std::uint32_t> index;

  std::size_t triangleCount() const noexcept { return index.size() / 3; }
  Eigen::Vector3d vertex(std::uint32_t v) const noexcept {
    const float* p = xyz.data() + 3 * static_cast<std::size_t>(v);
    return {p[0], p[1], p[2]};
  }
};

/// Validates and copies a mesh. Throws std::invalid_argument ("<owner>: mesh i ...") for an
/// out-of-range vertex index or a mesh too large for 32-bit indices.
MeshBuffers copyMesh(const TriangleMesh& mesh, std::size_t mesh_index, const char* owner);

/// A new scene, robust (rays must not slip through shared edges) and built for quality (the
/// scene never changes). Throws EmbreeError naming `owner`.
SceneRef newStaticScene(const EmbreeDevice& device, const char* owner);

/// A committed geometry of `type`, created on the device. Throws EmbreeError naming `owner`.
GeometryRef newGeometry(const EmbreeDevice& device, RTCGeometryType type, const char* owner);

/// Attaches the mesh to the scene with geometry id `geom_id`; the buffers must outlive the scene.
void attachMesh(const EmbreeDevice& device, RTCScene scene, const MeshBuffers& mesh,
                unsigned geom_id, const char* owner);

/// Commits the scene and raises any error the device recorded while building it.
void commitScene(const EmbreeDevice& device, RTCScene scene);

}  // namespace privmap::kernels::detail
