// The visibility kernel's references: evaluateExhaustive, the ray model without any culling
// (every bundle ray traced with rtcIntersect1, then compared with every sphere), which the tests
// hold evaluate() to bit for bit; and appendBundleRays, the all-rays bound the benchmark replays.

#include "embree_handles.hpp"
#include "privmap/kernels/cone.hpp"
#include "privmap/kernels/visibility.hpp"
#include "visibility/buffers.hpp"
#include "visibility/embree_trace.hpp"
#include "visibility/entry_math.hpp"
#include "visibility/recorders.hpp"
#include "visibility/tile_job.hpp"

namespace privmap::kernels {

void VisibilityKernel::evaluateExhaustive(const Eigen::Vector3d& apex, const Eigen::Matrix3d& frame,
                                          Workspace& ws, PoseVisibility& out) const noexcept {
  detail::VisibilityBuffers& b = *ws.buffers_;
  detail::clearResult(out);
  if (settings_.model == VisibilityModel::Analytic) {
    const Cone cone{apex, frame.col(2), half_angle_, range_};
    for (std::size_t r = 0; r < regions_.size(); ++r)
      if (sphereMeetsSector(cone, regions_.center(r), regions_.r[r]))
        out.seen.push_back(static_cast<std::uint32_t>(r));  // within the reserved capacity
    return;
  }
  const std::size_t slots = regions_.size();
  for (std::size_t s = 0; s < slots; ++s)
    detail::prepareSlot(b, s, static_cast<std::uint32_t>(s), regions_, apex, frame);

  const detail::FloatPose pose = detail::floatPose(apex, frame);
  const OccluderScene* opaque = settings_.occlusion ? occluders_.get() : nullptr;
  const detail::Reach reach = detail::reachFrom(apex, range_, opaque);
  const detail::Slope slope = detail::slopeOf(pose);
  const float* ux = bundle_.x().data();
  const float* uy = bundle_.y().data();
  const float* uz = bundle_.z().data();
  const RTCScene scene = opaque ? detail::toRTCScene(opaque->handle()) : nullptr;
  RTCIntersectContext context;
  detail::initContext(context);
  std::uint32_t exposed = 0;
  for (std::size_t i = 0; i < bundle_.size(); ++i) {
    float hit = detail::kInfF;
    if (scene) {
      RTCRayHit rh;
      detail::resetRay(rh.ray, pose.o);
      detail::worldDirection(pose, ux[i], uy[i], uz[i], rh.ray.dir_x, rh.ray.dir_y, rh.ray.dir_z);
      rh.ray.tnear = 0.0f;
      rh.ray.tfar = reach.range;
      rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
      rtcIntersect1(scene, &context, &rh);
      if (rh.hit.geomID != RTC_INVALID_GEOMETRY_ID) hit = rh.ray.tfar;
      ++out.rays_traced;
    }
    const float down = detail::downSlope(slope, ux[i], uy[i], uz[i]);
    bool any = false;
    for (std::size_t s = 0; s < slots; ++s) {
      float te;
      // An entry at the apex (t = 0) is seen whatever the first hit.
      if (detail::sphereEntry(ux[i], uy[i], uz[i], b.cx[s], b.cy[s], b.cz[s], b.q[s], reach, down,
                              te) &&
          (te < hit || te <= 0.0f)) {
        ++b.count[s];
        any = true;
      }
    }
    exposed += any ? 1 : 0;
  }
  detail::writeResult(b, slots, exposed, bundle_.size(), out);
}

void VisibilityKernel::appendBundleRays(const Eigen::Vector3d& apex,
                                        const Eigen::Matrix3d& camera_frame,
                                        RayBatch& batch) const {
  const detail::FloatPose pose = detail::floatPose(apex, camera_frame);
  const detail::Record recorder{batch};
  recorder.call(false, pose.o, bundle_.size());
  for (std::size_t i = 0; i < bundle_.size(); ++i) {
    float x, y, z;
    detail::worldDirection(pose, bundle_.x()[i], bundle_.y()[i], bundle_.z()[i], x, y, z);
    recorder.ray(x, y, z, 0.0f, static_cast<float>(range_));
  }
}

}  // namespace privmap::kernels
