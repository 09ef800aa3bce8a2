#include "privmap/kernels/visibility.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <type_traits>

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#define PRIVMAP_X86 1
#else
#define PRIVMAP_X86 0
#endif

#include "embree_handles.hpp"
#include "sector_math.hpp"

namespace privmap::kernels {

namespace {

constexpr float kInfF = std::numeric_limits<float>::infinity();
constexpr std::size_t kTile = RayBundle::kTile;
// Regions are culled a whole vector of doubles at a time (8 in AVX-512): the kernel pads them.
constexpr std::size_t kCullWidth = 8;

std::atomic<bool> avx512_allowed{true};  // detail::allowAvx512

// Before a loop over the lanes of a tile: GCC would otherwise unroll a 16-trip loop completely
// before the vectoriser sees it, and then rarely rebuild the vectors (it then runs lane by lane,
// with a branch per lane).
#define PRIVMAP_LANES _Pragma("GCC unroll 1")

// What stops a ray before a sphere entry at distance t: the range, and the floor (the solid
// z < h). The floor test is t·(-dz) <= apex height above the floor, a product rather than a
// quotient; above = +inf switches it off, above < 0 (apex under the floor) stops every ray.
struct Reach {
  float range;
  float above;
};

// Where the floor test needs the ray's downward slope: max(0, -dz), dz its world z component.
struct Slope {
  float r0, r1, r2;  // row 2 of the world <- camera frame
  float of(float ux, float uy, float uz) const noexcept {
    const float down = -(r0 * ux + r1 * uy + r2 * uz);
    return down > 0.0f ? down : 0.0f;
  }
};

// The reach of rays from `apex`: the range, and the floor of `opaque` (null: nothing opaque).
inline Reach reachFrom(const Eigen::Vector3d& apex, double range,
                       const OccluderScene* opaque) noexcept {
  Reach reach{static_cast<float>(range), kInfF};
  if (opaque && opaque->floorHeight())
    reach.above = static_cast<float>(apex.z() - *opaque->floorHeight());
  return reach;
}

// Entry distance t of the unit ray u (camera frame, from the apex) into the sphere with
// camera-frame centre c and q = |c|² - ρ², and whether it counts: it enters, before the range
// and the floor. One formula for every path (tile loop, second stage, exhaustive reference), so
// they agree bit for bit. Bitwise & and | (not && and ||) keep the tile loop branch-free, so it
// vectorises.
inline bool sphereEntry(float ux, float uy, float uz, float cx, float cy, float cz, float q,
                        const Reach& reach, float down, float& t) noexcept {
  const float b = ux * cx + uy * cy + uz * cz;
  const float disc = b * b - q;
  const float root = std::sqrt(disc > 0.0f ? disc : 0.0f);
  const bool inside = q <= 0.0f;  // the apex is in the sphere: entered at once
  t = inside ? 0.0f : b - root;
  return (inside | ((b > 0.0f) & (disc >= 0.0f))) & (t < reach.range) & (t * down <= reach.above);
}

// ---- Embree calls: a list of rays from one origin, in packets of W or one at a time. ----
//
// fill(i, dx, dy, dz, tnear, tfar) writes ray i; done(i, tfar) receives Embree's answer: for
// occlusion tfar = -inf when blocked; for intersection the hit distance or +inf. Fields that
// are the same for every ray (origin, time, mask, flags) are written once per list.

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

inline void resetRay(RTCRay& r, const float origin[3]) noexcept {
  r.org_x = origin[0];
  r.org_y = origin[1];
  r.org_z = origin[2];
  r.time = 0.0f;
  r.mask = 0xffffffffu;
  r.id = 0;
  r.flags = 0;
}

inline void initContext(RTCIntersectContext& context) noexcept {
  rtcInitIntersectContext(&context);
  context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
}

}  // namespace

namespace detail {

// Embree's packets, aligned as Embree requires (64 bytes for 16-wide).
struct alignas(64) PacketBuffers {
  RTCRay16 ray16;
  RTCRayHit16 hit16;
  RTCRay8 ray8;
  RTCRayHit8 hit8;
  alignas(64) int valid[16];

  template <int W>
  typename Embree<W>::Ray& rays() noexcept {
    if constexpr (W == 16)
      return ray16;
    else
      return ray8;
  }
  template <int W>
  typename Embree<W>::RayHit& hits() noexcept {
    if constexpr (W == 16)
      return hit16;
    else
      return hit8;
  }
};

}  // namespace detail

namespace {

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
[[gnu::always_inline]] inline void occludedPackets(RTCScene scene, detail::PacketBuffers& buffers,
                                                   const float origin[3], const float* dx,
                                                   const float* dy, const float* dz,
                                                   const float* tnear, const float* tfar,
                                                   std::size_t count, float* answers) noexcept {
  RTCIntersectContext context;
  initContext(context);
  auto& r = buffers.rays<W>();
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
[[gnu::always_inline]] inline void intersectPackets(RTCScene scene, detail::PacketBuffers& buffers,
                                                    const float origin[3], const float* dx,
                                                    const float* dy, const float* dz,
                                                    const float* tnear, const float* tfar,
                                                    std::size_t count, float* answers) noexcept {
  RTCIntersectContext context;
  initContext(context);
  auto& p = buffers.hits<W>();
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
      RTCScene scene, detail::PacketBuffers& buffers, const float origin[3], const float* dx,     \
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

// A list with the calls `tracing` names: first-hit (intersect) or any-hit questions.
inline void traceList(RTCScene scene, RayTracing tracing, bool intersect,
                      detail::PacketBuffers& buffers, const float origin[3], const float* dx,
                      const float* dy, const float* dz, const float* tnear, const float* tfar,
                      std::size_t count, float* answers) noexcept {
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

// Recorders: the kernel reports each traced list and each ray it hands to Embree.
struct NoRecord {
  static constexpr bool kRecords = false;
  void call(bool, const float*, std::size_t) const noexcept {}
  void ray(float, float, float, float, float) const noexcept {}
};

struct Record {
  static constexpr bool kRecords = true;
  RayBatch& batch;
  void call(bool intersect, const float origin[3], std::size_t count) const {
    RayBatch::Call c;
    c.intersect = intersect;
    std::copy(origin, origin + 3, c.origin);
    c.first = batch.dx.size();
    c.count = count;
    batch.calls.push_back(c);
  }
  void ray(float dx, float dy, float dz, float tnear, float tfar) const {
    batch.dx.push_back(dx);
    batch.dy.push_back(dy);
    batch.dz.push_back(dz);
    batch.tnear.push_back(tnear);
    batch.tfar.push_back(tfar);
  }
};

// The pose in float, as every ray sees it.
struct FloatPose {
  float o[3];
  float f[3][3];  // world <- camera

  FloatPose(const Eigen::Vector3d& apex, const Eigen::Matrix3d& frame) noexcept {
    for (int i = 0; i < 3; ++i) {
      o[i] = static_cast<float>(apex[i]);
      for (int j = 0; j < 3; ++j) f[i][j] = static_cast<float>(frame(i, j));
    }
  }
  void worldDirection(float ux, float uy, float uz, float& x, float& y, float& z) const noexcept {
    x = f[0][0] * ux + f[0][1] * uy + f[0][2] * uz;
    y = f[1][0] * ux + f[1][1] * uy + f[1][2] * uz;
    z = f[2][0] * ux + f[2][1] * uy + f[2][2] * uz;
  }
  Slope slope() const noexcept { return {f[2][0], f[2][1], f[2][2]}; }
};

}  // namespace

namespace detail {

struct VisibilityBuffers {
  // Per region (padded to whole vectors): whether its sphere meets the sector (the cull, before
  // compaction into slots). 64-bit, like the cull's arithmetic, so that its loop vectorises.
  std::vector<std::uint64_t> meets;
  // Per candidate region ("slot"), in ascending region order.
  std::vector<std::uint32_t> region;       // slot -> region index
  std::vector<float> cx, cy, cz, q;        // centre in the camera frame, |c|² - ρ²
  std::vector<double> wx, wy, wz;          // unit direction to the centre (camera frame)
  std::vector<double> cos_disc, sin_disc;  // angular radius; cos < -1 marks "apex inside"
  std::vector<std::uint32_t> count;        // rays that see the slot
  std::vector<std::uint32_t> tile_slots;   // slots whose disc meets the current tile
  std::vector<std::uint8_t> overlap;       // [slot * tiles + tile]: the disc meets the tile
  std::vector<std::uint8_t> tile_any;      // [tile]: some disc meets the tile
  std::vector<std::uint32_t> tiles;        // the tiles some disc meets, ascending
  std::vector<std::uint64_t> slot_bits;    // the AVX-512 loops' overlap and tile_any, as bits
  std::vector<std::uint64_t> tile_bits;
  // Per ray that enters a sphere, in bundle order (tile by tile): the first-stage list. Padded
  // by one tile, so that a packet can always be loaded whole (lanes past the end are masked).
  std::vector<float> dx, dy, dz;       // world direction
  std::vector<float> t_first, t_last;  // nearest and farthest entry
  std::vector<float> answers;          // tfar as Embree left it (-inf: blocked)
  std::vector<std::uint32_t> index;    // bundle index
  std::vector<std::uint32_t> meta;     // slot of the nearest entry << 1 | enters another
  // Per second-stage ray: its place in the first-stage list, and the ray.
  std::vector<std::uint32_t> list;
  std::vector<float> second_dx, second_dy, second_dz, second_tnear, second_tfar;
  PacketBuffers packets;

  VisibilityBuffers(std::size_t regions, std::size_t padded_regions, std::size_t rays) {
    meets.resize(padded_regions);
    for (auto* v : {&count, &tile_slots}) v->resize(regions);
    region.resize(padded_regions);
    for (auto* v : {&cx, &cy, &cz, &q}) v->resize(regions);
    for (auto* v : {&wx, &wy, &wz, &cos_disc, &sin_disc}) v->resize(regions);
    overlap.resize(regions * (rays / kTile));
    tile_any.resize(rays / kTile);
    tiles.resize(rays / kTile);
    const std::size_t words = (rays / kTile + 63) / 64;
    slot_bits.resize(regions * words);
    tile_bits.resize(words);
    for (auto* v : {&dx, &dy, &dz, &t_first, &t_last, &answers}) v->resize(rays + kTile);
    for (auto* v : {&index, &meta}) v->resize(rays + kTile);
    list.resize(rays + kTile);
    for (auto* v : {&second_dx, &second_dy, &second_dz, &second_tnear, &second_tfar})
      v->resize(rays);
  }

  std::size_t capacity() const noexcept {
    std::size_t c = overlap.capacity() + meets.capacity() + tile_any.capacity() +
                    slot_bits.capacity() + tile_bits.capacity();
    for (const auto* v : {&region, &count, &tile_slots, &tiles, &index, &meta, &list})
      c += v->capacity();
    for (const auto* v : {&cx, &cy, &cz, &q, &dx, &dy, &dz, &t_first, &t_last, &answers, &second_dx,
                          &second_dy, &second_dz, &second_tnear, &second_tfar})
      c += v->capacity();
    for (const auto* v : {&wx, &wy, &wz, &cos_disc, &sin_disc}) c += v->capacity();
    return c;
  }
};

void VisibilityBuffersDeleter::operator()(VisibilityBuffers* buffers) const noexcept {
  delete buffers;
}

bool cpuHasAvx512() noexcept {
#if PRIVMAP_X86
  __builtin_cpu_init();  // in case this runs before the constructors that would have done it
  return __builtin_cpu_supports("avx512f");  // also checks that the OS saves the ZMM state
#else
  return false;
#endif
}

void allowAvx512(bool allow) noexcept { avx512_allowed.store(allow, std::memory_order_relaxed); }

}  // namespace detail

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
    traceList(rtc, tracing, c.intersect, *buffers, c.origin, batch.dx.data() + c.first,
              batch.dy.data() + c.first, batch.dz.data() + c.first, batch.tnear.data() + c.first,
              batch.tfar.data() + c.first, c.count, answers.data());
    std::size_t n = 0;  // first-hit: a hit; any-hit: blocked
    for (std::size_t i = 0; i < c.count; ++i)
      n += c.intersect ? answers[i] < kInfF : answers[i] < 0.0f;
    hits += n;
  }
  scene.device().throwIfError();
  return hits;
}

VisibilityKernel::Workspace::Workspace(
    std::unique_ptr<detail::VisibilityBuffers, detail::VisibilityBuffersDeleter> b)
    : buffers_(std::move(b)) {}

std::size_t VisibilityKernel::Workspace::capacity() const noexcept { return buffers_->capacity(); }

VisibilityKernel::VisibilityKernel(RegionSpheres regions, double half_angle, double range,
                                   const VisibilitySettings& settings,
                                   std::shared_ptr<const OccluderScene> occluders)
    : regions_(std::move(regions)),
      half_angle_(half_angle),
      cos_half_(std::cos(half_angle)),
      sin_half_(std::sin(half_angle)),
      range_(range),
      settings_(settings),
      bundle_(std::max<std::size_t>(settings.rays, 1),
              half_angle > 0.0 && half_angle < std::numbers::pi ? half_angle : 1.0),
      occluders_(std::move(occluders)) {
  if (settings.rays == 0) throw std::invalid_argument("visibility: the ray count must be >= 1");
  if (!(half_angle > 0.0 && half_angle <= std::numbers::pi / 2)) {
    throw std::invalid_argument("visibility: the cone half-angle must be in (0, pi/2], got " +
                                std::to_string(half_angle));
  }
  if (!(range > 0.0) || !std::isfinite(range)) {
    throw std::invalid_argument("visibility: the camera range must be positive and finite");
  }
  const std::size_t n = regions_.size();
  if (regions_.y.size() != n || regions_.z.size() != n || regions_.r.size() != n) {
    throw std::invalid_argument("visibility: region arrays differ in length");
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (!regions_.center(i).allFinite() || !(regions_.r[i] >= 0.0) ||
        !std::isfinite(regions_.r[i])) {
      throw std::invalid_argument("visibility: region " + std::to_string(i) +
                                  " has a non-finite centre or a bad radius");
    }
  }
  if (n > std::numeric_limits<std::uint32_t>::max() / 2) {
    throw std::invalid_argument("visibility: too many regions");
  }
  cull_regions_ = regions_;
  while (cull_regions_.size() % kCullWidth != 0) cull_regions_.add(Eigen::Vector3d::Zero(), 0.0);
  avx512_ = detail::cpuHasAvx512() && avx512_allowed.load(std::memory_order_relaxed);
}

VisibilityKernel::Workspace VisibilityKernel::makeWorkspace() const {
  return Workspace(std::unique_ptr<detail::VisibilityBuffers, detail::VisibilityBuffersDeleter>(
      new detail::VisibilityBuffers(regions_.size(), cull_regions_.size(), bundle_.paddedSize())));
}

PoseVisibility VisibilityKernel::makeResult() const {
  PoseVisibility out;
  out.seen.reserve(regions_.size());
  out.rays_seen.reserve(regions_.size());
  return out;
}

void VisibilityKernel::evaluate(const Eigen::Vector3d& apex, const Eigen::Matrix3d& camera_frame,
                                Workspace& ws, PoseVisibility& out) const noexcept {
  const NoRecord none;
  run(apex, camera_frame, ws, out, none);
}

void VisibilityKernel::evaluateRecorded(const Eigen::Vector3d& apex,
                                        const Eigen::Matrix3d& camera_frame, Workspace& ws,
                                        PoseVisibility& out, RayBatch& record) const {
  const Record recorder{record};
  run(apex, camera_frame, ws, out, recorder);
}

namespace {

// The exact cull over every region: meets[i] = whether sphere i meets the sector. Branch-free
// (ballMeetsSector picks its case with bitwise logic), so it vectorises over the regions; the
// same arithmetic as sphereMeetsSector, lane by lane, so the same answer bit for bit.
// The arrays are padded to whole vectors (kCullWidth), so n is a multiple of it.
[[gnu::target_clones("avx512f", "avx2", "default")]] void cullRegions(
    const double* __restrict x, const double* __restrict y, const double* __restrict z,
    const double* __restrict r, std::size_t n, double px, double py, double pz, double ax,
    double ay, double az, const detail::SectorConstants k,
    std::uint64_t* __restrict meets) noexcept {
  for (std::size_t i = 0; i < n; ++i) {
    const auto m = detail::meridian(x[i] - px, y[i] - py, z[i] - pz, ax, ay, az);
    meets[i] = detail::ballMeetsSector(m, k, r[i]);
  }
}

// overlap[s * tiles + t] = whether slot s's angular disc meets tile t's bounding cone:
// angle(tile axis, disc axis) <= disc radius + tile radius; any[t] = whether some slot's does.
// Vectorised over the tiles.
[[gnu::target_clones("avx512f", "avx2", "default")]] void tileOverlaps(
    const RayBundle::TileBounds& tiles, std::size_t tile_count, std::size_t slots, const double* wx,
    const double* wy, const double* wz, const double* cos_disc, const double* sin_disc,
    std::uint8_t* __restrict overlap, std::uint8_t* __restrict any) noexcept {
  const double* __restrict ax = tiles.x.data();
  const double* __restrict ay = tiles.y.data();
  const double* __restrict az = tiles.z.data();
  const double* __restrict cg = tiles.cos_half.data();
  const double* __restrict sg = tiles.sin_half.data();
  for (std::size_t t = 0; t < tile_count; ++t) any[t] = 0;
  for (std::size_t s = 0; s < slots; ++s) {
    std::uint8_t* __restrict row = overlap + s * tile_count;
    const double x = wx[s], y = wy[s], z = wz[s], c = cos_disc[s], sn = sin_disc[s];
    const bool everywhere = c < -1.0;  // the apex is inside the sphere
    for (std::size_t t = 0; t < tile_count; ++t) {
      const double cos_sum = c * cg[t] - sn * sg[t];
      const double dot = ax[t] * x + ay[t] * y + az[t] * z;
      row[t] = everywhere | (dot >= cos_sum);
      any[t] |= row[t];
    }
  }
}

// One pose's tile loop: the bundle (camera frame); the tiles to visit and the slots to solve in
// each, as tileOverlaps found them (the portable loops read a tile list and overlap bytes, the
// AVX-512 loop the same as bits, 64 tiles a word); the slots' spheres; the pose.
struct TileJob {
  const float* ux;
  const float* uy;
  const float* uz;
  std::size_t rays;            // bundle size: lanes at or past it are padding
  const std::uint32_t* tiles;  // portable: the tiles to visit, ascending
  std::size_t tile_n;
  const std::uint8_t* overlap;     // portable: [slot * tile_count + tile]
  const std::uint64_t* tile_bits;  // AVX-512: the tiles to visit
  const std::uint64_t* slot_bits;  // AVX-512: [slot * tile_words + word]
  std::size_t tile_words;
  std::size_t tile_count;
  std::size_t slots;
  const float* cx;
  const float* cy;
  const float* cz;
  const float* q;
  FloatPose pose;
  Slope slope;
  Reach reach;
  std::uint32_t* tile_slots;
};

// The slots whose disc meets tile t, ascending.
[[gnu::always_inline]] inline std::size_t slotsOfTile(const TileJob& job, std::size_t t) noexcept {
  std::size_t n = 0;
  for (std::size_t s = 0; s < job.slots; ++s) {
    job.tile_slots[n] = static_cast<std::uint32_t>(s);
    n += job.overlap[s * job.tile_count + t];
  }
  return n;
}

// The first-stage list: every ray that enters a sphere (before the range and the floor), in
// bundle order, with its world direction, its nearest and farthest entries, the slot of the
// nearest and whether it enters another sphere too. Returns the list's length (the arrays are
// padded by a tile: a whole tile may be written past it). The hottest loop of the kernel,
// compiled for the widest vectors the CPU has (the answers are the same bits on every path:
// IEEE arithmetic, no FMA contraction, a correctly rounded sqrt). Each tile's lanes are solved
// as vectors; a tile all of whose rays enter (the common case) is appended as vectors too, others
// lane by lane without a branch.
[[gnu::target_clones("avx512f", "avx2", "default")]] std::size_t listEntries(
    const TileJob& job, float* __restrict dx, float* __restrict dy, float* __restrict dz,
    float* __restrict t_first, float* __restrict t_last, std::uint32_t* __restrict index,
    std::uint32_t* __restrict meta) noexcept {
  const float* __restrict cxs = job.cx;
  const float* __restrict cys = job.cy;
  const float* __restrict czs = job.cz;
  const float* __restrict qs = job.q;
  const FloatPose pose = job.pose;
  const Slope slope = job.slope;
  const Reach reach = job.reach;
  std::size_t n = 0;
  for (std::size_t k = 0; k < job.tile_n; ++k) {
    const std::size_t t = job.tiles[k];
    const std::size_t count = slotsOfTile(job, t);
    const std::uint32_t base = static_cast<std::uint32_t>(t * kTile);
    const float* __restrict tx = job.ux + base;
    const float* __restrict ty = job.uy + base;
    const float* __restrict tz = job.uz + base;
    alignas(64) float down[kTile], tf[kTile], tl[kTile];
    alignas(64) std::uint32_t first[kTile], entries[kTile];
    PRIVMAP_LANES for (std::size_t l = 0; l < kTile; ++l) {
      down[l] = slope.of(tx[l], ty[l], tz[l]);
      tf[l] = kInfF;
      tl[l] = 0.0f;
      first[l] = 0;
      entries[l] = 0;
    }
    for (std::size_t i = 0; i < count; ++i) {
      const std::uint32_t s = job.tile_slots[i];
      const float cx = cxs[s], cy = cys[s], cz = czs[s], q = qs[s];
      PRIVMAP_LANES for (std::size_t l = 0; l < kTile; ++l) {
        float te;
        const bool ok = sphereEntry(tx[l], ty[l], tz[l], cx, cy, cz, q, reach, down[l], te);
        const bool nearer = ok & (te < tf[l]);
        tf[l] = nearer ? te : tf[l];
        first[l] = nearer ? s : first[l];
        tl[l] = ok & (te > tl[l]) ? te : tl[l];
        entries[l] += ok;
      }
    }
    std::uint32_t entering = 0;
    PRIVMAP_LANES for (std::size_t l = 0; l < kTile; ++l) {
      entries[l] = base + l < job.rays ? entries[l] : 0;  // padding lanes
      entering += entries[l] > 0;
    }
    if (entering == 0) continue;
    float* __restrict ox = dx + n;
    float* __restrict oy = dy + n;
    float* __restrict oz = dz + n;
    float* __restrict ot = t_first + n;
    float* __restrict ol = t_last + n;
    std::uint32_t* __restrict oi = index + n;
    std::uint32_t* __restrict om = meta + n;
    if (entering == kTile) {
      PRIVMAP_LANES for (std::size_t l = 0; l < kTile; ++l) {
        pose.worldDirection(tx[l], ty[l], tz[l], ox[l], oy[l], oz[l]);
        ot[l] = tf[l];
        ol[l] = tl[l];
        oi[l] = base + static_cast<std::uint32_t>(l);
        om[l] = first[l] << 1 | (entries[l] > 1);
      }
    } else {
      alignas(64) float wx[kTile], wy[kTile], wz[kTile];
      PRIVMAP_LANES for (std::size_t l = 0; l < kTile; ++l)
          pose.worldDirection(tx[l], ty[l], tz[l], wx[l], wy[l], wz[l]);
      std::size_t m = 0;
      PRIVMAP_LANES for (std::size_t l = 0; l < kTile; ++l) {
        ox[m] = wx[l];
        oy[m] = wy[l];
        oz[m] = wz[l];
        ot[m] = tf[l];
        ol[m] = tl[l];
        oi[m] = base + static_cast<std::uint32_t>(l);
        om[m] = first[l] << 1 | (entries[l] > 1);
        m += entries[l] > 0;
      }
    }
    n += entering;
  }
  return n;
}

#if PRIVMAP_X86
// cullRegions and the compaction into slots in AVX-512, 8 regions a vector: the verdicts stay in
// a lane mask, and the indices of the regions that meet the sector are compressed into `region`
// (which has room for 8 past the last region). The arithmetic is meridian's and
// ballMeetsSector's, operation by operation in the same order, so the verdicts are the same bits.
// n: the padded count (a multiple of 8); real: the regions, the rest are padding. Returns the
// slots.
[[gnu::target("avx512f,popcnt")]] std::size_t cullRegionsAvx512(
    const double* __restrict x, const double* __restrict y, const double* __restrict z,
    const double* __restrict r, std::size_t n, std::size_t real, double px, double py, double pz,
    double ax, double ay, double az, const detail::SectorConstants k,
    std::uint32_t* __restrict region) noexcept {
  const __m512d zero = _mm512_setzero_pd();
  const __m512i sign = _mm512_set1_epi64(static_cast<long long>(0x8000000000000000ull));
  const __m512d vpx = _mm512_set1_pd(px), vpy = _mm512_set1_pd(py), vpz = _mm512_set1_pd(pz);
  const __m512d ux = _mm512_set1_pd(ax), uy = _mm512_set1_pd(ay), uz = _mm512_set1_pd(az);
  const __m512d sin_half = _mm512_set1_pd(k.sin_half), cos_half = _mm512_set1_pd(k.cos_half);
  const __m512d range = _mm512_set1_pd(k.range);
  const __m512d two_range = _mm512_set1_pd(2.0 * k.range);
  const __m512d range2 = _mm512_set1_pd(k.range * k.range);
  const __m512i lanes = _mm512_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7, 0, 0, 0, 0, 0, 0, 0, 0);
  std::size_t slots = 0;
  for (std::size_t i = 0; i < n; i += kCullWidth) {
    // meridian
    const __m512d vx = _mm512_sub_pd(_mm512_loadu_pd(x + i), vpx);
    const __m512d vy = _mm512_sub_pd(_mm512_loadu_pd(y + i), vpy);
    const __m512d vz = _mm512_sub_pd(_mm512_loadu_pd(z + i), vpz);
    const __m512d cx = _mm512_sub_pd(_mm512_mul_pd(vy, uz), _mm512_mul_pd(vz, uy));
    const __m512d cy = _mm512_sub_pd(_mm512_mul_pd(vz, ux), _mm512_mul_pd(vx, uz));
    const __m512d cz = _mm512_sub_pd(_mm512_mul_pd(vx, uy), _mm512_mul_pd(vy, ux));
    const __m512d along = _mm512_add_pd(_mm512_add_pd(_mm512_mul_pd(vx, ux), _mm512_mul_pd(vy, uy)),
                                        _mm512_mul_pd(vz, uz));
    const __m512d across = _mm512_maskz_sqrt_pd(
        0xff, _mm512_add_pd(_mm512_add_pd(_mm512_mul_pd(cx, cx), _mm512_mul_pd(cy, cy)),
                            _mm512_mul_pd(cz, cz)));
    const __m512d dist2 = _mm512_add_pd(_mm512_add_pd(_mm512_mul_pd(vx, vx), _mm512_mul_pd(vy, vy)),
                                        _mm512_mul_pd(vz, vz));
    // ballMeetsSector
    const __m512d rho = _mm512_loadu_pd(r + i);
    const __m512d s =
        _mm512_sub_pd(_mm512_mul_pd(along, sin_half), _mm512_mul_pd(across, cos_half));
    const __m512d t =
        _mm512_add_pd(_mm512_mul_pd(along, cos_half), _mm512_mul_pd(across, sin_half));
    const __m512d reach = _mm512_add_pd(range, rho);
    const __m512d rho2 = _mm512_mul_pd(rho, rho);
    const __m512d rim2 = _mm512_add_pd(_mm512_sub_pd(dist2, _mm512_mul_pd(two_range, t)), range2);
    const __m512d minus_s = _mm512_castsi512_pd(_mm512_xor_si512(_mm512_castpd_si512(s), sign));
    const __mmask8 in_angle = _mm512_cmp_pd_mask(dist2, _mm512_mul_pd(reach, reach), _CMP_LE_OQ);
    const __mmask8 by_apex = _mm512_cmp_pd_mask(t, zero, _CMP_LE_OQ);
    const __mmask8 by_rim =
        static_cast<__mmask8>(~by_apex & _mm512_cmp_pd_mask(t, range, _CMP_GE_OQ));
    const __mmask8 by_edge = static_cast<__mmask8>(~by_apex & ~by_rim);
    const __mmask8 off_angle = (by_apex & _mm512_cmp_pd_mask(dist2, rho2, _CMP_LE_OQ)) |
                               (by_rim & _mm512_cmp_pd_mask(rim2, rho2, _CMP_LE_OQ)) |
                               (by_edge & _mm512_cmp_pd_mask(minus_s, rho, _CMP_LE_OQ));
    const __mmask8 inside = _mm512_cmp_pd_mask(s, zero, _CMP_GE_OQ);
    __mmask8 meets = static_cast<__mmask8>((inside & in_angle) | (~inside & off_angle));
    if (i + kCullWidth > real)  // padding lanes
      meets &= static_cast<__mmask8>((1u << (real - i)) - 1u);
    const __m512i index = _mm512_add_epi32(_mm512_set1_epi32(static_cast<int>(i)), lanes);
    _mm512_mask_storeu_epi32(region + slots, 0xff,  // the 8 low lanes
                             _mm512_maskz_compress_epi32(meets, index));
    slots += static_cast<std::size_t>(__builtin_popcount(meets));
  }
  return slots;
}

// tileOverlaps in AVX-512, the verdicts as bits (tile t = bit t % 64 of word t / 64):
// slot_bits[s * words + w] for slot s, and tile_bits[w] for any slot. Same arithmetic, same
// order, so the same verdicts.
[[gnu::target("avx512f")]] void tileOverlapsAvx512(
    const RayBundle::TileBounds& tiles, std::size_t tile_count, std::size_t slots, const double* wx,
    const double* wy, const double* wz, const double* cos_disc, const double* sin_disc,
    std::uint64_t* __restrict slot_bits, std::uint64_t* __restrict tile_bits) noexcept {
  const std::size_t words = (tile_count + 63) / 64;
  for (std::size_t w = 0; w < words; ++w) tile_bits[w] = 0;
  for (std::size_t s = 0; s < slots; ++s) {
    const __m512d x = _mm512_set1_pd(wx[s]), y = _mm512_set1_pd(wy[s]), z = _mm512_set1_pd(wz[s]);
    const __m512d c = _mm512_set1_pd(cos_disc[s]), sn = _mm512_set1_pd(sin_disc[s]);
    const bool everywhere = cos_disc[s] < -1.0;  // the apex is inside the sphere
    for (std::size_t w = 0; w < words; ++w) {
      std::uint64_t bits = 0;
      for (std::size_t j = 0; j < 64 && w * 64 + j < tile_count; j += 8) {
        const std::size_t t = w * 64 + j;
        const __mmask8 live =
            static_cast<__mmask8>(tile_count - t >= 8 ? 0xffu : (1u << (tile_count - t)) - 1u);
        const __m512d cg = _mm512_maskz_loadu_pd(live, tiles.cos_half.data() + t);
        const __m512d sg = _mm512_maskz_loadu_pd(live, tiles.sin_half.data() + t);
        const __m512d cos_sum = _mm512_sub_pd(_mm512_mul_pd(c, cg), _mm512_mul_pd(sn, sg));
        const __m512d dot = _mm512_add_pd(
            _mm512_add_pd(_mm512_mul_pd(_mm512_maskz_loadu_pd(live, tiles.x.data() + t), x),
                          _mm512_mul_pd(_mm512_maskz_loadu_pd(live, tiles.y.data() + t), y)),
            _mm512_mul_pd(_mm512_maskz_loadu_pd(live, tiles.z.data() + t), z));
        const __mmask8 meets =
            everywhere ? live : _mm512_mask_cmp_pd_mask(live, dot, cos_sum, _CMP_GE_OQ);
        bits |= static_cast<std::uint64_t>(meets) << j;
      }
      slot_bits[s * words + w] = bits;
      tile_bits[w] |= bits;
    }
  }
}

// listEntries written out in AVX-512 (one tile = one vector of 16 lanes): lane masks instead of
// per-lane flags, and compress to append the entering lanes of a tile. The arithmetic is
// sphereEntry's and Slope's and FloatPose's, operation by operation in the same order (IEEE
// single precision, no FMA, correctly rounded sqrt; a ? b : c as a masked move), so every lane
// gets the bits the portable loop gets; only the bookkeeping differs.
[[gnu::target("avx512f,popcnt")]] std::size_t listEntriesAvx512(
    const TileJob& job, float* __restrict dx, float* __restrict dy, float* __restrict dz,
    float* __restrict t_first, float* __restrict t_last, std::uint32_t* __restrict index,
    std::uint32_t* __restrict meta) noexcept {
  const __m512 zero = _mm512_setzero_ps();
  const __m512 inf = _mm512_set1_ps(kInfF);
  const __m512i sign = _mm512_set1_epi32(static_cast<int>(0x80000000u));
  const __m512 range = _mm512_set1_ps(job.reach.range);
  const __m512 above = _mm512_set1_ps(job.reach.above);
  const __m512 r0 = _mm512_set1_ps(job.slope.r0);
  const __m512 r1 = _mm512_set1_ps(job.slope.r1);
  const __m512 r2 = _mm512_set1_ps(job.slope.r2);
  __m512 f[3][3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) f[i][j] = _mm512_set1_ps(job.pose.f[i][j]);
  const __m512i lanes = _mm512_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15);
  const __m512i one = _mm512_set1_epi32(1);
  const std::size_t slots = job.slots;
  const std::size_t words = job.tile_words;
  std::size_t n = 0;
  for (std::size_t w = 0; w < words; ++w) {
    for (std::uint64_t visit = job.tile_bits[w]; visit != 0; visit &= visit - 1) {
      const std::size_t bit = static_cast<std::size_t>(__builtin_ctzll(visit));
      const std::size_t t = w * 64 + bit;
      const std::size_t base = t * kTile;
      const __m512 ux = _mm512_loadu_ps(job.ux + base);
      const __m512 uy = _mm512_loadu_ps(job.uy + base);
      const __m512 uz = _mm512_loadu_ps(job.uz + base);
      // Slope::of: down = -(r0 ux + r1 uy + r2 uz), then down > 0 ? down : 0.
      __m512 down = _mm512_castsi512_ps(_mm512_xor_si512(
          _mm512_castps_si512(_mm512_add_ps(
              _mm512_add_ps(_mm512_mul_ps(r0, ux), _mm512_mul_ps(r1, uy)), _mm512_mul_ps(r2, uz))),
          sign));
      down = _mm512_maskz_mov_ps(_mm512_cmp_ps_mask(down, zero, _CMP_GT_OQ), down);
      __m512 tf = inf, tl = zero;
      __m512i first = _mm512_setzero_si512();
      __mmask16 any = 0, multiple = 0;
      for (std::size_t s = 0; s < slots; ++s) {
        if (((job.slot_bits[s * words + w] >> bit) & 1u) == 0) continue;
        const float qs = job.q[s];
        const __m512 cx = _mm512_set1_ps(job.cx[s]);
        const __m512 cy = _mm512_set1_ps(job.cy[s]);
        const __m512 cz = _mm512_set1_ps(job.cz[s]);
        const __m512 q = _mm512_set1_ps(qs);
        // sphereEntry
        const __m512 b = _mm512_add_ps(_mm512_add_ps(_mm512_mul_ps(ux, cx), _mm512_mul_ps(uy, cy)),
                                       _mm512_mul_ps(uz, cz));
        const __m512 disc = _mm512_sub_ps(_mm512_mul_ps(b, b), q);
        // sqrt(disc > 0 ? disc : 0), as sqrt(+0) = +0.
        const __m512 root = _mm512_maskz_sqrt_ps(_mm512_cmp_ps_mask(disc, zero, _CMP_GT_OQ), disc);
        const bool inside = qs <= 0.0f;
        const __m512 te = inside ? zero : _mm512_sub_ps(b, root);
        const __mmask16 enters =
            inside ? static_cast<__mmask16>(0xffff)
                   : static_cast<__mmask16>(_mm512_cmp_ps_mask(b, zero, _CMP_GT_OQ) &
                                            _mm512_cmp_ps_mask(disc, zero, _CMP_GE_OQ));
        const __mmask16 ok = enters & _mm512_cmp_ps_mask(te, range, _CMP_LT_OQ) &
                             _mm512_cmp_ps_mask(_mm512_mul_ps(te, down), above, _CMP_LE_OQ);
        const __mmask16 nearer = ok & _mm512_cmp_ps_mask(te, tf, _CMP_LT_OQ);
        tf = _mm512_mask_mov_ps(tf, nearer, te);
        first = _mm512_mask_mov_epi32(first, nearer, _mm512_set1_epi32(static_cast<int>(s)));
        tl = _mm512_mask_mov_ps(tl, ok & _mm512_cmp_ps_mask(te, tl, _CMP_GT_OQ), te);
        multiple |= any & ok;
        any |= ok;
      }
      if (base + kTile > job.rays)  // padding lanes of the last tile
        any &= static_cast<__mmask16>((1u << (job.rays - base)) - 1u);
      if (any == 0) continue;
      multiple &= any;
      // FloatPose::worldDirection
      __m512 w[3];
      for (int i = 0; i < 3; ++i)
        w[i] = _mm512_add_ps(_mm512_add_ps(_mm512_mul_ps(f[i][0], ux), _mm512_mul_ps(f[i][1], uy)),
                             _mm512_mul_ps(f[i][2], uz));
      const __m512i mk = _mm512_or_si512(_mm512_add_epi32(first, first),  // slot << 1 | multiple
                                         _mm512_maskz_mov_epi32(multiple, one));
      const __m512i idx = _mm512_add_epi32(_mm512_set1_epi32(static_cast<int>(base)), lanes);
      // Compress in registers, then a whole-vector store (the list is padded by a tile).
      _mm512_storeu_ps(dx + n, _mm512_maskz_compress_ps(any, w[0]));
      _mm512_storeu_ps(dy + n, _mm512_maskz_compress_ps(any, w[1]));
      _mm512_storeu_ps(dz + n, _mm512_maskz_compress_ps(any, w[2]));
      _mm512_storeu_ps(t_first + n, _mm512_maskz_compress_ps(any, tf));
      _mm512_storeu_ps(t_last + n, _mm512_maskz_compress_ps(any, tl));
      _mm512_storeu_si512(index + n, _mm512_maskz_compress_epi32(any, idx));
      _mm512_storeu_si512(meta + n, _mm512_maskz_compress_epi32(any, mk));
      n += static_cast<std::size_t>(__builtin_popcount(any));
    }
  }
  return n;
}
#endif

// Without occlusion every entry counts: count[s] += the rays entering slot s, and the rays
// entering some slot are returned.
[[gnu::target_clones("avx512f", "avx2", "default")]] std::uint32_t countEntries(
    const TileJob& job, std::uint32_t* __restrict counts) noexcept {
  const float* __restrict cxs = job.cx;
  const float* __restrict cys = job.cy;
  const float* __restrict czs = job.cz;
  const float* __restrict qs = job.q;
  const Slope slope = job.slope;
  const Reach reach = job.reach;
  std::uint32_t exposed = 0;
  for (std::size_t k = 0; k < job.tile_n; ++k) {
    const std::size_t t = job.tiles[k];
    const std::size_t count = slotsOfTile(job, t);
    const std::size_t base = t * kTile;
    const float* __restrict tx = job.ux + base;
    const float* __restrict ty = job.uy + base;
    const float* __restrict tz = job.uz + base;
    alignas(64) float down[kTile];
    alignas(64) std::uint32_t live[kTile], entries[kTile];
    PRIVMAP_LANES for (std::size_t l = 0; l < kTile; ++l) {
      down[l] = slope.of(tx[l], ty[l], tz[l]);
      live[l] = base + l < job.rays;  // 0 on padding lanes
      entries[l] = 0;
    }
    for (std::size_t i = 0; i < count; ++i) {
      const std::uint32_t s = job.tile_slots[i];
      const float cx = cxs[s], cy = cys[s], cz = czs[s], q = qs[s];
      std::uint32_t seen = 0;
      PRIVMAP_LANES for (std::size_t l = 0; l < kTile; ++l) {
        float te;
        const bool ok = sphereEntry(tx[l], ty[l], tz[l], cx, cy, cz, q, reach, down[l], te);
        entries[l] += ok & live[l];
        seen += ok & live[l];
      }
      counts[s] += seen;
    }
    PRIVMAP_LANES for (std::size_t l = 0; l < kTile; ++l) exposed += entries[l] > 0;
  }
  return exposed;
}

// The first stage's answers, tallied: a clear ray (not blocked, or entering at the apex, whatever
// Embree says) sees its nearest slot, and one that enters another sphere too joins the second
// stage (its place in the list is appended to `second`). Returns the clear rays. In blocks of
// 16 list places: the arrays are padded by a tile, and places past the end are masked off.
struct FirstStage {
  const float* answers;  // what Embree left in tfar (-inf: blocked)
  const float* t_first;
  const std::uint32_t* meta;
  std::size_t n;
  std::uint32_t* count;   // per slot
  std::uint32_t* second;  // the second stage's places in the list
};

// Branch-free except for the rare block that mixes slots or holds a ray for the second stage.
[[gnu::target_clones("avx512f", "avx2", "default")]] std::uint32_t tallyFirstStage(
    const FirstStage& f, std::size_t& second) noexcept {
  const float* __restrict answers = f.answers;
  const float* __restrict tf = f.t_first;
  const std::uint32_t* __restrict meta = f.meta;
  std::uint32_t* __restrict count = f.count;
  std::uint32_t* __restrict list = f.second;
  std::uint32_t exposed = 0;
  std::size_t listed = 0;
  for (std::size_t base = 0; base < f.n; base += kTile) {
    const std::size_t m = std::min(kTile, f.n - base);
    alignas(64) std::uint32_t clear[kTile];
    std::uint32_t clear_n = 0, multiple = 0, mixed = 0;
    const std::uint32_t slot0 = meta[base] >> 1;
    PRIVMAP_LANES for (std::size_t k = 0; k < kTile; ++k) {
      const std::uint32_t live = k < m;
      const std::uint32_t mk = meta[base + k];
      const std::uint32_t blocked = (answers[base + k] < 0.0f) & (tf[base + k] > 0.0f);
      const std::uint32_t c = live & (blocked ^ 1u);
      clear[k] = c;
      clear_n += c;
      multiple |= c & mk;
      mixed |= live & ((mk >> 1) != slot0);
    }
    exposed += clear_n;
    if (mixed == 0) {
      count[slot0] += clear_n;
    } else {
      for (std::size_t k = 0; k < m; ++k) count[meta[base + k] >> 1] += clear[k];
    }
    if (multiple != 0) {
      for (std::size_t k = 0; k < m; ++k) {
        list[listed] = static_cast<std::uint32_t>(base + k);
        listed += clear[k] & meta[base + k];
      }
    }
  }
  second = listed;
  return exposed;
}

#if PRIVMAP_X86
// tallyFirstStage in AVX-512 lane masks.
[[gnu::target("avx512f,popcnt")]] std::uint32_t tallyFirstStageAvx512(
    const FirstStage& f, std::size_t& second) noexcept {
  const float* __restrict answers = f.answers;
  const float* __restrict tf = f.t_first;
  const std::uint32_t* __restrict meta = f.meta;
  std::uint32_t* __restrict count = f.count;
  std::uint32_t* __restrict list = f.second;
  const __m512 zero = _mm512_setzero_ps();
  const __m512i one = _mm512_set1_epi32(1);
  const __m512i even = _mm512_set1_epi32(~1);
  const __m512i lanes = _mm512_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15);
  std::uint32_t exposed = 0;
  std::size_t listed = 0;
  for (std::size_t base = 0; base < f.n; base += kTile) {
    const std::size_t m = std::min(kTile, f.n - base);
    const __mmask16 live = static_cast<__mmask16>(m == kTile ? 0xffffu : (1u << m) - 1u);
    const __m512i mk = _mm512_loadu_si512(meta + base);
    const __mmask16 blocked =
        _mm512_cmp_ps_mask(_mm512_loadu_ps(answers + base), zero, _CMP_LT_OQ) &
        _mm512_cmp_ps_mask(_mm512_loadu_ps(tf + base), zero, _CMP_GT_OQ);
    const __mmask16 clear = live & static_cast<__mmask16>(~blocked);
    const std::uint32_t clear_n = static_cast<std::uint32_t>(__builtin_popcount(clear));
    exposed += clear_n;
    // Per slot in the block (usually one, the first lane's): its clear rays.
    const __m512i slot2 = _mm512_and_si512(mk, even);  // slot << 1
    const std::uint32_t slot0 = meta[base] >> 1;
    const __mmask16 same0 =
        _mm512_mask_cmpeq_epi32_mask(live, slot2, _mm512_set1_epi32(static_cast<int>(slot0 << 1)));
    count[slot0] += static_cast<std::uint32_t>(__builtin_popcount(clear & same0));
    for (__mmask16 rest = live & static_cast<__mmask16>(~same0); rest != 0;) {
      const std::uint32_t slot = meta[base + static_cast<std::size_t>(__builtin_ctz(rest))] >> 1;
      const __mmask16 same =
          _mm512_mask_cmpeq_epi32_mask(rest, slot2, _mm512_set1_epi32(static_cast<int>(slot << 1)));
      count[slot] += static_cast<std::uint32_t>(__builtin_popcount(clear & same));
      rest &= static_cast<__mmask16>(~same);
    }
    const __mmask16 multiple = _mm512_mask_test_epi32_mask(clear, mk, one);
    if (multiple != 0) {
      const __m512i place = _mm512_add_epi32(_mm512_set1_epi32(static_cast<int>(base)), lanes);
      _mm512_storeu_si512(list + listed, _mm512_maskz_compress_epi32(multiple, place));
      listed += static_cast<std::size_t>(__builtin_popcount(multiple));
    }
  }
  second = listed;
  return exposed;
}
#endif

// Fills slot s of the buffers for region r seen from the pose.
inline void prepareSlot(detail::VisibilityBuffers& b, std::size_t s, std::uint32_t r,
                        const RegionSpheres& regions, const Eigen::Vector3d& apex,
                        const Eigen::Matrix3d& frame) noexcept {
  const Eigen::Vector3d v(regions.x[r] - apex.x(), regions.y[r] - apex.y(),
                          regions.z[r] - apex.z());
  const Eigen::Vector3d c = frame.transpose() * v;
  const double rho = regions.r[r];
  const double d2 = c.squaredNorm();
  const double q = d2 - rho * rho;
  b.region[s] = r;
  b.cx[s] = static_cast<float>(c.x());
  b.cy[s] = static_cast<float>(c.y());
  b.cz[s] = static_cast<float>(c.z());
  b.q[s] = static_cast<float>(q);
  b.count[s] = 0;
  if (q <= 0.0 || b.q[s] <= 0.0f) {  // apex inside: every direction enters at once
    b.cos_disc[s] = -2.0;
    b.sin_disc[s] = 0.0;
    b.wx[s] = b.wy[s] = 0.0;
    b.wz[s] = 1.0;
    return;
  }
  const double d = std::sqrt(d2);
  b.wx[s] = c.x() / d;
  b.wy[s] = c.y() / d;
  b.wz[s] = c.z() / d;
  b.cos_disc[s] = std::sqrt(q) / d;
  b.sin_disc[s] = rho / d;
}

inline void writeResult(const detail::VisibilityBuffers& b, std::size_t slots,
                        std::uint32_t exposed, std::size_t bundle_size,
                        PoseVisibility& out) noexcept {
  std::size_t seen = 0;
  out.seen.resize(slots);
  out.rays_seen.resize(slots);
  for (std::size_t s = 0; s < slots; ++s) {
    out.seen[seen] = b.region[s];
    out.rays_seen[seen] = b.count[s];
    seen += b.count[s] > 0 ? 1 : 0;
  }
  out.seen.resize(seen);
  out.rays_seen.resize(seen);
  out.rays_exposed = exposed;
  out.exposure = static_cast<double>(exposed) / static_cast<double>(bundle_size);
}

inline void clearResult(PoseVisibility& out) noexcept {
  out.seen.clear();
  out.rays_seen.clear();
  out.rays_exposed = 0;
  out.exposure = 0.0;
  out.rays_traced = 0;
}

}  // namespace

template <class Recorder>
void VisibilityKernel::run(const Eigen::Vector3d& apex, const Eigen::Matrix3d& frame, Workspace& ws,
                           PoseVisibility& out, const Recorder& recorder) const {
  detail::VisibilityBuffers& b = *ws.buffers_;
  clearResult(out);

  // 1. The exact cull: which spheres meet the sector at all.
  const detail::SectorConstants k{cos_half_, sin_half_, range_};
  const Eigen::Vector3d axis = frame.col(2);
  const std::size_t regions = regions_.size();
  std::size_t slots = 0;
#if PRIVMAP_X86
  if (avx512_) {
    slots =
        cullRegionsAvx512(cull_regions_.x.data(), cull_regions_.y.data(), cull_regions_.z.data(),
                          cull_regions_.r.data(), cull_regions_.size(), regions, apex.x(), apex.y(),
                          apex.z(), axis.x(), axis.y(), axis.z(), k, b.region.data());
  } else
#endif
  {
    cullRegions(cull_regions_.x.data(), cull_regions_.y.data(), cull_regions_.z.data(),
                cull_regions_.r.data(), cull_regions_.size(), apex.x(), apex.y(), apex.z(),
                axis.x(), axis.y(), axis.z(), k, b.meets.data());
    for (std::size_t r = 0; r < regions; ++r) {
      b.region[slots] = static_cast<std::uint32_t>(r);
      slots += static_cast<std::size_t>(b.meets[r]);
    }
  }
  if (slots == 0) return;
  if (settings_.model == VisibilityModel::Analytic) {
    out.seen.assign(b.region.begin(), b.region.begin() + static_cast<std::ptrdiff_t>(slots));
    return;
  }
  for (std::size_t s = 0; s < slots; ++s) prepareSlot(b, s, b.region[s], regions_, apex, frame);

  const FloatPose pose(apex, frame);
  const OccluderScene* opaque = settings_.occlusion ? occluders_.get() : nullptr;
  const bool trace = opaque && !opaque->emptyBvh();
  const Reach reach = reachFrom(apex, range_, opaque);
  const Slope slope = pose.slope();

  // 2. Tiles of neighbouring rays against the spheres' angular discs, then exact entries: the
  // list of rays that enter a sphere (or, with nothing opaque, the counts at once).
  const float* ux = bundle_.x().data();
  const float* uy = bundle_.y().data();
  const float* uz = bundle_.z().data();
  const std::size_t tile_count = bundle_.tileCount();
  TileJob job{.ux = ux,
              .uy = uy,
              .uz = uz,
              .rays = bundle_.size(),
              .tiles = b.tiles.data(),
              .tile_n = 0,
              .overlap = b.overlap.data(),
              .tile_bits = b.tile_bits.data(),
              .slot_bits = b.slot_bits.data(),
              .tile_words = (tile_count + 63) / 64,
              .tile_count = tile_count,
              .slots = slots,
              .cx = b.cx.data(),
              .cy = b.cy.data(),
              .cz = b.cz.data(),
              .q = b.q.data(),
              .pose = pose,
              .slope = slope,
              .reach = reach,
              .tile_slots = b.tile_slots.data()};
  const bool vectors = avx512_ && trace;  // the AVX-512 loops (the counts stay portable)
  if (!vectors) {
    tileOverlaps(bundle_.tiles(), tile_count, slots, b.wx.data(), b.wy.data(), b.wz.data(),
                 b.cos_disc.data(), b.sin_disc.data(), b.overlap.data(), b.tile_any.data());
    for (std::size_t t = 0; t < tile_count; ++t) {
      b.tiles[job.tile_n] = static_cast<std::uint32_t>(t);
      job.tile_n += b.tile_any[t];
    }
  }
  if (!trace) {  // nothing opaque in the way: every entry counts
    writeResult(b, slots, countEntries(job, b.count.data()), bundle_.size(), out);
    return;
  }
  std::size_t pending = 0;
  auto tally = &tallyFirstStage;
#if PRIVMAP_X86
  if (vectors) {
    tileOverlapsAvx512(bundle_.tiles(), tile_count, slots, b.wx.data(), b.wy.data(), b.wz.data(),
                       b.cos_disc.data(), b.sin_disc.data(), b.slot_bits.data(),
                       b.tile_bits.data());
    pending = listEntriesAvx512(job, b.dx.data(), b.dy.data(), b.dz.data(), b.t_first.data(),
                                b.t_last.data(), b.index.data(), b.meta.data());
    tally = &tallyFirstStageAvx512;
  } else
#endif
  {
    pending = listEntries(job, b.dx.data(), b.dy.data(), b.dz.data(), b.t_first.data(),
                          b.t_last.data(), b.index.data(), b.meta.data());
  }
  std::uint32_t exposed = 0;
  if (pending > 0) {
    const RTCScene scene = detail::toRTCScene(occluders_->handle());
    // 3a. Any-hit: is the way to the nearest entry blocked? Every listed ray asks, in bundle
    // order; an entry at the apex (t_first = 0) cannot be blocked, whatever Embree says.
    recorder.call(false, pose.o, pending);
    if constexpr (Recorder::kRecords) {
      for (std::size_t j = 0; j < pending; ++j)
        recorder.ray(b.dx[j], b.dy[j], b.dz[j], 0.0f, b.t_first[j]);
    }
    traceList(scene, settings_.tracing, false, b.packets, pose.o, b.dx.data(), b.dy.data(),
              b.dz.data(), nullptr, b.t_first.data(), pending, b.answers.data());
    const FirstStage first{b.answers.data(), b.t_first.data(), b.meta.data(),
                           pending,          b.count.data(),   b.list.data()};
    std::size_t second = 0;
    exposed = tally(first, second);

    // 3b. A clear ray entering more spheres asks for the first hit between its first and last
    // entries; every sphere it enters before that hit (other than its nearest) sees it.
    if (second > 0) {
      for (std::size_t j = 0; j < second; ++j) {  // gathered into lists of their own (rare rays)
        const std::uint32_t p = b.list[j];
        b.second_dx[j] = b.dx[p];
        b.second_dy[j] = b.dy[p];
        b.second_dz[j] = b.dz[p];
        b.second_tnear[j] = b.t_first[p];
        b.second_tfar[j] = b.t_last[p];
      }
      recorder.call(true, pose.o, second);
      if constexpr (Recorder::kRecords) {
        for (std::size_t j = 0; j < second; ++j)
          recorder.ray(b.second_dx[j], b.second_dy[j], b.second_dz[j], b.second_tnear[j],
                       b.second_tfar[j]);
      }
      traceList(scene, settings_.tracing, true, b.packets, pose.o, b.second_dx.data(),
                b.second_dy.data(), b.second_dz.data(), b.second_tnear.data(), b.second_tfar.data(),
                second, b.answers.data());
      for (std::size_t j = 0; j < second; ++j) {
        const float hit = b.answers[j];
        const std::uint32_t p = b.list[j];
        const std::uint32_t i = b.index[p];
        const std::uint32_t nearest = b.meta[p] >> 1;
        const float down = slope.of(ux[i], uy[i], uz[i]);
        for (std::size_t s = 0; s < slots; ++s) {
          float te;
          if (s != nearest &&
              sphereEntry(ux[i], uy[i], uz[i], b.cx[s], b.cy[s], b.cz[s], b.q[s], reach, down,
                          te) &&
              te < hit) {
            ++b.count[s];
          }
        }
      }
    }
    out.rays_traced = static_cast<std::uint32_t>(pending + second);
  }
  writeResult(b, slots, exposed, bundle_.size(), out);
}

void VisibilityKernel::evaluateExhaustive(const Eigen::Vector3d& apex, const Eigen::Matrix3d& frame,
                                          Workspace& ws, PoseVisibility& out) const noexcept {
  detail::VisibilityBuffers& b = *ws.buffers_;
  clearResult(out);
  if (settings_.model == VisibilityModel::Analytic) {
    const Cone cone{apex, frame.col(2), half_angle_, range_};
    for (std::size_t r = 0; r < regions_.size(); ++r)
      if (sphereMeetsSector(cone, regions_.center(r), regions_.r[r]))
        out.seen.push_back(static_cast<std::uint32_t>(r));  // within the reserved capacity
    return;
  }
  const std::size_t slots = regions_.size();
  for (std::size_t s = 0; s < slots; ++s)
    prepareSlot(b, s, static_cast<std::uint32_t>(s), regions_, apex, frame);

  const FloatPose pose(apex, frame);
  const OccluderScene* opaque = settings_.occlusion ? occluders_.get() : nullptr;
  const Reach reach = reachFrom(apex, range_, opaque);
  const Slope slope = pose.slope();
  const float* ux = bundle_.x().data();
  const float* uy = bundle_.y().data();
  const float* uz = bundle_.z().data();
  const RTCScene scene = opaque ? detail::toRTCScene(opaque->handle()) : nullptr;
  RTCIntersectContext context;
  initContext(context);
  std::uint32_t exposed = 0;
  for (std::size_t i = 0; i < bundle_.size(); ++i) {
    float hit = kInfF;
    if (scene) {
      RTCRayHit rh;
      resetRay(rh.ray, pose.o);
      pose.worldDirection(ux[i], uy[i], uz[i], rh.ray.dir_x, rh.ray.dir_y, rh.ray.dir_z);
      rh.ray.tnear = 0.0f;
      rh.ray.tfar = reach.range;
      rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
      rtcIntersect1(scene, &context, &rh);
      if (rh.hit.geomID != RTC_INVALID_GEOMETRY_ID) hit = rh.ray.tfar;
      ++out.rays_traced;
    }
    const float down = slope.of(ux[i], uy[i], uz[i]);
    bool any = false;
    for (std::size_t s = 0; s < slots; ++s) {
      float te;
      // An entry at the apex (t = 0) is seen whatever the first hit.
      if (sphereEntry(ux[i], uy[i], uz[i], b.cx[s], b.cy[s], b.cz[s], b.q[s], reach, down, te) &&
          (te < hit || te <= 0.0f)) {
        ++b.count[s];
        any = true;
      }
    }
    exposed += any ? 1 : 0;
  }
  writeResult(b, slots, exposed, bundle_.size(), out);
}

void VisibilityKernel::appendBundleRays(const Eigen::Vector3d& apex,
                                        const Eigen::Matrix3d& camera_frame,
                                        RayBatch& batch) const {
  const FloatPose pose(apex, camera_frame);
  const Record recorder{batch};
  recorder.call(false, pose.o, bundle_.size());
  for (std::size_t i = 0; i < bundle_.size(); ++i) {
    float x, y, z;
    pose.worldDirection(bundle_.x()[i], bundle_.y()[i], bundle_.z()[i], x, y, z);
    recorder.ray(x, y, z, 0.0f, static_cast<float>(range_));
  }
}

}  // namespace privmap::kernels
