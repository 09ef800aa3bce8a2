#pragma once
// Internal to the visibility kernel: Embree calls for a list of rays from one origin, in packets
// of 8 or 16 or one at a time. The kernel's two stages and traceRayBatch share this code.

#include <embree3/rtcore.h>

#include <cstddef>

#include "privmap/kernels/visibility.hpp"

namespace privmap::kernels::detail {

// Embree's packets, aligned as Embree requires (64 bytes for 16-wide).
struct alignas(64) PacketBuffers {
  RTCRay16 ray16;
  RTCRayHit16 hit16;
  RTCRay8 ray8;
  RTCRayHit8 hit8;
  alignas(64) int valid[16];
};

// A list of rays stored as arrays, traced with the calls `tracing` names: first-hit (intersect)
// or any-hit questions. Ray j spans [tnear[j] (0 if tnear is null), tfar[j]]; answers[j]
// receives what Embree says about it: for any-hit the tfar Embree leaves (-inf when blocked),
// for first-hit the distance of the first hit (+inf when none).
void traceList(RTCScene scene, RayTracing tracing, bool intersect, PacketBuffers& buffers,
               const float origin[3], const float* dx, const float* dy, const float* dz,
               const float* tnear, const float* tfar, std::size_t count, float* answers) noexcept;

// An intersection context for coherent rays.
void initContext(RTCIntersectContext& context) noexcept;

// The fields of a single ray that are the same for every ray from `origin`.
void resetRay(RTCRay& r, const float origin[3]) noexcept;

}  // namespace privmap::kernels::detail
