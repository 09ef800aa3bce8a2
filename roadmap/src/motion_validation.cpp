#include "privmap/roadmap/motion_validation.hpp"

#include <bit>
#include <cmath>

#include "privmap/roadmap/state_space.hpp"

namespace privmap::roadmap {

std::size_t motionSegments(double length, double resolution) noexcept {
  if (!(length > 0.0)) return 1;
  const double n = std::ceil(length / resolution);
  return n < 1.0 ? 1 : static_cast<std::size_t>(n);
}

bool motionValid(const ConfigurationChecker& checker, MotionWorkspace& ws,
                 std::span<const double> a, std::span<const double> b, double resolution) noexcept {
  const std::size_t n = motionSegments(euclideanDistance(a, b), resolution);
  if (n < 2) return true;
  const double inv = 1.0 / static_cast<double>(n);
  const std::size_t d = a.size();
  std::size_t batched = 0;
  const auto flush = [&] {
    ws.states_checked += batched;
    const bool ok = checker.allValid(ws.states, batched, ws.batch);
    batched = 0;
    return ok;
  };
  // Coarse to fine: the points i with i mod 2·step == step, for step = 2^m, …, 2, 1. Every
  // interior index 1 … n − 1 is visited exactly once.
  for (std::size_t step = std::bit_floor(n - 1); step >= 1; step >>= 1) {
    for (std::size_t i = step; i < n; i += 2 * step) {
      interpolate(a, b, static_cast<double>(i) * inv,
                  std::span<double>(ws.states.data() + batched * d, d));
      if (++batched == kernels::kLanes && !flush()) return false;
    }
  }
  return batched == 0 || flush();
}

double lastValidFraction(const ConfigurationChecker& checker, MotionWorkspace& ws,
                         std::span<const double> a, std::span<const double> b,
                         double resolution) noexcept {
  const std::size_t n = motionSegments(euclideanDistance(a, b), resolution);
  const double inv = 1.0 / static_cast<double>(n);
  for (std::size_t i = 1; i < n; ++i) {
    interpolate(a, b, static_cast<double>(i) * inv, ws.q);
    ++ws.states_checked;
    if (!checker.isValid(ws.q, ws.checker)) return static_cast<double>(i - 1) * inv;
  }
  return 1.0;
}

}  // namespace privmap::roadmap
