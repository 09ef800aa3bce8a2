#pragma once
// Internal to the visibility kernel: one Workspace's arrays (VisibilityKernel::Workspace holds
// them), and the per-slot steps that the kernel's run and the exhaustive reference share.

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "privmap/kernels/visibility.hpp"
#include "visibility/embree_trace.hpp"

namespace privmap::kernels::detail {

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

  VisibilityBuffers(std::size_t regions, std::size_t padded_regions, std::size_t rays);
  std::size_t capacity() const noexcept;
};

// Fills slot s of the buffers for region r seen from the pose: the sphere in the camera frame
// and its angular disc.
void prepareSlot(VisibilityBuffers& b, std::size_t s, std::uint32_t r, const RegionSpheres& regions,
                 const Eigen::Vector3d& apex, const Eigen::Matrix3d& frame) noexcept;

// The regions of the first `slots` slots that some ray sees, with their counts, and the exposure.
void writeResult(const VisibilityBuffers& b, std::size_t slots, std::uint32_t exposed,
                 std::size_t bundle_size, PoseVisibility& out) noexcept;

void clearResult(PoseVisibility& out) noexcept;

}  // namespace privmap::kernels::detail
