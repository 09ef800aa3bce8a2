#pragma once
// The PRM* neighbour rule, named (as OMPL's KStarStrategy and VAMP's PRMStarNeighborParams do).
//
// Karaman and Frazzoli, "Sampling-based algorithms for optimal motion planning", IJRR 2011:
// connecting each of n samples to its k(n) = ceil(e (1 + 1/d) ln n) nearest neighbours makes the
// roadmap asymptotically optimal. The constant is written e + e/d, as OMPL computes it, so both
// builders pick the same k for the same n.

#include <cmath>
#include <cstddef>
#include <numbers>

namespace privmap::roadmap {

struct KStarRule {
  std::size_t dimension = 1;

  double constant() const noexcept {
    return std::numbers::e + std::numbers::e / static_cast<double>(dimension);
  }
  /// Neighbours to connect for a roadmap of n vertices (never more than the n − 1 others).
  std::size_t k(std::size_t n) const noexcept {
    if (n < 2) return 0;
    const auto k =
        static_cast<std::size_t>(std::ceil(constant() * std::log(static_cast<double>(n))));
    return k < n - 1 ? k : n - 1;
  }
};

}  // namespace privmap::roadmap
