#include "privmap/kernels/visibility.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "embree_handles.hpp"
#include "sector_math.hpp"

namespace privmap::kernels {

namespace {

constexpr float kInfF = std::numeric_limits<float>::infinity();
constexpr std::size_t kTile = RayBundle::kTile;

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

// The two questions asked of Embree, as policies over packets of W and single rays:
// the storage, the call, how a lane is readied and how its answer reads.
struct AnyHit {  // rtcOccluded: answer = tfar, -inf when blocked
  template <int W>
  using Packet = typename Embree<W>::Ray;
  using Single = RTCRay;
  template <class P>
  static auto& rays(P& p) noexcept {
    return p;
  }
  template <int W>
  static void ready(Packet<W>&, std::size_t) noexcept {}
  static void ready(Single&) noexcept {}
  template <int W>
  static void trace(const int* v, RTCScene s, RTCIntersectContext* c, Packet<W>& p) noexcept {
    Embree<W>::occluded(v, s, c, &p);
  }
  static void trace(RTCScene s, RTCIntersectContext* c, Single& r) noexcept {
    rtcOccluded1(s, c, &r);
  }
  template <int W>
  static float answer(const Packet<W>& p, std::size_t k) noexcept {
    return p.tfar[k];
  }
  static float answer(const Single& r) noexcept { return r.tfar; }
};

struct FirstHit {  // rtcIntersect: answer = distance of the first hit, +inf when none
  template <int W>
  using Packet = typename Embree<W>::RayHit;
  using Single = RTCRayHit;
  template <class P>
  static auto& rays(P& p) noexcept {
    return p.ray;
  }
  template <int W>
  static void ready(Packet<W>& p, std::size_t k) noexcept {
    p.hit.geomID[k] = RTC_INVALID_GEOMETRY_ID;
  }
  static void ready(Single& r) noexcept { r.hit.geomID = RTC_INVALID_GEOMETRY_ID; }
  template <int W>
  static void trace(const int* v, RTCScene s, RTCIntersectContext* c, Packet<W>& p) noexcept {
    Embree<W>::intersect(v, s, c, &p);
  }
  static void trace(RTCScene s, RTCIntersectContext* c, Single& r) noexcept {
    rtcIntersect1(s, c, &r);
  }
  template <int W>
  static float answer(const Packet<W>& p, std::size_t k) noexcept {
    return p.hit.geomID[k] == RTC_INVALID_GEOMETRY_ID ? kInfF : p.ray.tfar[k];
  }
  static float answer(const Single& r) noexcept {
    return r.hit.geomID == RTC_INVALID_GEOMETRY_ID ? kInfF : r.ray.tfar;
  }
};

// Every lane gets the origin and a harmless segment, so masked-off lanes hold finite data.
template <int W, class Ray>
inline void resetPacket(Ray& r, const float origin[3]) noexcept {
  for (int k = 0; k < W; ++k) {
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

  template <class Query, int W>
  typename Query::template Packet<W>& get() noexcept {
    if constexpr (std::is_same_v<Query, AnyHit>) {
      if constexpr (W == 16)
        return ray16;
      else
        return ray8;
    } else {
      if constexpr (W == 16)
        return hit16;
      else
        return hit8;
    }
  }
};

}  // namespace detail

namespace {

template <class Query, int W, class Fill, class Done>
void tracePackets(RTCScene scene, detail::PacketBuffers& buffers, const float origin[3],
                  std::size_t count, Fill& fill, Done& done) noexcept {
  RTCIntersectContext context;
  initContext(context);
  auto& p = buffers.get<Query, W>();
  auto& r = Query::rays(p);
  int* valid = buffers.valid;
  resetPacket<W>(r, origin);
  for (std::size_t base = 0; base < count; base += W) {
    const std::size_t n = std::min<std::size_t>(W, count - base);
    for (std::size_t k = 0; k < n; ++k) {
      fill(base + k, r.dir_x[k], r.dir_y[k], r.dir_z[k], r.tnear[k], r.tfar[k]);
      Query::template ready<W>(p, k);
      valid[k] = -1;
    }
    for (std::size_t k = n; k < W; ++k) valid[k] = 0;
    Query::template trace<W>(valid, scene, &context, p);
    for (std::size_t k = 0; k < n; ++k) done(base + k, Query::template answer<W>(p, k));
  }
}

// Traces `count` rays from `origin` with the calls `tracing` names; see the policies above.
template <class Query, class Fill, class Done>
void traceRays(RTCScene scene, RayTracing tracing, detail::PacketBuffers& buffers,
               const float origin[3], std::size_t count, Fill&& fill, Done&& done) noexcept {
  switch (tracing) {
    case RayTracing::Packet16:
      tracePackets<Query, 16>(scene, buffers, origin, count, fill, done);
      return;
    case RayTracing::Packet8:
      tracePackets<Query, 8>(scene, buffers, origin, count, fill, done);
      return;
    case RayTracing::Single: {
      RTCIntersectContext context;
      initContext(context);
      typename Query::Single one;
      auto& r = Query::rays(one);
      resetRay(r, origin);
      for (std::size_t i = 0; i < count; ++i) {
        fill(i, r.dir_x, r.dir_y, r.dir_z, r.tnear, r.tfar);
        Query::ready(one);
        Query::trace(scene, &context, one);
        done(i, Query::answer(one));
      }
      return;
    }
  }
}

// Recorders: the kernel reports each traced list and each ray it hands to Embree.
struct NoRecord {
  void call(bool, const float*, std::size_t) const noexcept {}
  void ray(float, float, float, float, float) const noexcept {}
};

struct Record {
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
  // Per candidate region ("slot"), in ascending region order.
  std::vector<std::uint32_t> region;       // slot -> region index
  std::vector<float> cx, cy, cz, q;        // centre in the camera frame, |c|² - ρ²
  std::vector<double> wx, wy, wz;          // unit direction to the centre (camera frame)
  std::vector<double> cos_disc, sin_disc;  // angular radius; cos < -1 marks "apex inside"
  std::vector<std::uint32_t> count;        // rays that see the slot
  std::vector<std::uint32_t> tile_slots;   // slots whose disc meets the current tile
  std::vector<std::uint8_t> overlap;       // [slot * tiles + tile]: the disc meets the tile
  // Per bundle ray (written a tile at a time, read only for the rays listed in `pending`).
  std::vector<float> dx, dy, dz;  // world direction
  std::vector<float> down, t_first, t_last;
  std::vector<std::uint32_t> first_slot, entries;
  // Per ray that enters a sphere, in tile order.
  std::vector<std::uint32_t> pending;                  // bundle index
  std::vector<std::uint32_t> pending_slot;             // slot of the nearest entry
  std::vector<std::uint32_t> pending_multiple, clear;  // enters more spheres; not blocked
  std::vector<std::uint32_t> list;                     // bundle indices of the second-stage rays
  PacketBuffers packets;

  VisibilityBuffers(std::size_t regions, std::size_t rays) {
    for (auto* v : {&region, &count, &tile_slots}) v->resize(regions);
    for (auto* v : {&cx, &cy, &cz, &q}) v->resize(regions);
    for (auto* v : {&wx, &wy, &wz, &cos_disc, &sin_disc}) v->resize(regions);
    overlap.resize(regions * (rays / kTile));
    for (auto* v :
         {&first_slot, &entries, &pending, &pending_slot, &pending_multiple, &clear, &list})
      v->resize(rays);
    for (auto* v : {&dx, &dy, &dz, &down, &t_first, &t_last}) v->resize(rays);
  }

  std::size_t capacity() const noexcept {
    std::size_t c = overlap.capacity();
    for (const auto* v : {&region, &count, &tile_slots, &first_slot, &entries, &pending,
                          &pending_slot, &pending_multiple, &clear, &list})
      c += v->capacity();
    for (const auto* v : {&cx, &cy, &cz, &q, &dx, &dy, &dz, &down, &t_first, &t_last})
      c += v->capacity();
    for (const auto* v : {&wx, &wy, &wz, &cos_disc, &sin_disc}) c += v->capacity();
    return c;
  }
};

void VisibilityBuffersDeleter::operator()(VisibilityBuffers* buffers) const noexcept {
  delete buffers;
}

}  // namespace detail

void RayBatch::clear() noexcept {
  calls.clear();
  for (auto* v : {&dx, &dy, &dz, &tnear, &tfar}) v->clear();
}

std::size_t traceRayBatch(const OccluderScene& scene, const RayBatch& batch, RayTracing tracing) {
  auto buffers = std::make_unique<detail::PacketBuffers>();
  const RTCScene rtc = detail::toRTCScene(scene.handle());
  std::size_t hits = 0;
  for (const auto& c : batch.calls) {
    const float* dx = batch.dx.data() + c.first;
    const float* dy = batch.dy.data() + c.first;
    const float* dz = batch.dz.data() + c.first;
    const float* tn = batch.tnear.data() + c.first;
    const float* tf = batch.tfar.data() + c.first;
    auto fill = [&](std::size_t i, float& x, float& y, float& z, float& tnear, float& tfar) {
      x = dx[i];
      y = dy[i];
      z = dz[i];
      tnear = tn[i];
      tfar = tf[i];
    };
    if (c.intersect) {
      traceRays<FirstHit>(rtc, tracing, *buffers, c.origin, c.count, fill,
                          [&](std::size_t, float t) { hits += t < kInfF; });
    } else {
      traceRays<AnyHit>(rtc, tracing, *buffers, c.origin, c.count, fill,
                        [&](std::size_t, float t) { hits += t < 0.0f; });
    }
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
}

VisibilityKernel::Workspace VisibilityKernel::makeWorkspace() const {
  return Workspace(std::unique_ptr<detail::VisibilityBuffers, detail::VisibilityBuffersDeleter>(
      new detail::VisibilityBuffers(regions_.size(), bundle_.paddedSize())));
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

// overlap[s * tiles + t] = whether slot s's angular disc meets tile t's bounding cone:
// angle(tile axis, disc axis) <= disc radius + tile radius. Vectorised over the tiles.
[[gnu::target_clones("avx512f", "avx2", "default")]] void tileOverlaps(
    const RayBundle::TileBounds& tiles, std::size_t tile_count, std::size_t slots, const double* wx,
    const double* wy, const double* wz, const double* cos_disc, const double* sin_disc,
    std::uint8_t* __restrict overlap) noexcept {
  const double* __restrict ax = tiles.x.data();
  const double* __restrict ay = tiles.y.data();
  const double* __restrict az = tiles.z.data();
  const double* __restrict cg = tiles.cos_half.data();
  const double* __restrict sg = tiles.sin_half.data();
  for (std::size_t s = 0; s < slots; ++s) {
    std::uint8_t* __restrict row = overlap + s * tile_count;
    const double x = wx[s], y = wy[s], z = wz[s], c = cos_disc[s], sn = sin_disc[s];
    const bool everywhere = c < -1.0;  // the apex is inside the sphere
    for (std::size_t t = 0; t < tile_count; ++t) {
      const double cos_sum = c * cg[t] - sn * sg[t];
      const double dot = ax[t] * x + ay[t] * y + az[t] * z;
      row[t] = everywhere | (dot >= cos_sum);
    }
  }
}

// Entries of one tile's rays into the spheres of the listed slots: per lane the nearest entry
// (distance and slot), the farthest, and how many; and the rays' world directions. The
// hottest loop of the kernel, compiled for the widest vectors the CPU has (the answers are the
// same bits on every path: IEEE arithmetic, no FMA contraction, a correctly rounded sqrt).
[[gnu::target_clones("avx512f", "avx2", "default")]] void tileEntries(
    const float* __restrict tx, const float* __restrict ty, const float* __restrict tz,
    const FloatPose& pose, const Slope slope, const Reach reach,
    const std::uint32_t* __restrict tile_slots, std::size_t count, const float* __restrict cxs,
    const float* __restrict cys, const float* __restrict czs, const float* __restrict qs,
    float* __restrict down, float* __restrict t_first, float* __restrict t_last,
    std::uint32_t* __restrict first_slot, std::uint32_t* __restrict entries, float* __restrict wx,
    float* __restrict wy, float* __restrict wz) noexcept {
  for (std::size_t l = 0; l < kTile; ++l) {
    pose.worldDirection(tx[l], ty[l], tz[l], wx[l], wy[l], wz[l]);
    down[l] = slope.of(tx[l], ty[l], tz[l]);
    t_first[l] = kInfF;
    t_last[l] = 0.0f;
    first_slot[l] = 0;
    entries[l] = 0;
  }
  for (std::size_t i = 0; i < count; ++i) {
    const std::uint32_t s = tile_slots[i];
    const float cx = cxs[s], cy = cys[s], cz = czs[s], q = qs[s];
    for (std::size_t l = 0; l < kTile; ++l) {
      float te;
      const bool ok = sphereEntry(tx[l], ty[l], tz[l], cx, cy, cz, q, reach, down[l], te);
      const bool nearer = ok & (te < t_first[l]);
      t_first[l] = nearer ? te : t_first[l];
      first_slot[l] = nearer ? s : first_slot[l];
      t_last[l] = ok & (te > t_last[l]) ? te : t_last[l];
      entries[l] += ok;
    }
  }
}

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
  std::size_t slots = 0;
  for (std::size_t r = 0; r < regions_.size(); ++r) {
    const auto m = detail::meridian(regions_.x[r] - apex.x(), regions_.y[r] - apex.y(),
                                    regions_.z[r] - apex.z(), axis.x(), axis.y(), axis.z());
    b.region[slots] = static_cast<std::uint32_t>(r);
    slots += detail::ballMeetsSector(m, k, regions_.r[r]) ? 1 : 0;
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

  // 2. Tiles of neighbouring rays against the spheres' angular discs, then exact entries.
  // Per-ray results land at the ray's bundle index; `pending` lists the rays that enter.
  const float* ux = bundle_.x().data();
  const float* uy = bundle_.y().data();
  const float* uz = bundle_.z().data();
  const std::size_t tile_count = bundle_.tileCount();
  tileOverlaps(bundle_.tiles(), tile_count, slots, b.wx.data(), b.wy.data(), b.wz.data(),
               b.cos_disc.data(), b.sin_disc.data(), b.overlap.data());
  std::uint32_t exposed = 0;
  std::size_t pending = 0;
  for (std::size_t t = 0; t < tile_count; ++t) {
    std::size_t tile_slots = 0;
    for (std::size_t s = 0; s < slots; ++s) {
      b.tile_slots[tile_slots] = static_cast<std::uint32_t>(s);
      tile_slots += b.overlap[s * tile_count + t];
    }
    if (tile_slots == 0) continue;

    const std::size_t base = t * kTile;
    const std::size_t lanes = bundle_.tileSize(t);
    float* down = b.down.data() + base;
    std::uint32_t* entries = b.entries.data() + base;
    tileEntries(ux + base, uy + base, uz + base, pose, slope, reach, b.tile_slots.data(),
                tile_slots, b.cx.data(), b.cy.data(), b.cz.data(), b.q.data(), down,
                b.t_first.data() + base, b.t_last.data() + base, b.first_slot.data() + base,
                entries, b.dx.data() + base, b.dy.data() + base, b.dz.data() + base);
    for (std::size_t l = lanes; l < kTile; ++l) entries[l] = 0;  // padding lanes
    if (!trace) {
      // Nothing opaque in the way: every entry counts (recounted per slot, cheap).
      for (std::size_t l = 0; l < lanes; ++l) exposed += entries[l] > 0;
      for (std::size_t i = 0; i < tile_slots; ++i) {
        const std::uint32_t s = b.tile_slots[i];
        std::uint32_t seen = 0;
        for (std::size_t l = 0; l < lanes; ++l) {
          float te;
          seen += sphereEntry(ux[base + l], uy[base + l], uz[base + l], b.cx[s], b.cy[s], b.cz[s],
                              b.q[s], reach, down[l], te);
        }
        b.count[s] += seen;
      }
      continue;
    }
    // Branch-free compaction, counting in a local (a captured counter would live in memory).
    std::size_t n = pending;
    const std::uint32_t* first_slot = b.first_slot.data() + base;
    for (std::size_t l = 0; l < lanes; ++l) {
      b.pending[n] = static_cast<std::uint32_t>(base + l);
      b.pending_slot[n] = first_slot[l];
      b.pending_multiple[n] = entries[l] > 1;
      n += entries[l] > 0;
    }
    pending = n;
  }

  if (trace && pending > 0) {
    const RTCScene scene = detail::toRTCScene(occluders_->handle());
    // 3a. Any-hit: is the way to the nearest entry blocked? Every pending ray asks, in tile
    // order; an entry at the apex (t_first = 0) cannot be blocked, whatever Embree says.
    // Ray j of a list: bundle ray list[j] over [tnear[i] (0 if null), tfar[i]].
    auto rays = [&](const std::uint32_t* list, const float* tnears, const float* tfars) {
      return [&, list, tnears, tfars](std::size_t j, float& x, float& y, float& z, float& tnear,
                                      float& tfar) {
        const std::uint32_t i = list[j];
        x = b.dx[i];
        y = b.dy[i];
        z = b.dz[i];
        tnear = tnears ? tnears[i] : 0.0f;
        tfar = tfars[i];
        recorder.ray(x, y, z, tnear, tfar);
      };
    };
    recorder.call(false, pose.o, pending);
    traceRays<AnyHit>(scene, settings_.tracing, b.packets, pose.o, pending,
                      rays(b.pending.data(), nullptr, b.t_first.data()),
                      [&](std::size_t j, float tfar) {
                        b.clear[j] = !((tfar < 0.0f) & (b.t_first[b.pending[j]] > 0.0f));
                      });

    // 3b. A clear ray sees its nearest region; if it enters more spheres it asks for the first
    // hit between its first and last entries. Passes over contiguous arrays with local
    // counters, branch-free: blocked or not is a coin toss to the branch predictor.
    {
      std::uint32_t clear_total = 0;
      for (std::size_t j = 0; j < pending; ++j) clear_total += b.clear[j];
      exposed += clear_total;
    }
    if (slots == 1) {
      b.count[0] += exposed;
    } else if (slots <= 8) {
      for (std::size_t s = 0; s < slots; ++s) {
        std::uint32_t clear = 0;
        for (std::size_t j = 0; j < pending; ++j) clear += b.clear[j] & (b.pending_slot[j] == s);
        b.count[s] += clear;
      }
    } else {
      for (std::size_t j = 0; j < pending; ++j) b.count[b.pending_slot[j]] += b.clear[j];
    }
    std::size_t second = 0;
    for (std::size_t j = 0; j < pending; ++j) {
      b.list[second] = b.pending[j];
      second += b.clear[j] & b.pending_multiple[j];
    }
    if (second > 0) {
      recorder.call(true, pose.o, second);
      traceRays<FirstHit>(scene, settings_.tracing, b.packets, pose.o, second,
                          rays(b.list.data(), b.t_first.data(), b.t_last.data()),
                          [&](std::size_t j, float hit) {
                            const std::uint32_t i = b.list[j];
                            for (std::size_t s = 0; s < slots; ++s) {
                              float te;
                              if (s != b.first_slot[i] &&
                                  sphereEntry(ux[i], uy[i], uz[i], b.cx[s], b.cy[s], b.cz[s],
                                              b.q[s], reach, b.down[i], te) &&
                                  te < hit) {
                                ++b.count[s];
                              }
                            }
                          });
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
