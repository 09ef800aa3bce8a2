#include "privmap/scenes/mesh_loader.hpp"

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/version.h>

#include <assimp/Importer.hpp>
#include <charconv>
#include <map>
#include <mutex>

#include "privmap/foundation/input_error.hpp"

namespace privmap::scenes {

namespace {

void appendNode(const aiScene& scene, const aiNode& node, const aiMatrix4x4& parent,
                kernels::TriangleMesh& out) {
  const aiMatrix4x4 transform = parent * node.mTransformation;
  for (unsigned m = 0; m < node.mNumMeshes; ++m) {
    const aiMesh& mesh = *scene.mMeshes[node.mMeshes[m]];
    const auto base = static_cast<std::uint32_t>(out.vertices.size());
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
      const aiVector3D p = transform * mesh.mVertices[v];
      out.vertices.emplace_back(p.x, p.y, p.z);
    }
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines left by triangulation
      out.triangles.push_back(
          {base + face.mIndices[0], base + face.mIndices[1], base + face.mIndices[2]});
    }
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c)
    appendNode(scene, *node.mChildren[c], transform, out);
}

// Beyond this a vertex is garbage in any unit (a kilometre in millimetres is 1e6), and scaled and
// placed it would leave float range.
constexpr float kMaxCoordinate = 1e7f;

/// Refuses a vertex that is NaN, infinite or absurdly far (assimp reads "nan" and "1e39"),
/// naming the file and the point.
void requireFiniteVertices(const std::filesystem::path& file, const kernels::TriangleMesh& mesh) {
  for (const Eigen::Vector3f& v : mesh.vertices) {
    if (v.allFinite() && v.cwiseAbs().maxCoeff() <= kMaxCoordinate) continue;
    std::string point;
    for (int k = 0; k < 3; ++k) {
      char text[32];
      point.append(k ? ", " : "").append(text, std::to_chars(text, text + 32, v[k]).ptr);
    }
    throw InputError(file.string() + ": vertices: (" + point +
                     ") is not a finite point within 1e7 of the mesh's origin");
  }
}

kernels::TriangleMesh readMesh(const std::filesystem::path& file) {
  Assimp::Importer importer;
  const aiScene* scene =
      importer.ReadFile(file.string(), aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                                           aiProcess_SortByPType | aiProcess_DropNormals);
  if (!scene || !scene->mRootNode || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE))
    throw InputError(file.string() + ": assimp cannot read the mesh: " + importer.GetErrorString());
  kernels::TriangleMesh mesh;
  appendNode(*scene, *scene->mRootNode, aiMatrix4x4(), mesh);
  if (mesh.triangles.empty()) throw InputError(file.string() + ": the mesh has no triangles");
  requireFiniteVertices(file, mesh);
  return mesh;
}

}  // namespace

const kernels::TriangleMesh& loadMeshCached(const std::filesystem::path& file) {
  static std::mutex mutex;
  static std::map<std::filesystem::path, kernels::TriangleMesh> cache;
  const std::lock_guard lock(mutex);
  const auto key = std::filesystem::weakly_canonical(file);
  auto it = cache.find(key);
  if (it == cache.end()) it = cache.emplace(key, readMesh(file)).first;
  return it->second;
}

kernels::TriangleMesh transformed(const kernels::TriangleMesh& mesh, double scale,
                                  const Eigen::Isometry3d& pose) {
  kernels::TriangleMesh out;
  out.triangles = mesh.triangles;
  out.vertices.reserve(mesh.vertices.size());
  for (const auto& v : mesh.vertices)
    out.vertices.push_back((pose * (scale * v.cast<double>())).cast<float>());
  return out;
}

kernels::TriangleMesh loadMesh(const std::filesystem::path& file, double scale,
                               const Eigen::Isometry3d& pose) {
  return transformed(loadMeshCached(file), scale, pose);
}

std::string assimpVersion() {
  return std::to_string(aiGetVersionMajor()) + "." + std::to_string(aiGetVersionMinor()) + "." +
         std::to_string(aiGetVersionPatch());
}

}  // namespace privmap::scenes
