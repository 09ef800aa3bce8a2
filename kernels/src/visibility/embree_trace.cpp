#include "visibility/embree_trace.hpp"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <memory>
#include <type_traits>
#include <vector>

#include "embree_handles.hpp"
#include "visibility/tile_job.hpp"

namespace privmap::kernels::detail {

void initContext(RTCIntersectContext& context) noexcept {
  rtcInitIntersectContext(&context);
  context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
}

void resetRay(RTCRay& r, const float origin[3]) noexcept {
  r.org_x = origin[0];
  r.org_y = origin[1];
  r.org_z = origin[2];
  r.time = 0.0f;
  r.mask = 0xffffffffu;
  r.id = 0;
  r.flags = 0;
}

namespace {

// Embree's packet types and calls by width.
template <class R, class RH, void (*Occluded)(const int*, RTCScene, RTCIntersectContext*, R*),
          void (*Intersect)(const int*, RTCScene, RTCIntersectContext*, RH*)>
struct EmbreeWidth {
  using Ray = R;
  using RayHit = RH;
  static void occluded(const int* v, RTCScene s, RTCIntersectContext* c, Ray* r) noexcept {
    Occluded(v, s, c, r);
  }
  static void intersect(const int* v, RTCScene s, RTCIntersectContext* c, RayHit* r) noexcept {
    Intersect(v, s, c, r);
  }
};
template <int W>
using Embree =
    std::conditional_t<W == 16, EmbreeWidth<RTCRay16, RTCRayHit16, rtcOccluded16, rtcIntersect16>,
                       EmbreeWidth<RTCRay8, RTCRayHit8, rtcOccluded8, rtcIntersect8>>;

// Every lane gets the origin and a harmless segment, so masked-off lanes hold finite data.
template <int W, class Ray>
inline void resetPacket(Ray& r, const float origin[3]) noexcept {
  PRIVMAP_LANES for (int k = 0; k < W; ++k) {
    r.org_x[k] = origin[0];
    r.org_y[k] = origin[1];
    r.org_z[k] = origin[2];
    r.dir_x[k] = 0.0f;
    r.dir_y[k] = 0.0f;
    r.dir_z[k] = 1.0f;
    r.tnear[k] = 0.0f;
    r.tfar[k] = 0.0f;
    r.time[k] = 0.0f;
    r.mask[k] = 0xffffffffu;
    r.id[k] = static_cast<unsigned>(k);
    r.flags[k] = 0;
  }
}

template <int W>
typename Embree<W>::Ray& packetRays(PacketBuffers& buffers) noexcept {
  if constexpr (W == 16)
    return buffers.ray16;
  else
    return buffers.ray8;
}
template <int W>
typename Embree<W>::RayHit& packetHits(PacketBuffers& buffers) noexcept {
  if constexpr (W == 16)
    return buffers.hit16;
  else
    return buffers.hit8;
}

// ---- Embree calls: a list of rays stored as arrays, from one origin, in packets of W or one
// at a time. Ray j spans [tnear[j] (0 if tnear is null), tfar[j]]; answers[j] receives what
// Embree says about it. Fields that are the same for every ray (origin, time, mask, flags) are
// written once per list. A packet is loaded with whole-vector copies and read back as whole
// vectors (not lane by lane, which would also stall on the wide stores Embree has just made);
// the last packet of a list masks off its missing lanes and reads nothing past the list. The
// kernel and traceRayBatch share this code. ----

// Loads the packet of list places [base, base + W) (fewer at the end); returns how many.
template <int W, class Ray>
[[gnu::always_inline]] inline std::uint32_t loadPacket(Ray& r, int* valid, std::size_t base,
                                                       std::size_t count, const float* dx,
                                                       const float* dy, const float* dz,
                                                       const float* tnear,
                                                       const float* tfar) noexcept {
  const std::uint32_t m = static_cast<std::uint32_t>(std::min<std::size_t>(W, count - base));
  if (m == W) {
    PRIVMAP_LANES for (std::uint32_t k = 0; k < W; ++k) {
      valid[k] = -1;
      r.dir_x[k] = dx[base + k];
      r.dir_y[k] = dy[base + k];
      r.dir_z[k] = dz[base + k];
      r.tfar[k] = tfar[base + k];
    }
    if (tnear) {
      PRIVMAP_LANES for (std::uint32_t k = 0; k < W; ++k) r.tnear[k] = tnear[base + k];
    }
  } else {
    for (std::uint32_t k = 0; k < W; ++k) valid[k] = k < m ? -1 : 0;
    for (std::uint32_t k = 0; k < m; ++k) {
      r.dir_x[k] = dx[base + k];
      r.dir_y[k] = dy[base + k];
      r.dir_z[k] = dz[base + k];
      r.tnear[k] = tnear ? tnear[base + k] : 0.0f;
      r.tfar[k] = tfar[base + k];
    }
  }
  return m;
}

// Any-hit (rtcOccluded): answers[j] = the tfar Embree leaves, -inf when the ray is blocked.
template <int W>
[[gnu::always_inline]] inline void occludedPackets(RTCScene scene, PacketBuffers& buffers,
                                                   const float origin[3], const float* dx,
                                                   const float* dy, const float* dz,
                                                   const float* tnear, const float* tfar,
                                                   std::size_t count, float* answers) noexcept {
  RTCIntersectContext context;
  initContext(context);
  auto& r = packetRays<W>(buffers);
  resetPacket<W>(r, origin);
  for (std::size_t base = 0; base < count; base += W) {
    const std::uint32_t m = loadPacket<W>(r, buffers.valid, base, count, dx, dy, dz, tnear, tfar);
    Embree<W>::occluded(buffers.valid, scene, &context, &r);
    if (m == W) {
      std::memcpy(answers + base, r.tfar, sizeof r.tfar);
    } else {
      for (std::uint32_t k = 0; k < m; ++k) answers[base + k] = r.tfar[k];
    }
  }
}

// First-hit (rtcIntersect): answers[j] = the distance of the first hit, +inf when none.
template <int W>
[[gnu::always_inline]] inline void intersectPackets(RTCScene scene, PacketBuffers& buffers,
                                                    const float origin[3], const float* dx,
                                                    const float* dy, const float* dz,
                                                    const float* tnear, const float* tfar,
                                                    std::size_t count, float* answers) noexcept {
  RTCIntersectContext context;
  initContext(context);
  auto& p = packetHits<W>(buffers);
  resetPacket<W>(p.ray, origin);
  for (std::size_t base = 0; base < count; base += W) {
    const std::uint32_t m =
        loadPacket<W>(p.ray, buffers.valid, base, count, dx, dy, dz, tnear, tfar);
    PRIVMAP_LANES for (int k = 0; k < W; ++k) p.hit.geomID[k] = RTC_INVALID_GEOMETRY_ID;
    Embree<W>::intersect(buffers.valid, scene, &context, &p);
    alignas(64) float hit[W];
    alignas(64) unsigned geometry[W];
    std::memcpy(hit, p.ray.tfar, sizeof hit);
    std::memcpy(geometry, p.hit.geomID, sizeof geometry);
    PRIVMAP_LANES for (int k = 0; k < W; ++k) {
      hit[k] = geometry[k] == RTC_INVALID_GEOMETRY_ID ? kInfF : hit[k];
    }
    if (m == W) {
      std::memcpy(answers + base, hit, sizeof hit);
    } else {
      for (std::uint32_t k = 0; k < m; ++k) answers[base + k] = hit[k];
    }
  }
}

#define PRIVMAP_PACKETS(name, query, width)                                                       \
  [[gnu::target_clones("avx512f", "avx2", "default")]] void name(                                 \
      RTCScene scene, PacketBuffers& buffers, const float origin[3], const float* dx,             \
      const float* dy, const float* dz, const float* tnear, const float* tfar, std::size_t count, \
      float* answers) noexcept {                                                                  \
    query<width>(scene, buffers, origin, dx, dy, dz, tnear, tfar, count, answers);                \
  }
PRIVMAP_PACKETS(occludedPackets16, occludedPackets, 16)
PRIVMAP_PACKETS(occludedPackets8, occludedPackets, 8)
PRIVMAP_PACKETS(intersectPackets16, intersectPackets, 16)
PRIVMAP_PACKETS(intersectPackets8, intersectPackets, 8)
#undef PRIVMAP_PACKETS

// One ray at a time (rtcOccluded1 or rtcIntersect1), the same answers.
template <bool kIntersect>
void singles(RTCScene scene, const float origin[3], const float* dx, const float* dy,
             const float* dz, const float* tnear, const float* tfar, std::size_t count,
             float* answers) noexcept {
  RTCIntersectContext context;
  initContext(context);
  RTCRayHit one;
  RTCRay& ray = one.ray;
  resetRay(ray, origin);
  for (std::size_t j = 0; j < count; ++j) {
    ray.dir_x = dx[j];
    ray.dir_y = dy[j];
    ray.dir_z = dz[j];
    ray.tnear = tnear ? tnear[j] : 0.0f;
    ray.tfar = tfar[j];
    if constexpr (kIntersect) {
      one.hit.geomID = RTC_INVALID_GEOMETRY_ID;
      rtcIntersect1(scene, &context, &one);
      answers[j] = one.hit.geomID == RTC_INVALID_GEOMETRY_ID ? kInfF : ray.tfar;
    } else {
      rtcOccluded1(scene, &context, &ray);
      answers[j] = ray.tfar;
    }
  }
}

}  // namespace

// A list with the calls `tracing` names: first-hit (intersect) or any-hit questions.
void traceList(RTCScene scene, RayTracing tracing, bool intersect, PacketBuffers& buffers,
               const float origin[3], const float* dx, const float* dy, const float* dz,
               const float* tnear, const float* tfar, std::size_t count, float* answers) noexcept {
  switch (tracing) {
    case RayTracing::Packet16:
      (intersect ? intersectPackets16 : occludedPackets16)(scene, buffers, origin, dx, dy, dz,
                                                           tnear, tfar, count, answers);
      return;
    case RayTracing::Packet8:
      (intersect ? intersectPackets8 : occludedPackets8)(scene, buffers, origin, dx, dy, dz, tnear,
                                                         tfar, count, answers);
      return;
    case RayTracing::Single:
      (intersect ? singles<true> : singles<false>)(scene, origin, dx, dy, dz, tnear, tfar, count,
                                                   answers);
      return;
  }
}

}  // namespace privmap::kernels::detail

namespace privmap::kernels {

void RayBatch::clear() noexcept {
  calls.clear();
  for (auto* v : {&dx, &dy, &dz, &tnear, &tfar}) v->clear();
}

std::size_t traceRayBatch(const OccluderScene& scene, const RayBatch& batch, RayTracing tracing) {
  auto buffers = std::make_unique<detail::PacketBuffers>();
  const RTCScene rtc = detail::toRTCScene(scene.handle());
  std::size_t longest = 0;
  for (const auto& c : batch.calls) longest = std::max(longest, c.count);
  std::vector<float> answers(longest);
  std::size_t hits = 0;
  for (const auto& c : batch.calls) {
    detail::traceList(rtc, tracing, c.intersect, *buffers, c.origin, batch.dx.data() + c.first,
                      batch.dy.data() + c.first, batch.dz.data() + c.first,
                      batch.tnear.data() + c.first, batch.tfar.data() + c.first, c.count,
                      answers.data());
    std::size_t n = 0;  // first-hit: a hit; any-hit: blocked
    for (std::size_t i = 0; i < c.count; ++i)
      n += c.intersect ? answers[i] < detail::kInfF : answers[i] < 0.0f;
    hits += n;
  }
  scene.device().throwIfError();
  return hits;
}

}  // namespace privmap::kernels
