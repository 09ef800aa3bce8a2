#include "privmap/kernels/occluder_scene.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "embree_mesh.hpp"
#include "privmap/kernels/embree_device.hpp"

namespace privmap::kernels {

namespace {

constexpr const char* kOwner = "OccluderScene";
constexpr double kInf = std::numeric_limits<double>::infinity();

// Capped cylinders as an Embree user geometry: one primitive per cylinder.
struct CylinderSet {
  std::vector<Cylinder> items;
  std::vector<Eigen::Isometry3d> local_to_world;  // for the hit normal
};

void cylinderBounds(const RTCBoundsFunctionArguments* args) noexcept {
  const auto& set = *static_cast<const CylinderSet*>(args->geometryUserPtr);
  const Cylinder& c = set.items[args->primID];
  const Eigen::Isometry3d& pose = set.local_to_world[args->primID];
  const Eigen::Vector3d axis = pose.linear().col(2);
  // Extent of a disc of radius r with normal a along world axis i: r·sqrt(1 - a_i²).
  const Eigen::Vector3d disc =
      (Eigen::Vector3d::Ones() - axis.cwiseAbs2()).cwiseMax(0.0).cwiseSqrt();
  const Eigen::Vector3d half = c.half_length * axis.cwiseAbs() + c.radius * disc;
  // Pad by a float ulp-scale margin so rounding to float never shrinks the box.
  const Eigen::Vector3d pad =
      Eigen::Vector3d::Constant(1e-6) + 1e-6 * pose.translation().cwiseAbs();
  const Eigen::Vector3d lo = pose.translation() - half - pad;
  const Eigen::Vector3d hi = pose.translation() + half + pad;
  RTCBounds& b = *args->bounds_o;
  b.lower_x = static_cast<float>(lo.x());
  b.lower_y = static_cast<float>(lo.y());
  b.lower_z = static_cast<float>(lo.z());
  b.upper_x = static_cast<float>(hi.x());
  b.upper_y = static_cast<float>(hi.y());
  b.upper_z = static_cast<float>(hi.z());
}

Eigen::Vector3d rayOrigin(RTCRayN* ray, unsigned n, unsigned i) noexcept {
  return {RTCRayN_org_x(ray, n, i), RTCRayN_org_y(ray, n, i), RTCRayN_org_z(ray, n, i)};
}
Eigen::Vector3d rayDirection(RTCRayN* ray, unsigned n, unsigned i) noexcept {
  return {RTCRayN_dir_x(ray, n, i), RTCRayN_dir_y(ray, n, i), RTCRayN_dir_z(ray, n, i)};
}

void cylinderOccluded(const RTCOccludedFunctionNArguments* args) noexcept {
  const auto& set = *static_cast<const CylinderSet*>(args->geometryUserPtr);
  const Cylinder& c = set.items[args->primID];
  RTCRayN* ray = args->ray;
  for (unsigned i = 0; i < args->N; ++i) {
    if (args->valid[i] != -1) continue;
    const double t = rayCylinderHit(c, rayOrigin(ray, args->N, i), rayDirection(ray, args->N, i),
                                    RTCRayN_tnear(ray, args->N, i), RTCRayN_tfar(ray, args->N, i));
    if (t < kInf) RTCRayN_tfar(ray, args->N, i) = -std::numeric_limits<float>::infinity();
  }
}

void cylinderIntersect(const RTCIntersectFunctionNArguments* args) noexcept {
  const auto& set = *static_cast<const CylinderSet*>(args->geometryUserPtr);
  const Cylinder& c = set.items[args->primID];
  const unsigned n = args->N;
  RTCRayN* ray = RTCRayHitN_RayN(args->rayhit, n);
  RTCHitN* hit = RTCRayHitN_HitN(args->rayhit, n);
  for (unsigned i = 0; i < n; ++i) {
    if (args->valid[i] != -1) continue;
    const Eigen::Vector3d o = rayOrigin(ray, n, i);
    const Eigen::Vector3d d = rayDirection(ray, n, i);
    const double t = rayCylinderHit(c, o, d, RTCRayN_tnear(ray, n, i), RTCRayN_tfar(ray, n, i));
    if (!(t < kInf)) continue;
    // Normal: radial on the side, axial on a cap (whichever the hit point is nearer to).
    const Eigen::Vector3d p = c.world_to_local * (o + t * d);
    const double side = std::abs(std::hypot(p.x(), p.y()) - c.radius);
    const double cap = std::abs(std::abs(p.z()) - c.half_length);
    const Eigen::Vector3d local_n =
        cap < side ? Eigen::Vector3d(0, 0, p.z() > 0 ? 1 : -1) : Eigen::Vector3d(p.x(), p.y(), 0);
    const Eigen::Vector3d ng = set.local_to_world[args->primID].linear() * local_n;
    RTCRayN_tfar(ray, n, i) = static_cast<float>(t);
    RTCHitN_Ng_x(hit, n, i) = static_cast<float>(ng.x());
    RTCHitN_Ng_y(hit, n, i) = static_cast<float>(ng.y());
    RTCHitN_Ng_z(hit, n, i) = static_cast<float>(ng.z());
    RTCHitN_u(hit, n, i) = 0.0f;
    RTCHitN_v(hit, n, i) = 0.0f;
    RTCHitN_primID(hit, n, i) = args->primID;
    RTCHitN_geomID(hit, n, i) = args->geomID;
    RTCHitN_instID(hit, n, i, 0) = args->context->instID[0];
  }
}

bool finite(const Eigen::Vector3d& v) noexcept { return v.allFinite(); }

}  // namespace

TriangleMesh boxMesh(const Box& box) {
  const Eigen::Isometry3d pose = box.world_to_local.inverse(Eigen::Isometry);
  const Eigen::Vector3d& h = box.half_extents;
  TriangleMesh mesh;
  for (int i = 0; i < 8; ++i) {  // corner i has +h on axis k where bit k of i is set
    const Eigen::Vector3d local((i & 1) ? h.x() : -h.x(), (i & 2) ? h.y() : -h.y(),
                                (i & 4) ? h.z() : -h.z());
    mesh.vertices.push_back((pose * local).cast<float>());
  }
  // Each face: the four corners with bit k equal to `side`, as a quad in cyclic order.
  for (int k = 0; k < 3; ++k) {
    const int a = 1 << ((k + 1) % 3);
    const int b = 1 << ((k + 2) % 3);
    for (int side = 0; side < 2; ++side) {
      const int base = side ? (1 << k) : 0;
      std::array<std::uint32_t, 4> q = {
          static_cast<std::uint32_t>(base), static_cast<std::uint32_t>(base + a),
          static_cast<std::uint32_t>(base + a + b), static_cast<std::uint32_t>(base + b)};
      // (a, b, k) is a right-handed cycle, so this quad faces +k; flip it for the -k face.
      if (!side) std::swap(q[1], q[3]);
      mesh.triangles.push_back({q[0], q[1], q[2]});
      mesh.triangles.push_back({q[0], q[2], q[3]});
    }
  }
  return mesh;
}

double rayCylinderHit(const Cylinder& cyl, const Eigen::Vector3d& origin,
                      const Eigen::Vector3d& direction, double t_min, double t_max) noexcept {
  const Eigen::Vector3d o = cyl.world_to_local * origin;
  const Eigen::Vector3d d = cyl.world_to_local.linear() * direction;
  const double r2 = cyl.radius * cyl.radius;
  const double h = cyl.half_length;
  double best = kInf;
  auto consider = [&](double t) {
    if (t >= t_min && t <= t_max && t < best) best = t;
  };
  // Side: (ox + t dx)² + (oy + t dy)² = r², with the hit between the caps.
  const double a = d.x() * d.x() + d.y() * d.y();
  if (a > 0.0) {
    const double b = o.x() * d.x() + o.y() * d.y();
    const double c = o.x() * o.x() + o.y() * o.y() - r2;
    const double disc = b * b - a * c;
    if (disc >= 0.0) {
      const double sq = std::sqrt(disc);
      for (const double t : {(-b - sq) / a, (-b + sq) / a}) {
        if (std::abs(o.z() + t * d.z()) <= h) consider(t);
      }
    }
  }
  // Caps: the planes z = ±h, inside the disc.
  if (d.z() != 0.0) {
    for (const double z : {-h, h}) {
      const double t = (z - o.z()) / d.z();
      const double x = o.x() + t * d.x();
      const double y = o.y() + t * d.y();
      if (x * x + y * y <= r2) consider(t);
    }
  }
  return best;
}

struct OccluderScene::Impl {
  std::shared_ptr<const EmbreeDevice> device;  // the scene's device must outlive it
  std::vector<detail::MeshBuffers> meshes;     // read by Embree until the scene is released
  std::vector<float> balls;                    // x, y, z, r per ball (Embree's FLOAT4 points)
  CylinderSet cylinders;
  std::optional<double> floor_height;
  std::size_t triangle_count = 0;
  RTCScene scene = nullptr;

  ~Impl() {
    if (scene) rtcReleaseScene(scene);
  }
};

OccluderScene::OccluderScene(std::shared_ptr<const EmbreeDevice> device,
                             std::span<const TriangleMesh> meshes, std::span<const Box> boxes,
                             std::span<const Ball> balls, std::span<const Cylinder> cylinders,
                             std::optional<double> floor_height)
    : impl_(std::make_unique<Impl>()) {
  if (!device) throw std::invalid_argument("OccluderScene: null EmbreeDevice");
  if (floor_height && !std::isfinite(*floor_height)) {
    throw std::invalid_argument("OccluderScene: floor height is not finite");
  }
  Impl& impl = *impl_;
  impl.device = std::move(device);
  impl.floor_height = floor_height;

  // Validate and copy everything before Embree sees any of it.
  impl.meshes.reserve(meshes.size() + boxes.size());
  for (std::size_t m = 0; m < meshes.size(); ++m) {
    impl.meshes.push_back(detail::copyMesh(meshes[m], m, kOwner));
  }
  for (std::size_t b = 0; b < boxes.size(); ++b) {
    if (!boxes[b].world_to_local.matrix().allFinite() || !finite(boxes[b].half_extents) ||
        (boxes[b].half_extents.array() < 0.0).any()) {
      throw std::invalid_argument("OccluderScene: box " + std::to_string(b) + " is not valid");
    }
    impl.meshes.push_back(detail::copyMesh(boxMesh(boxes[b]), meshes.size() + b, kOwner));
  }
  for (const auto& m : impl.meshes) impl.triangle_count += m.triangleCount();

  impl.balls.reserve(4 * balls.size() + 4);
  for (std::size_t b = 0; b < balls.size(); ++b) {
    if (!finite(balls[b].center) || !(balls[b].radius >= 0.0) || !std::isfinite(balls[b].radius)) {
      throw std::invalid_argument("OccluderScene: ball " + std::to_string(b) + " is not valid");
    }
    const Eigen::Vector3f c = balls[b].center.cast<float>();
    impl.balls.insert(impl.balls.end(), {c.x(), c.y(), c.z(), static_cast<float>(balls[b].radius)});
  }
  impl.balls.insert(impl.balls.end(), {0.0f, 0.0f, 0.0f, 0.0f});  // tail padding for SIMD loads

  for (std::size_t c = 0; c < cylinders.size(); ++c) {
    const Cylinder& cyl = cylinders[c];
    if (!cyl.world_to_local.matrix().allFinite() || !(cyl.radius >= 0.0) ||
        !(cyl.half_length >= 0.0) || !std::isfinite(cyl.radius) ||
        !std::isfinite(cyl.half_length)) {
      throw std::invalid_argument("OccluderScene: cylinder " + std::to_string(c) + " is not valid");
    }
    impl.cylinders.items.push_back(cyl);
    impl.cylinders.local_to_world.push_back(cyl.world_to_local.inverse(Eigen::Isometry));
  }

  detail::SceneRef scene = detail::newStaticScene(*impl.device, kOwner);
  unsigned geom_id = 0;
  for (const auto& mesh : impl.meshes)
    detail::attachMesh(*impl.device, scene.h, mesh, geom_id++, kOwner);
  if (!balls.empty()) {
    detail::GeometryRef geom =
        detail::newGeometry(*impl.device, RTC_GEOMETRY_TYPE_SPHERE_POINT, kOwner);
    rtcSetSharedGeometryBuffer(geom.h, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT4,
                               impl.balls.data(), 0, 4 * sizeof(float), balls.size());
    rtcCommitGeometry(geom.h);
    rtcAttachGeometryByID(scene.h, geom.h, geom_id++);
  }
  if (!cylinders.empty()) {
    detail::GeometryRef geom = detail::newGeometry(*impl.device, RTC_GEOMETRY_TYPE_USER, kOwner);
    rtcSetGeometryUserPrimitiveCount(geom.h, static_cast<unsigned>(cylinders.size()));
    rtcSetGeometryUserData(geom.h, &impl.cylinders);
    rtcSetGeometryBoundsFunction(geom.h, cylinderBounds, nullptr);
    rtcSetGeometryIntersectFunction(geom.h, cylinderIntersect);
    rtcSetGeometryOccludedFunction(geom.h, cylinderOccluded);
    rtcCommitGeometry(geom.h);
    rtcAttachGeometryByID(scene.h, geom.h, geom_id++);
  }
  detail::commitScene(*impl.device, scene.h);
  impl.scene = scene.release();
}

OccluderScene::~OccluderScene() = default;

std::optional<double> OccluderScene::floorHeight() const noexcept { return impl_->floor_height; }
std::size_t OccluderScene::triangleCount() const noexcept { return impl_->triangle_count; }
std::size_t OccluderScene::ballCount() const noexcept { return (impl_->balls.size() - 4) / 4; }
std::size_t OccluderScene::cylinderCount() const noexcept { return impl_->cylinders.items.size(); }
bool OccluderScene::emptyBvh() const noexcept {
  return impl_->meshes.empty() && ballCount() == 0 && cylinderCount() == 0;
}
const EmbreeDevice& OccluderScene::device() const noexcept { return *impl_->device; }
void* OccluderScene::handle() const noexcept { return impl_->scene; }

}  // namespace privmap::kernels
