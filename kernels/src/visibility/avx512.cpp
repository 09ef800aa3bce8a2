// The visibility kernel's AVX-512 loops: the only file compiled with AVX-512 flags
// (kernels/CMakeLists.txt: -mavx512f -mpopcnt, exactly what cpuHasAvx512() checks, so nothing
// here needs more than the CPUs it runs on have). The kernel calls these only where the CPU has
// AVX-512F; elsewhere it runs tile_loops.cpp, with the same answers.
//
// What this file may include and define is restricted (see tile_job.hpp): every helper is
// static-like (anonymous namespace) and the only headers are tile_job.hpp (data, no function)
// and <immintrin.h> (intrinsics, always inlined), so no AVX-512 copy of an inline function can
// be picked by the linker for the portable code. Do not include Eigen, the standard containers
// or algorithms, or entry_math.hpp here.
//
// The arithmetic is that of the portable loops (ballMeetsSector, sphereEntry, downSlope,
// worldDirection), operation by operation in the same order: IEEE double or single precision, no
// FMA (-ffp-contract=off here too: GCC's intrinsics are plain vector operators it could
// otherwise contract), a correctly rounded sqrt, a ? b : c as a masked move.

#include "visibility/avx512.hpp"

#include <immintrin.h>

namespace privmap::kernels::detail {

// cullRegions: the verdicts stay in a lane mask, 8 regions a vector, and the indices of those that
// meet the sector are compressed into `region`. The arithmetic is meridian's and
// ballMeetsSector's.
std::size_t cullRegionsAvx512(const CullJob& job, std::uint32_t* __restrict region) noexcept {
  const double* __restrict x = job.x;
  const double* __restrict y = job.y;
  const double* __restrict z = job.z;
  const double* __restrict r = job.r;
  const std::size_t n = job.n, real = job.real;
  const __m512d zero = _mm512_setzero_pd();
  const __m512i sign = _mm512_set1_epi64(static_cast<long long>(0x8000000000000000ull));
  const __m512d vpx = _mm512_set1_pd(job.px), vpy = _mm512_set1_pd(job.py),
                vpz = _mm512_set1_pd(job.pz);
  const __m512d ux = _mm512_set1_pd(job.ax), uy = _mm512_set1_pd(job.ay),
                uz = _mm512_set1_pd(job.az);
  const __m512d sin_half = _mm512_set1_pd(job.sin_half), cos_half = _mm512_set1_pd(job.cos_half);
  const __m512d range = _mm512_set1_pd(job.range);
  const __m512d two_range = _mm512_set1_pd(2.0 * job.range);
  const __m512d range2 = _mm512_set1_pd(job.range * job.range);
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

// tileOverlaps, 8 tiles a vector: same arithmetic, same order, so the same verdicts.
void tileOverlapsAvx512(const OverlapJob& job, std::uint64_t* __restrict slot_bits,
                        std::uint64_t* __restrict tile_bits) noexcept {
  const std::size_t tile_count = job.tiles;
  const std::size_t words = (tile_count + 63) / 64;
  for (std::size_t w = 0; w < words; ++w) tile_bits[w] = 0;
  for (std::size_t s = 0; s < job.slots; ++s) {
    const __m512d x = _mm512_set1_pd(job.wx[s]), y = _mm512_set1_pd(job.wy[s]),
                  z = _mm512_set1_pd(job.wz[s]);
    const __m512d c = _mm512_set1_pd(job.cos_disc[s]), sn = _mm512_set1_pd(job.sin_disc[s]);
    const bool everywhere = job.cos_disc[s] < -1.0;  // the apex is inside the sphere
    for (std::size_t w = 0; w < words; ++w) {
      std::uint64_t bits = 0;
      for (std::size_t j = 0; j < 64 && w * 64 + j < tile_count; j += 8) {
        const std::size_t t = w * 64 + j;
        const __mmask8 live =
            static_cast<__mmask8>(tile_count - t >= 8 ? 0xffu : (1u << (tile_count - t)) - 1u);
        const __m512d cg = _mm512_maskz_loadu_pd(live, job.tile_cos + t);
        const __m512d sg = _mm512_maskz_loadu_pd(live, job.tile_sin + t);
        const __m512d cos_sum = _mm512_sub_pd(_mm512_mul_pd(c, cg), _mm512_mul_pd(sn, sg));
        const __m512d dot = _mm512_add_pd(
            _mm512_add_pd(_mm512_mul_pd(_mm512_maskz_loadu_pd(live, job.tile_x + t), x),
                          _mm512_mul_pd(_mm512_maskz_loadu_pd(live, job.tile_y + t), y)),
            _mm512_mul_pd(_mm512_maskz_loadu_pd(live, job.tile_z + t), z));
        const __mmask8 meets =
            everywhere ? live : _mm512_mask_cmp_pd_mask(live, dot, cos_sum, _CMP_GE_OQ);
        bits |= static_cast<std::uint64_t>(meets) << j;
      }
      slot_bits[s * words + w] = bits;
      tile_bits[w] |= bits;
    }
  }
}

namespace {

// The pose's constants, as vectors.
struct PoseVectors {
  __m512 zero, inf;
  __m512i sign;
  __m512 range, above;  // Reach
  __m512 r0, r1, r2;    // Slope
  __m512 f[3][3];       // FloatPose::f
  __m512i lanes, one;
};

[[gnu::always_inline]] inline PoseVectors poseVectors(const TileJob& job) noexcept {
  PoseVectors v;
  v.zero = _mm512_setzero_ps();
  v.inf = _mm512_set1_ps(kInfF);
  v.sign = _mm512_set1_epi32(static_cast<int>(0x80000000u));
  v.range = _mm512_set1_ps(job.reach.range);
  v.above = _mm512_set1_ps(job.reach.above);
  v.r0 = _mm512_set1_ps(job.slope.r0);
  v.r1 = _mm512_set1_ps(job.slope.r1);
  v.r2 = _mm512_set1_ps(job.slope.r2);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) v.f[i][j] = _mm512_set1_ps(job.pose.f[i][j]);
  v.lanes = _mm512_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15);
  v.one = _mm512_set1_epi32(1);
  return v;
}

// One tile as lane masks: the nearest and farthest entry, the slot of the nearest, which lanes
// enter some slot and which more than one.
struct TileVectors {
  __m512 tf, tl;
  __m512i first;
  __mmask16 any, multiple;
};

// Solves the tile of bit `bit` of word w (rays ux, uy, uz) against the slots whose disc meets it.
[[gnu::always_inline]] inline TileVectors solveTileAvx512(const TileJob& job, const PoseVectors& v,
                                                          std::size_t w, std::size_t bit, __m512 ux,
                                                          __m512 uy, __m512 uz) noexcept {
  // downSlope: down = -(r0 ux + r1 uy + r2 uz), then down > 0 ? down : 0.
  __m512 down = _mm512_castsi512_ps(
      _mm512_xor_si512(_mm512_castps_si512(_mm512_add_ps(
                           _mm512_add_ps(_mm512_mul_ps(v.r0, ux), _mm512_mul_ps(v.r1, uy)),
                           _mm512_mul_ps(v.r2, uz))),
                       v.sign));
  down = _mm512_maskz_mov_ps(_mm512_cmp_ps_mask(down, v.zero, _CMP_GT_OQ), down);
  TileVectors tile{v.inf, v.zero, _mm512_setzero_si512(), 0, 0};
  const std::size_t words = job.tile_words;
  for (std::size_t s = 0; s < job.slots; ++s) {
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
    const __m512 root = _mm512_maskz_sqrt_ps(_mm512_cmp_ps_mask(disc, v.zero, _CMP_GT_OQ), disc);
    const bool inside = qs <= 0.0f;
    const __m512 te = inside ? v.zero : _mm512_sub_ps(b, root);
    const __mmask16 enters =
        inside ? static_cast<__mmask16>(0xffff)
               : static_cast<__mmask16>(_mm512_cmp_ps_mask(b, v.zero, _CMP_GT_OQ) &
                                        _mm512_cmp_ps_mask(disc, v.zero, _CMP_GE_OQ));
    const __mmask16 ok = enters & _mm512_cmp_ps_mask(te, v.range, _CMP_LT_OQ) &
                         _mm512_cmp_ps_mask(_mm512_mul_ps(te, down), v.above, _CMP_LE_OQ);
    const __mmask16 nearer = ok & _mm512_cmp_ps_mask(te, tile.tf, _CMP_LT_OQ);
    tile.tf = _mm512_mask_mov_ps(tile.tf, nearer, te);
    tile.first = _mm512_mask_mov_epi32(tile.first, nearer, _mm512_set1_epi32(static_cast<int>(s)));
    tile.tl = _mm512_mask_mov_ps(tile.tl, ok & _mm512_cmp_ps_mask(te, tile.tl, _CMP_GT_OQ), te);
    tile.multiple |= tile.any & ok;
    tile.any |= ok;
  }
  return tile;
}

// Appends the lanes `any` of the tile at bundle index `base` to the list at place n: compressed
// in registers, then whole-vector stores (the list is padded by a tile).
[[gnu::always_inline]] inline void appendTileAvx512(const PoseVectors& v, std::size_t base,
                                                    __m512 ux, __m512 uy, __m512 uz,
                                                    const TileVectors& tile, const EntryList& out,
                                                    std::size_t n) noexcept {
  const __mmask16 any = tile.any;
  const __mmask16 multiple = tile.multiple & any;
  // worldDirection
  __m512 w[3];
  for (int i = 0; i < 3; ++i)
    w[i] = _mm512_add_ps(_mm512_add_ps(_mm512_mul_ps(v.f[i][0], ux), _mm512_mul_ps(v.f[i][1], uy)),
                         _mm512_mul_ps(v.f[i][2], uz));
  const __m512i mk =
      _mm512_or_si512(_mm512_add_epi32(tile.first, tile.first),  // slot << 1 | multiple
                      _mm512_maskz_mov_epi32(multiple, v.one));
  const __m512i idx = _mm512_add_epi32(_mm512_set1_epi32(static_cast<int>(base)), v.lanes);
  _mm512_storeu_ps(out.dx + n, _mm512_maskz_compress_ps(any, w[0]));
  _mm512_storeu_ps(out.dy + n, _mm512_maskz_compress_ps(any, w[1]));
  _mm512_storeu_ps(out.dz + n, _mm512_maskz_compress_ps(any, w[2]));
  _mm512_storeu_ps(out.t_first + n, _mm512_maskz_compress_ps(any, tile.tf));
  _mm512_storeu_ps(out.t_last + n, _mm512_maskz_compress_ps(any, tile.tl));
  _mm512_storeu_si512(out.index + n, _mm512_maskz_compress_epi32(any, idx));
  _mm512_storeu_si512(out.meta + n, _mm512_maskz_compress_epi32(any, mk));
}

}  // namespace

// listEntries, one tile = one vector of 16 lanes: lane masks instead of per-lane flags, and
// compress to append the entering lanes of a tile.
std::size_t listEntriesAvx512(const TileJob& job, const EntryList& out) noexcept {
  const PoseVectors v = poseVectors(job);
  std::size_t n = 0;
  for (std::size_t w = 0; w < job.tile_words; ++w) {
    for (std::uint64_t visit = job.tile_bits[w]; visit != 0; visit &= visit - 1) {
      const std::size_t bit = static_cast<std::size_t>(__builtin_ctzll(visit));
      const std::size_t base = (w * 64 + bit) * kTile;
      const __m512 ux = _mm512_loadu_ps(job.ux + base);
      const __m512 uy = _mm512_loadu_ps(job.uy + base);
      const __m512 uz = _mm512_loadu_ps(job.uz + base);
      TileVectors tile = solveTileAvx512(job, v, w, bit, ux, uy, uz);
      if (base + kTile > job.rays)  // padding lanes of the last tile
        tile.any &= static_cast<__mmask16>((1u << (job.rays - base)) - 1u);
      if (tile.any == 0) continue;
      appendTileAvx512(v, base, ux, uy, uz, tile, out, n);
      n += static_cast<std::size_t>(__builtin_popcount(tile.any));
    }
  }
  return n;
}

// tallyFirstStage in AVX-512 lane masks.
std::uint32_t tallyFirstStageAvx512(const FirstStage& f, std::size_t& second) noexcept {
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
    const std::size_t m = f.n - base < kTile ? f.n - base : kTile;  // not std::min: see the top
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

}  // namespace privmap::kernels::detail
