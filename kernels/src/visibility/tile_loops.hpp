#pragma once
// Internal to the visibility kernel: the portable loops of the cull and the tile stage
// (tile_loops.cpp). Plain C++ that the compiler vectorises, each function cloned for AVX-512,
// AVX2 and the baseline (target_clones, picked at load time). avx512.hpp has the same steps
// written in AVX-512 intrinsics; both give the same bits.

#include <cstddef>
#include <cstdint>

#include "visibility/tile_job.hpp"

namespace privmap::kernels::detail {

// The exact cull over every region, padding included: meets[i] = whether sphere i meets the
// sector.
void cullRegions(const CullJob& job, std::uint64_t* meets) noexcept;

// overlap[s * tiles + t] = whether slot s's angular disc meets tile t's bounding cone;
// any[t] = whether some slot's does.
void tileOverlaps(const OverlapJob& job, std::uint8_t* overlap, std::uint8_t* any) noexcept;

// The first-stage list: every ray that enters a sphere (before the range and the floor), in
// bundle order. Returns the list's length.
std::size_t listEntries(const TileJob& job, const EntryList& out) noexcept;

// Without occlusion every entry counts: counts[s] += the rays entering slot s; returns the rays
// entering some slot.
std::uint32_t countEntries(const TileJob& job, std::uint32_t* counts) noexcept;

// Tallies the first stage's answers (see FirstStage); `second` receives the second stage's
// length. Returns the clear rays.
std::uint32_t tallyFirstStage(const FirstStage& f, std::size_t& second) noexcept;

}  // namespace privmap::kernels::detail
