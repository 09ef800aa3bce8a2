#include "embree_mesh.hpp"

#include <limits>
#include <stdexcept>
#include <string>

namespace privmap::kernels::detail {

MeshBuffers copyMesh(const TriangleMesh& mesh, std::size_t mesh_index, const char* owner) {
  const std::size_t vertex_count = mesh.vertices.size();
  if (vertex_count > std::numeric_limits<std::uint32_t>::max() ||
      mesh.triangles.size() > std::numeric_limits<std::uint32_t>::max()) {
    throw std::invalid_argument(std::string(owner) + ": mesh " + std::to_string(mesh_index) +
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
        throw std::invalid_argument(std::string(owner) + ": mesh " + std::to_string(mesh_index) +
                                    " triangle " + std::to_string(t) + " references vertex " +
                                    std::to_string(v) + " of " + std::to_string(vertex_count));
      }
      out.index.push_back(v);
    }
  }
  return out;
}

SceneRef newStaticScene(const EmbreeDevice& device, const char* owner) {
  SceneRef scene(rtcNewScene(rtcDeviceOf(device)));
  if (!scene.h) {
    device.throwIfError();
    throw EmbreeError(std::string(owner) + ": rtcNewScene failed");
  }
  rtcSetSceneFlags(scene.h, RTC_SCENE_FLAG_ROBUST);
  rtcSetSceneBuildQuality(scene.h, RTC_BUILD_QUALITY_HIGH);
  return scene;
}

GeometryRef newGeometry(const EmbreeDevice& device, RTCGeometryType type, const char* owner) {
  GeometryRef geom(rtcNewGeometry(rtcDeviceOf(device), type));
  if (!geom.h) {
    device.throwIfError();
    throw EmbreeError(std::string(owner) + ": rtcNewGeometry failed");
  }
  rtcSetGeometryBuildQuality(geom.h, RTC_BUILD_QUALITY_HIGH);
  return geom;
}

void attachMesh(const EmbreeDevice& device, RTCScene scene, const MeshBuffers& mesh,
                unsigned geom_id, const char* owner) {
  GeometryRef geom = newGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE, owner);
  rtcSetSharedGeometryBuffer(geom.h, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, mesh.xyz.data(),
                             0, 3 * sizeof(float), mesh.xyz.size() / 3);
  rtcSetSharedGeometryBuffer(geom.h, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, mesh.index.data(),
                             0, 3 * sizeof(std::uint32_t), mesh.triangleCount());
  rtcCommitGeometry(geom.h);
  rtcAttachGeometryByID(scene, geom.h, geom_id);
}

void commitScene(const EmbreeDevice& device, RTCScene scene) {
  device.throwIfError();
  rtcCommitScene(scene);
  device.throwIfError();
}

}  // namespace privmap::kernels::detail
