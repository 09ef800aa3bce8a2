#pragma once
// Internal to the visibility kernel: the cull, the tile stage and the tally written in AVX-512F
// intrinsics (avx512.cpp, the one file compiled with AVX-512 flags). Call them only where
// cpuHasAvx512() holds (the kernel's avx512_). Each does the IEEE operations of its portable twin
// (tile_loops.hpp) in the same order, so every verdict and every listed ray is the same bits;
// only the bookkeeping differs (lane masks, compress).

#include <cstddef>
#include <cstdint>

#include "visibility/tile_job.hpp"

#if PRIVMAP_X86
namespace privmap::kernels::detail {

// cullRegions and the compaction into slots: the indices of the regions that meet the sector,
// ascending, into `region` (which has room for kCullWidth past the last region). Returns the
// slots.
std::size_t cullRegionsAvx512(const CullJob& job, std::uint32_t* region) noexcept;

// tileOverlaps, the verdicts as bits (tile t = bit t % 64 of word t / 64): slot_bits[s * words
// + w] for slot s, and tile_bits[w] for any slot.
void tileOverlapsAvx512(const OverlapJob& job, std::uint64_t* slot_bits,
                        std::uint64_t* tile_bits) noexcept;

// listEntries, reading the job's tile_bits and slot_bits.
std::size_t listEntriesAvx512(const TileJob& job, const EntryList& out) noexcept;

// tallyFirstStage.
std::uint32_t tallyFirstStageAvx512(const FirstStage& f, std::size_t& second) noexcept;

}  // namespace privmap::kernels::detail
#endif
