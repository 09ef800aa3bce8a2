#include "tessellation.hpp"

#include <cmath>
#include <numbers>

namespace privmap::view::detail {

namespace {

using kernels::TriangleMesh;

std::uint32_t addVertex(TriangleMesh& m, const Eigen::Vector3d& p) {
  m.vertices.push_back(p.cast<float>());
  return static_cast<std::uint32_t>(m.vertices.size() - 1);
}

/// Rows of vertices, each row a closed ring of `columns`, joined by quads (two triangles).
void stitchRings(TriangleMesh& m, std::uint32_t first, int rows, int columns) {
  for (int r = 0; r + 1 < rows; ++r)
    for (int c = 0; c < columns; ++c) {
      const auto at = [&](int rr, int cc) {
        return first + static_cast<std::uint32_t>(rr * columns + (cc % columns));
      };
      m.triangles.push_back({at(r, c), at(r + 1, c), at(r + 1, c + 1)});
      m.triangles.push_back({at(r, c), at(r + 1, c + 1), at(r, c + 1)});
    }
}

}  // namespace

void append(TriangleMesh& mesh, const TriangleMesh& part) {
  const auto offset = static_cast<std::uint32_t>(mesh.vertices.size());
  mesh.vertices.insert(mesh.vertices.end(), part.vertices.begin(), part.vertices.end());
  for (const auto& t : part.triangles)
    mesh.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
}

TriangleMesh boxMesh(const Eigen::Vector3d& size, const Eigen::Isometry3d& pose) {
  TriangleMesh m;
  const Eigen::Vector3d h = 0.5 * size;
  for (int i = 0; i < 8; ++i)
    addVertex(m, pose * Eigen::Vector3d((i & 1) ? h.x() : -h.x(), (i & 2) ? h.y() : -h.y(),
                                        (i & 4) ? h.z() : -h.z()));
  // Corner index bits: x = 1, y = 2, z = 4; two triangles per face, outward.
  m.triangles = {{0, 2, 3}, {0, 3, 1}, {4, 5, 7}, {4, 7, 6}, {0, 1, 5}, {0, 5, 4},
                 {2, 6, 7}, {2, 7, 3}, {0, 4, 6}, {0, 6, 2}, {1, 3, 7}, {1, 7, 5}};
  return m;
}

TriangleMesh sphereMesh(const Eigen::Vector3d& center, double radius, int rings) {
  TriangleMesh m;
  const int columns = 2 * rings;
  for (int r = 0; r <= rings; ++r) {
    const double theta = std::numbers::pi * r / rings;
    for (int c = 0; c < columns; ++c) {
      const double phi = 2.0 * std::numbers::pi * c / columns;
      addVertex(
          m, center + radius * Eigen::Vector3d(std::sin(theta) * std::cos(phi),
                                               std::sin(theta) * std::sin(phi), std::cos(theta)));
    }
  }
  stitchRings(m, 0, rings + 1, columns);
  return m;
}

TriangleMesh cylinderMesh(double radius, double length, const Eigen::Isometry3d& pose, int sides) {
  TriangleMesh m;
  for (const double z : {0.5 * length, -0.5 * length})
    for (int c = 0; c < sides; ++c) {
      const double phi = 2.0 * std::numbers::pi * c / sides;
      addVertex(m, pose * Eigen::Vector3d(radius * std::cos(phi), radius * std::sin(phi), z));
    }
  stitchRings(m, 0, 2, sides);
  const std::uint32_t top = addVertex(m, pose * Eigen::Vector3d(0, 0, 0.5 * length));
  const std::uint32_t bottom = addVertex(m, pose * Eigen::Vector3d(0, 0, -0.5 * length));
  const auto n = static_cast<std::uint32_t>(sides);
  for (std::uint32_t c = 0; c < n; ++c) {
    m.triangles.push_back({top, c, (c + 1) % n});
    m.triangles.push_back({bottom, n + (c + 1) % n, n + c});
  }
  return m;
}

TriangleMesh sectorMesh(double half_angle, double range, int sides, int rings) {
  TriangleMesh m;
  const std::uint32_t apex = addVertex(m, Eigen::Vector3d::Zero());
  // The cap, from the pole on the axis out to its rim (angle half_angle): outward faces.
  for (int r = 0; r <= rings; ++r) {
    const double theta = half_angle * static_cast<double>(r) / rings;
    for (int c = 0; c < sides; ++c) {
      const double phi = 2.0 * std::numbers::pi * c / sides;
      addVertex(m, range * Eigen::Vector3d(std::sin(theta) * std::cos(phi),
                                           std::sin(theta) * std::sin(phi), std::cos(theta)));
    }
  }
  stitchRings(m, 1, rings + 1, sides);
  const auto n = static_cast<std::uint32_t>(sides);
  const std::uint32_t rim = 1 + static_cast<std::uint32_t>(rings) * n;
  for (std::uint32_t c = 0; c < n; ++c) m.triangles.push_back({apex, rim + (c + 1) % n, rim + c});
  return m;
}

}  // namespace privmap::view::detail
