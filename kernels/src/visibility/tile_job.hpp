#pragma once
// Internal to the visibility kernel: the plain data its stages hand each other, shared by the
// portable loops (tile_loops.cpp), the AVX-512 loops (avx512.cpp) and the kernel (kernel.cpp).
//
// Data only, on purpose: avx512.cpp is compiled with -mavx512f, and any inline function it
// compiles (a member function, a helper, a std:: template) is emitted as a weak symbol that the
// linker may pick for every other translation unit too, running AVX-512 code on a CPU without
// it (an ODR violation that no diagnostic reports). So avx512.cpp includes only this header and
// <immintrin.h> (whose intrinsics are always inlined, never emitted); this header defines no
// function and includes only <cstddef>, <cstdint> and <limits> (for a constant folded at compile
// time). `nm -C` of avx512.cpp's object lists no weak symbol. The arithmetic the portable files
// share (entry_math.hpp) is in an anonymous namespace, one private copy per file.

#include <cstddef>
#include <cstdint>
#include <limits>

#if defined(__x86_64__) || defined(__i386__)
#define PRIVMAP_X86 1  // avx512.cpp is compiled (kernels/CMakeLists.txt): the AVX-512 loops exist
#else
#define PRIVMAP_X86 0
#endif

// Before a loop over the lanes of a tile: GCC would otherwise unroll a 16-trip loop completely
// before the vectoriser sees it, and then rarely rebuild the vectors (it then runs lane by lane,
// with a branch per lane).
#define PRIVMAP_LANES _Pragma("GCC unroll 1")

namespace privmap::kernels::detail {

constexpr float kInfF = std::numeric_limits<float>::infinity();
// Rays per tile: RayBundle::kTile (checked where both are visible, in tile_loops.cpp).
constexpr std::size_t kTile = 16;
// Regions are culled a whole vector of doubles at a time (8 in AVX-512): the kernel pads them.
constexpr std::size_t kCullWidth = 8;

// What stops a ray before a sphere entry at distance t: the range, and the floor (the solid
// z < h). The floor test is t·(-dz) <= apex height above the floor, a product rather than a
// quotient; above = +inf switches it off, above < 0 (apex under the floor) stops every ray.
struct Reach {
  float range;
  float above;
};

// Where the floor test needs the ray's downward slope: max(0, -dz), dz its world z component
// (downSlope in entry_math.hpp).
struct Slope {
  float r0, r1, r2;  // row 2 of the world <- camera frame
};

// The pose in float, as every ray sees it (floatPose and worldDirection in entry_math.hpp).
struct FloatPose {
  float o[3];
  float f[3][3];  // world <- camera
};

// The exact cull's inputs: the region arrays padded to whole vectors, the apex, the unit axis and
// the sector's constants (SectorConstants in sector_math.hpp).
struct CullJob {
  const double* x;
  const double* y;
  const double* z;
  const double* r;
  std::size_t n;     // the padded count, a multiple of kCullWidth
  std::size_t real;  // the regions: the rest are padding
  double px, py, pz;
  double ax, ay, az;
  double cos_half, sin_half, range;
};

// The tiles' bounding cones (RayBundle::TileBounds) against the slots' angular discs.
struct OverlapJob {
  const double* tile_x;
  const double* tile_y;
  const double* tile_z;
  const double* tile_cos;
  const double* tile_sin;
  std::size_t tiles;
  const double* wx;  // unit direction to the slot's centre (camera frame)
  const double* wy;
  const double* wz;
  const double* cos_disc;  // < -1: the apex is inside the sphere
  const double* sin_disc;
  std::size_t slots;
};

// One pose's tile loop: the bundle (camera frame); the tiles to visit and the slots to solve in
// each, as the overlaps found them (the portable loops read a tile list and overlap bytes, the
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

// The first-stage list the tile loop writes: per ray that enters a sphere, in bundle order. The
// arrays are padded by a tile: a whole tile may be written past the list's end.
struct EntryList {
  float* dx;  // world direction
  float* dy;
  float* dz;
  float* t_first;  // nearest and farthest entry
  float* t_last;
  std::uint32_t* index;  // bundle index
  std::uint32_t* meta;   // slot of the nearest entry << 1 | enters another
};

// The first stage's answers, tallied: a clear ray (not blocked, or entering at the apex, whatever
// Embree says) sees its nearest slot, and one that enters another sphere too joins the second
// stage (its place in the list is appended to `second`). In blocks of 16 list places: the arrays
// are padded by a tile, and places past the end are masked off.
struct FirstStage {
  const float* answers;  // what Embree left in tfar (-inf: blocked)
  const float* t_first;
  const std::uint32_t* meta;
  std::size_t n;
  std::uint32_t* count;   // per slot
  std::uint32_t* second;  // the second stage's places in the list
};

}  // namespace privmap::kernels::detail
