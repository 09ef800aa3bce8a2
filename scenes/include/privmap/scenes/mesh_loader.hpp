#pragma once
// Triangle meshes of any format assimp reads, flattened into one world-space mesh.

#include <Eigen/Geometry>
#include <filesystem>
#include <string>

#include "privmap/kernels/triangle_scene.hpp"

namespace privmap::scenes {

/// Loads every mesh of the file (node transforms applied), scales it uniformly, then places it
/// by `pose`. Throws InputError naming the file when assimp cannot read it or it has no triangles.
kernels::TriangleMesh loadMesh(const std::filesystem::path& file, double scale,
                               const Eigen::Isometry3d& pose);

/// The mesh in its own frame, cached by path: loading a crowd reads the human file once.
const kernels::TriangleMesh& loadMeshCached(const std::filesystem::path& file);

/// Applies scale then pose to every vertex.
kernels::TriangleMesh transformed(const kernels::TriangleMesh& mesh, double scale,
                                  const Eigen::Isometry3d& pose);

/// The assimp library's version, "major.minor.patch" (for manifests).
std::string assimpVersion();

}  // namespace privmap::scenes
