// The portable loops of the visibility kernel's cull and tile stage. Each is cloned for
// AVX-512, AVX2 and the baseline (target_clones): the answers are the same bits on every clone
// (IEEE arithmetic, no FMA contraction, a correctly rounded sqrt; kernels/CMakeLists.txt gives
// this file the options that make it so), and the same bits as avx512.cpp's loops.

#include "visibility/tile_loops.hpp"

#include <algorithm>

#include "privmap/kernels/ray_bundle.hpp"
#include "sector_math.hpp"
#include "visibility/entry_math.hpp"

namespace privmap::kernels::detail {

static_assert(kTile == RayBundle::kTile, "a tile is one bundle tile");

// Branch-free (ballMeetsSector picks its case with bitwise logic), so it vectorises over the
// regions; the same arithmetic as sphereMeetsSector, lane by lane, so the same answer bit for
// bit. The arrays are padded to whole vectors (kCullWidth), so n is a multiple of it.
[[gnu::target_clones("avx512f", "avx2", "default")]] void cullRegions(
    const CullJob& job, std::uint64_t* __restrict meets) noexcept {
  const double* __restrict x = job.x;
  const double* __restrict y = job.y;
  const double* __restrict z = job.z;
  const double* __restrict r = job.r;
  const std::size_t n = job.n;
  const double px = job.px, py = job.py, pz = job.pz, ax = job.ax, ay = job.ay, az = job.az;
  const SectorConstants k{job.cos_half, job.sin_half, job.range};
  for (std::size_t i = 0; i < n; ++i) {
    const auto m = meridian(x[i] - px, y[i] - py, z[i] - pz, ax, ay, az);
    meets[i] = ballMeetsSector(m, k, r[i]);
  }
}

// A disc meets a tile iff angle(tile axis, disc axis) <= disc radius + tile radius. Vectorised
// over the tiles.
[[gnu::target_clones("avx512f", "avx2", "default")]] void tileOverlaps(
    const OverlapJob& job, std::uint8_t* __restrict overlap,
    std::uint8_t* __restrict any) noexcept {
  const double* __restrict ax = job.tile_x;
  const double* __restrict ay = job.tile_y;
  const double* __restrict az = job.tile_z;
  const double* __restrict cg = job.tile_cos;
  const double* __restrict sg = job.tile_sin;
  const std::size_t tile_count = job.tiles;
  for (std::size_t t = 0; t < tile_count; ++t) any[t] = 0;
  for (std::size_t s = 0; s < job.slots; ++s) {
    std::uint8_t* __restrict row = overlap + s * tile_count;
    const double x = job.wx[s], y = job.wy[s], z = job.wz[s], c = job.cos_disc[s],
                 sn = job.sin_disc[s];
    const bool everywhere = c < -1.0;  // the apex is inside the sphere
    for (std::size_t t = 0; t < tile_count; ++t) {
      const double cos_sum = c * cg[t] - sn * sg[t];
      const double dot = ax[t] * x + ay[t] * y + az[t] * z;
      row[t] = everywhere | (dot >= cos_sum);
      any[t] |= row[t];
    }
  }
}

namespace {

// The slots whose disc meets tile t, ascending.
[[gnu::always_inline]] inline std::size_t slotsOfTile(const TileJob& job, std::size_t t) noexcept {
  std::size_t n = 0;
  for (std::size_t s = 0; s < job.slots; ++s) {
    job.tile_slots[n] = static_cast<std::uint32_t>(s);
    n += job.overlap[s * job.tile_count + t];
  }
  return n;
}

// One tile's lanes once every slot is solved: the downward slope, the nearest and farthest
// entry, the slot of the nearest, the slots entered.
struct TileLanes {
  alignas(64) float down[kTile];
  alignas(64) float tf[kTile];
  alignas(64) float tl[kTile];
  alignas(64) std::uint32_t first[kTile];
  alignas(64) std::uint32_t entries[kTile];
};

// Solves the lanes of tile t (its rays tx, ty, tz) against the slots whose disc meets it, as
// vectors; returns how many lanes enter (padding lanes never do).
[[gnu::always_inline]] inline std::uint32_t solveTile(const TileJob& job, std::size_t t,
                                                      const float* __restrict tx,
                                                      const float* __restrict ty,
                                                      const float* __restrict tz,
                                                      TileLanes& lanes) noexcept {
  const float* __restrict cxs = job.cx;
  const float* __restrict cys = job.cy;
  const float* __restrict czs = job.cz;
  const float* __restrict qs = job.q;
  const Slope slope = job.slope;
  const Reach reach = job.reach;
  const std::size_t count = slotsOfTile(job, t);
  float* __restrict down = lanes.down;
  float* __restrict tf = lanes.tf;
  float* __restrict tl = lanes.tl;
  std::uint32_t* __restrict first = lanes.first;
  std::uint32_t* __restrict entries = lanes.entries;
  PRIVMAP_LANES for (std::size_t l = 0; l < kTile; ++l) {
    down[l] = downSlope(slope, tx[l], ty[l], tz[l]);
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
  const std::size_t base = t * kTile;
  std::uint32_t entering = 0;
  PRIVMAP_LANES for (std::size_t l = 0; l < kTile; ++l) {
    entries[l] = base + l < job.rays ? entries[l] : 0;  // padding lanes
    entering += entries[l] > 0;
  }
  return entering;
}

// Appends the entering lanes of the tile at bundle index `base` to the list at place n: a tile
// all of whose rays enter (the common case) as vectors, others lane by lane without a branch.
[[gnu::always_inline]] inline void appendTile(const FloatPose& pose, std::uint32_t base,
                                              const float* __restrict tx,
                                              const float* __restrict ty,
                                              const float* __restrict tz, const TileLanes& lanes,
                                              std::uint32_t entering, const EntryList& out,
                                              std::size_t n) noexcept {
  const float* __restrict tf = lanes.tf;
  const float* __restrict tl = lanes.tl;
  const std::uint32_t* __restrict first = lanes.first;
  const std::uint32_t* __restrict entries = lanes.entries;
  float* __restrict ox = out.dx + n;
  float* __restrict oy = out.dy + n;
  float* __restrict oz = out.dz + n;
  float* __restrict ot = out.t_first + n;
  float* __restrict ol = out.t_last + n;
  std::uint32_t* __restrict oi = out.index + n;
  std::uint32_t* __restrict om = out.meta + n;
  if (entering == kTile) {
    PRIVMAP_LANES for (std::size_t l = 0; l < kTile; ++l) {
      worldDirection(pose, tx[l], ty[l], tz[l], ox[l], oy[l], oz[l]);
      ot[l] = tf[l];
      ol[l] = tl[l];
      oi[l] = base + static_cast<std::uint32_t>(l);
      om[l] = first[l] << 1 | (entries[l] > 1);
    }
    return;
  }
  alignas(64) float wx[kTile], wy[kTile], wz[kTile];
  PRIVMAP_LANES for (std::size_t l = 0; l < kTile; ++l)
      worldDirection(pose, tx[l], ty[l], tz[l], wx[l], wy[l], wz[l]);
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

}  // namespace

// The hottest loop of the kernel. Each listed ray gets its world direction, its nearest and
// farthest entries, the slot of the nearest and whether it enters another sphere too. The arrays
// are padded by a tile: a whole tile may be written past the list's end.
[[gnu::target_clones("avx512f", "avx2", "default")]] std::size_t listEntries(
    const TileJob& job, const EntryList& out) noexcept {
  const FloatPose pose = job.pose;
  std::size_t n = 0;
  for (std::size_t k = 0; k < job.tile_n; ++k) {
    const std::size_t t = job.tiles[k];
    const std::uint32_t base = static_cast<std::uint32_t>(t * kTile);
    const float* __restrict tx = job.ux + base;
    const float* __restrict ty = job.uy + base;
    const float* __restrict tz = job.uz + base;
    TileLanes lanes;
    const std::uint32_t entering = solveTile(job, t, tx, ty, tz, lanes);
    if (entering == 0) continue;
    appendTile(pose, base, tx, ty, tz, lanes, entering, out, n);
    n += entering;
  }
  return n;
}

// countEntries: the same solve as listEntries, tallied per slot instead of listed.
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
      down[l] = downSlope(slope, tx[l], ty[l], tz[l]);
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

// Lane by lane in blocks of a tile; branch-free except for the rare block that mixes slots or holds
// a ray for the second stage.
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

}  // namespace privmap::kernels::detail
