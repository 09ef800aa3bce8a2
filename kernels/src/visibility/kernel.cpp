// The visibility kernel: its constructor and the per-pose evaluation, step by step (the steps are
// described in visibility.hpp). The loops of the steps live in tile_loops.cpp (portable) and
// avx512.cpp (AVX-512), the Embree calls in embree_trace.cpp.

#include <atomic>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include "embree_handles.hpp"
#include "privmap/kernels/visibility.hpp"
#include "visibility/avx512.hpp"
#include "visibility/buffers.hpp"
#include "visibility/embree_trace.hpp"
#include "visibility/entry_math.hpp"
#include "visibility/recorders.hpp"
#include "visibility/tile_job.hpp"
#include "visibility/tile_loops.hpp"

namespace privmap::kernels {

namespace {
std::atomic<bool> avx512_allowed{true};  // detail::allowAvx512
}  // namespace

namespace detail {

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
  while (cull_regions_.size() % detail::kCullWidth != 0)
    cull_regions_.add(Eigen::Vector3d::Zero(), 0.0);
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
  const detail::NoRecord none;
  run(apex, camera_frame, ws, out, none);
}

void VisibilityKernel::evaluateRecorded(const Eigen::Vector3d& apex,
                                        const Eigen::Matrix3d& camera_frame, Workspace& ws,
                                        PoseVisibility& out, RayBatch& record) const {
  const detail::Record recorder{record};
  run(apex, camera_frame, ws, out, recorder);
}

namespace {

using detail::VisibilityBuffers;

// The cull's input: `padded` holds the regions padded to whole vectors, the first `real` of
// them are the regions.
detail::CullJob cullJob(const RegionSpheres& padded, std::size_t real, const Eigen::Vector3d& apex,
                        const Eigen::Vector3d& axis, double cos_half, double sin_half,
                        double range) noexcept {
  return {.x = padded.x.data(),
          .y = padded.y.data(),
          .z = padded.z.data(),
          .r = padded.r.data(),
          .n = padded.size(),
          .real = real,
          .px = apex.x(),
          .py = apex.y(),
          .pz = apex.z(),
          .ax = axis.x(),
          .ay = axis.y(),
          .az = axis.z(),
          .cos_half = cos_half,
          .sin_half = sin_half,
          .range = range};
}

// Step 1, the exact cull: the regions whose sphere meets the sector, ascending, into b.region.
// Returns how many (the slots).
std::size_t cullSlots(const detail::CullJob& job, bool avx512, VisibilityBuffers& b) noexcept {
#if PRIVMAP_X86
  if (avx512) return detail::cullRegionsAvx512(job, b.region.data());
#endif
  detail::cullRegions(job, b.meets.data());
  std::size_t slots = 0;
  for (std::size_t r = 0; r < job.real; ++r) {
    b.region[slots] = static_cast<std::uint32_t>(r);
    slots += static_cast<std::size_t>(b.meets[r]);
  }
  return slots;
}

detail::TileJob tileJob(const RayBundle& bundle, VisibilityBuffers& b, std::size_t slots,
                        const detail::FloatPose& pose, const detail::Reach& reach) noexcept {
  const std::size_t tile_count = bundle.tileCount();
  return {.ux = bundle.x().data(),
          .uy = bundle.y().data(),
          .uz = bundle.z().data(),
          .rays = bundle.size(),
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
          .slope = detail::slopeOf(pose),
          .reach = reach,
          .tile_slots = b.tile_slots.data()};
}

// Step 2a: which tiles each slot's angular disc meets, as the job's tile list and overlap bytes
// (portable) or as its bits (AVX-512 loops, `vectors`).
void findTiles(const RayBundle& bundle, bool vectors, VisibilityBuffers& b,
               detail::TileJob& job) noexcept {
  const RayBundle::TileBounds& tiles = bundle.tiles();
  const detail::OverlapJob overlaps{tiles.x.data(),        tiles.y.data(),        tiles.z.data(),
                                    tiles.cos_half.data(), tiles.sin_half.data(), job.tile_count,
                                    b.wx.data(),           b.wy.data(),           b.wz.data(),
                                    b.cos_disc.data(),     b.sin_disc.data(),     job.slots};
#if PRIVMAP_X86
  if (vectors) {
    detail::tileOverlapsAvx512(overlaps, b.slot_bits.data(), b.tile_bits.data());
    return;
  }
#endif
  detail::tileOverlaps(overlaps, b.overlap.data(), b.tile_any.data());
  for (std::size_t t = 0; t < job.tile_count; ++t) {
    b.tiles[job.tile_n] = static_cast<std::uint32_t>(t);
    job.tile_n += b.tile_any[t];
  }
}

// Step 2b: the first-stage list, the rays that enter a sphere. Returns its length.
std::size_t listFirstStage(const detail::TileJob& job, bool vectors,
                           VisibilityBuffers& b) noexcept {
  const detail::EntryList list{b.dx.data(),     b.dy.data(),    b.dz.data(),  b.t_first.data(),
                               b.t_last.data(), b.index.data(), b.meta.data()};
#if PRIVMAP_X86
  if (vectors) return detail::listEntriesAvx512(job, list);
#endif
  return detail::listEntries(job, list);
}

// Step 3a, any-hit: is the way to the nearest entry blocked? Every listed ray asks, in bundle
// order; an entry at the apex (t_first = 0) cannot be blocked, whatever Embree says. Returns the
// clear rays; `second` receives how many of them join the second stage (b.list).
template <class Recorder>
std::uint32_t traceFirstStage(RTCScene scene, RayTracing tracing, const detail::FloatPose& pose,
                              bool vectors, std::size_t pending, VisibilityBuffers& b,
                              const Recorder& recorder, std::size_t& second) noexcept {
  recorder.call(false, pose.o, pending);
  if constexpr (Recorder::kRecords) {
    for (std::size_t j = 0; j < pending; ++j)
      recorder.ray(b.dx[j], b.dy[j], b.dz[j], 0.0f, b.t_first[j]);
  }
  detail::traceList(scene, tracing, false, b.packets, pose.o, b.dx.data(), b.dy.data(), b.dz.data(),
                    nullptr, b.t_first.data(), pending, b.answers.data());
  const detail::FirstStage first{b.answers.data(), b.t_first.data(), b.meta.data(),
                                 pending,          b.count.data(),   b.list.data()};
#if PRIVMAP_X86
  if (vectors) return detail::tallyFirstStageAvx512(first, second);
#endif
  return detail::tallyFirstStage(first, second);
}

// Step 3b, first-hit: a clear ray entering more spheres asks for the first hit between its first
// and last entries. Its answer lands in b.answers[j] for the j-th such ray.
template <class Recorder>
void traceSecondStage(RTCScene scene, RayTracing tracing, const detail::FloatPose& pose,
                      std::size_t second, VisibilityBuffers& b, const Recorder& recorder) noexcept {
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
  detail::traceList(scene, tracing, true, b.packets, pose.o, b.second_dx.data(), b.second_dy.data(),
                    b.second_dz.data(), b.second_tnear.data(), b.second_tfar.data(), second,
                    b.answers.data());
}

// Step 3b's tally: every sphere a second-stage ray enters before its first hit (other than its
// nearest, already counted) sees it.
void countSecondStage(const detail::TileJob& job, std::size_t second,
                      VisibilityBuffers& b) noexcept {
  for (std::size_t j = 0; j < second; ++j) {
    const float hit = b.answers[j];
    const std::uint32_t p = b.list[j];
    const std::uint32_t i = b.index[p];
    const std::uint32_t nearest = b.meta[p] >> 1;
    const float ux = job.ux[i], uy = job.uy[i], uz = job.uz[i];
    const float down = detail::downSlope(job.slope, ux, uy, uz);
    for (std::size_t s = 0; s < job.slots; ++s) {
      float te;
      if (s != nearest &&
          detail::sphereEntry(ux, uy, uz, b.cx[s], b.cy[s], b.cz[s], b.q[s], job.reach, down, te) &&
          te < hit) {
        ++b.count[s];
      }
    }
  }
}

}  // namespace

template <class Recorder>
void VisibilityKernel::run(const Eigen::Vector3d& apex, const Eigen::Matrix3d& frame, Workspace& ws,
                           PoseVisibility& out, const Recorder& recorder) const {
  VisibilityBuffers& b = *ws.buffers_;
  detail::clearResult(out);

  // 1. The exact cull: which spheres meet the sector at all.
  const detail::CullJob cull =
      cullJob(cull_regions_, regions_.size(), apex, frame.col(2), cos_half_, sin_half_, range_);
  const std::size_t slots = cullSlots(cull, avx512_, b);
  if (slots == 0) return;
  if (settings_.model == VisibilityModel::Analytic) {
    out.seen.assign(b.region.begin(), b.region.begin() + static_cast<std::ptrdiff_t>(slots));
    return;
  }
  for (std::size_t s = 0; s < slots; ++s)
    detail::prepareSlot(b, s, b.region[s], regions_, apex, frame);

  // 2. Tiles of neighbouring rays against the spheres' angular discs, then exact entries: the
  // list of rays that enter a sphere (or, with nothing opaque, the counts at once).
  const detail::FloatPose pose = detail::floatPose(apex, frame);
  const OccluderScene* opaque = settings_.occlusion ? occluders_.get() : nullptr;
  const bool trace = opaque && !opaque->emptyBvh();
  detail::TileJob job = tileJob(bundle_, b, slots, pose, detail::reachFrom(apex, range_, opaque));
  const bool vectors = avx512_ && trace;  // the AVX-512 loops (the counts stay portable)
  findTiles(bundle_, vectors, b, job);
  if (!trace) {  // nothing opaque in the way: every entry counts
    detail::writeResult(b, slots, detail::countEntries(job, b.count.data()), bundle_.size(), out);
    return;
  }
  const std::size_t pending = listFirstStage(job, vectors, b);

  // 3. The Embree questions: the first stage for every listed ray, the second for the few that
  // enter more spheres and are clear up to the first.
  std::uint32_t exposed = 0;
  if (pending > 0) {
    const RTCScene scene = detail::toRTCScene(occluders_->handle());
    std::size_t second = 0;
    exposed =
        traceFirstStage(scene, settings_.tracing, pose, vectors, pending, b, recorder, second);
    if (second > 0) {
      traceSecondStage(scene, settings_.tracing, pose, second, b, recorder);
      countSecondStage(job, second, b);
    }
    out.rays_traced = static_cast<std::uint32_t>(pending + second);
  }
  detail::writeResult(b, slots, exposed, bundle_.size(), out);
}

}  // namespace privmap::kernels
