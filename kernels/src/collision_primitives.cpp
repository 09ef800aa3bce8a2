#include "privmap/kernels/collision_primitives.hpp"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <stdexcept>

namespace privmap::kernels {

namespace {

bool validLength(double v) noexcept { return std::isfinite(v) && v >= 0.0; }

Eigen::Vector3d closestPointOnSegment(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                      const Eigen::Vector3d& b) noexcept {
  const Eigen::Vector3d ab = b - a;
  const double len2 = ab.squaredNorm();
  if (!(len2 > 0.0)) return a;
  const double t = std::clamp(ab.dot(p - a) / len2, 0.0, 1.0);
  return a + t * ab;
}

// Zero-area triangles (repeated or collinear vertices, common in exported meshes) have no
// interior, so the answer lies on an edge; Ericson's divisions would be 0/0 there.
Eigen::Vector3d closestPointOnDegenerateTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                                 const Eigen::Vector3d& b,
                                                 const Eigen::Vector3d& c) noexcept {
  Eigen::Vector3d best = closestPointOnSegment(p, a, b);
  double best_d2 = (best - p).squaredNorm();
  for (const Eigen::Vector3d& q :
       {closestPointOnSegment(p, b, c), closestPointOnSegment(p, c, a)}) {
    const double d2 = (q - p).squaredNorm();
    if (d2 < best_d2) {
      best = q;
      best_d2 = d2;
    }
  }
  return best;
}

}  // namespace

Box makeBox(const Eigen::Isometry3d& pose, const Eigen::Vector3d& size) {
  if (!validLength(size.x()) || !validLength(size.y()) || !validLength(size.z())) {
    throw std::invalid_argument("makeBox: size must be finite and non-negative");
  }
  if (!pose.matrix().allFinite()) throw std::invalid_argument("makeBox: pose is not finite");
  Box box;
  box.world_to_local = pose.inverse(Eigen::Isometry);
  box.half_extents = 0.5 * size;
  return box;
}

Cylinder makeCylinder(const Eigen::Isometry3d& pose, double radius, double length) {
  if (!validLength(radius) || !validLength(length)) {
    throw std::invalid_argument("makeCylinder: radius and length must be finite and non-negative");
  }
  if (!pose.matrix().allFinite()) throw std::invalid_argument("makeCylinder: pose is not finite");
  Cylinder cyl;
  cyl.world_to_local = pose.inverse(Eigen::Isometry);
  cyl.radius = radius;
  cyl.half_length = 0.5 * length;
  return cyl;
}

bool sphereOverlapsBox(const Eigen::Vector3d& c, double r, const Box& box) noexcept {
  // Distance to a solid box: only the components outside the slab on each axis count.
  const Eigen::Vector3d p = box.world_to_local * c;
  const Eigen::Vector3d outside = (p.cwiseAbs() - box.half_extents).cwiseMax(0.0);
  return r > 0.0 && outside.squaredNorm() < r * r;
}

bool sphereOverlapsBall(const Eigen::Vector3d& c, double r, const Ball& ball) noexcept {
  // r > 0 keeps a zero-radius sphere (a point) free everywhere, as for the other primitives.
  const double reach = r + ball.radius;
  return r > 0.0 && (c - ball.center).squaredNorm() < reach * reach;
}

bool sphereOverlapsCylinder(const Eigen::Vector3d& c, double r, const Cylinder& cyl) noexcept {
  // A solid capped cylinder is disc x interval, so the squared distance splits into a radial
  // and an axial part, each zero inside.
  const Eigen::Vector3d p = cyl.world_to_local * c;
  const double axial = std::max(std::abs(p.z()) - cyl.half_length, 0.0);
  const double r2 = r * r;
  const double axial2 = axial * axial;
  if (!(r > 0.0 && axial2 < r2)) return false;  // also rejects NaN
  const double rho2 = p.x() * p.x() + p.y() * p.y();
  if (rho2 <= cyl.radius * cyl.radius) return true;
  const double radial = std::sqrt(rho2) - cyl.radius;
  return radial * radial + axial2 < r2;
}

Eigen::Vector3d closestPointOnTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                       const Eigen::Vector3d& b,
                                       const Eigen::Vector3d& c) noexcept {
  // Voronoi regions in order: vertex a, vertex b, edge ab, vertex c, edge ac, edge bc, face.
  const Eigen::Vector3d ab = b - a;
  const Eigen::Vector3d ac = c - a;
  const Eigen::Vector3d ap = p - a;
  const double d1 = ab.dot(ap);
  const double d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return a;

  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp);
  const double d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return b;

  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) {
    const double len = d1 - d3;  // |ab|^2
    if (!(len > 0.0)) return closestPointOnDegenerateTriangle(p, a, b, c);
    return a + (d1 / len) * ab;
  }

  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp);
  const double d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return c;

  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) {
    const double len = d2 - d6;  // |ac|^2
    if (!(len > 0.0)) return closestPointOnDegenerateTriangle(p, a, b, c);
    return a + (d2 / len) * ac;
  }

  const double va = d3 * d6 - d5 * d4;
  const double e1 = d4 - d3;
  const double e2 = d5 - d6;
  if (va <= 0.0 && e1 >= 0.0 && e2 >= 0.0) {
    const double len = e1 + e2;  // |bc|^2
    if (!(len > 0.0)) return closestPointOnDegenerateTriangle(p, a, b, c);
    return b + (e1 / len) * (c - b);
  }

  const double area = va + vb + vc;  // |ab x ac|^2
  if (!(area > 0.0)) return closestPointOnDegenerateTriangle(p, a, b, c);
  const double inv = 1.0 / area;
  return a + ab * (vb * inv) + ac * (vc * inv);
}

bool sphereOverlapsTriangle(const Eigen::Vector3d& center, double r, const Eigen::Vector3d& a,
                            const Eigen::Vector3d& b, const Eigen::Vector3d& c) noexcept {
  return r > 0.0 && (closestPointOnTriangle(center, a, b, c) - center).squaredNorm() < r * r;
}

}  // namespace privmap::kernels
