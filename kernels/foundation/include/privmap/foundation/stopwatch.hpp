#pragma once
// Wall-clock timing of stages, for reports (never part of a result that must be reproducible).

#include <chrono>

namespace privmap {

using Clock = std::chrono::steady_clock;

/// Seconds since `start`.
inline double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

}  // namespace privmap
