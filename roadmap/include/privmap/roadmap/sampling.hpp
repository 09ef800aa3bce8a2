#pragma once
// Uniform samples of a state space that do not depend on thread scheduling.
//
// Sample i of a seed is a pure function of (seed, i): coordinate j is the SplitMix64 output at
// position i·d + j of the stream keyed by the seed. Any thread may draw any sample, in any
// order, and get the same numbers.

#include <cstdint>
#include <span>

#include "privmap/roadmap/state_space.hpp"

namespace privmap::roadmap {

/// SplitMix64's finaliser (Steele, Lea, Flood 2014): a bijective 64-bit mixer.
constexpr std::uint64_t splitmix64(std::uint64_t x) noexcept {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

class IndexedSampler {
 public:
  /// `stream` separates independent uses of one seed (roadmap vertices, queries, tests).
  IndexedSampler(const GroupStateSpace& space, std::uint64_t seed,
                 std::uint64_t stream = 0) noexcept
      : space_(&space), key_(splitmix64(splitmix64(seed) ^ (stream * 0xd1b54a32d192ed03ULL))) {}

  /// Writes sample `index` into q (size d), uniform in the bounds.
  void sample(std::uint64_t index, std::span<double> q) const noexcept {
    const std::size_t d = space_->dimension();
    for (std::size_t j = 0; j < d; ++j) {
      const std::uint64_t bits = splitmix64(key_ + (index * d + j) * 0x9e3779b97f4a7c15ULL);
      const double u = static_cast<double>(bits >> 11) * 0x1.0p-53;  // [0, 1)
      q[j] = space_->lower[j] + u * (space_->upper[j] - space_->lower[j]);
    }
  }

 private:
  const GroupStateSpace* space_;
  std::uint64_t key_;
};

}  // namespace privmap::roadmap
