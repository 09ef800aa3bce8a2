#pragma once
// A counter-based random stream for resampling: SplitMix64 (Steele, Lea, Flood 2014) started
// from a mix of (seed, stream, resample), so any resample's draws can be made alone, by any
// thread, in any order.

#include <cstdint>

namespace privmap::stats::detail {

__extension__ typedef unsigned __int128 Wide;  // GCC and Clang; the product of two u64s

inline std::uint64_t splitMix64(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

class ResampleStream {
 public:
  ResampleStream(std::uint64_t seed, std::uint64_t stream, std::uint64_t resample) {
    std::uint64_t mix = seed;
    state_ = splitMix64(mix) ^ stream;
    state_ = splitMix64(state_) ^ resample;
    splitMix64(state_);
  }
  /// Uniform in [0, n) by Lemire's multiply-shift (bias below n / 2^64, far under any
  /// resampling error).
  std::uint64_t below(std::uint64_t n) {
    return static_cast<std::uint64_t>((static_cast<Wide>(splitMix64(state_)) * n) >> 64);
  }

 private:
  std::uint64_t state_ = 0;
};

}  // namespace privmap::stats::detail
