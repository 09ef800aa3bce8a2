#pragma once
// Cross-checks of the batch validity checks (lanes) against the scalar checker: random
// states, states within a hair of a contact (where the lanes must defer to the scalar test),
// and random motions, on every instruction set this CPU has.

#include <gtest/gtest.h>

#include <random>
#include <span>
#include <vector>

#include "privmap/kernels/lane_collision.hpp"
#include "privmap/roadmap/configuration_checker.hpp"
#include "privmap/roadmap/motion_validation.hpp"
#include "privmap/roadmap/state_space.hpp"

namespace privmap::test {

/// The instruction sets to compare: the scalar checker first, then the lanes.
inline std::vector<kernels::LaneIsa> laneIsas() {
  std::vector<kernels::LaneIsa> isas{kernels::LaneIsa::Off, kernels::LaneIsa::Portable};
  if (kernels::cpuHasAvx512F()) isas.push_back(kernels::LaneIsa::Avx512);
  return isas;
}

/// Restores the process's instruction set when a test ends.
struct LaneIsaGuard {
  kernels::LaneIsa before = kernels::laneIsa();
  ~LaneIsaGuard() { kernels::setLaneIsa(before); }
};

/// `n` uniform states of the checker's group, one after another, a little beyond its bounds
/// (so some fail the bounds test).
inline std::vector<double> randomStates(const roadmap::ConfigurationChecker& c, std::size_t n,
                                        std::uint64_t seed) {
  const auto& g = c.group();
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-0.02, 1.02);
  std::vector<double> out(n * g.dimension());
  for (std::size_t s = 0; s < n; ++s)
    for (std::size_t i = 0; i < g.dimension(); ++i)
      out[s * g.dimension() + i] = g.lower[i] + (g.upper[i] - g.lower[i]) * u(rng);
  return out;
}

/// States on the segment between a valid and an invalid random state, bisected to within
/// 1e-13 of where the verdict flips, and a few steps of 1e-12 either side: contacts within the
/// lanes' margin.
inline std::vector<double> boundaryStates(const roadmap::ConfigurationChecker& c, std::size_t n,
                                          std::uint64_t seed) {
  const std::size_t d = c.group().dimension();
  auto ws = c.makeWorkspace();
  const std::vector<double> pool = randomStates(c, 40 * n, seed);
  std::vector<std::span<const double>> valid, invalid;
  for (std::size_t s = 0; s < 40 * n; ++s) {
    const std::span<const double> q(pool.data() + s * d, d);
    (c.isValid(q, ws) ? valid : invalid).push_back(q);
  }
  std::vector<double> out, q(d);
  for (std::size_t k = 0; k < n && !valid.empty() && !invalid.empty(); ++k) {
    const auto a = valid[k % valid.size()], b = invalid[(7 * k) % invalid.size()];
    double lo = 0.0, hi = 1.0;
    for (int it = 0; it < 60 && hi - lo > 1e-13; ++it) {
      const double mid = 0.5 * (lo + hi);
      roadmap::interpolate(a, b, mid, q);
      (c.isValid(q, ws) ? lo : hi) = mid;
    }
    for (int step = -3; step <= 3; ++step) {
      roadmap::interpolate(a, b, lo + 1e-12 * step, q);
      out.insert(out.end(), q.begin(), q.end());
    }
  }
  return out;
}

/// checkBatch and allValid give isValid's verdict for every state, in batches of every size.
inline void expectBatchVerdictsMatch(const roadmap::ConfigurationChecker& c,
                                     const std::vector<double>& states) {
  const LaneIsaGuard guard;
  const std::size_t d = c.group().dimension(), n = states.size() / d;
  auto ws = c.makeWorkspace();
  std::vector<std::uint8_t> expected(n);
  for (std::size_t s = 0; s < n; ++s) expected[s] = c.isValid({states.data() + s * d, d}, ws);
  for (const kernels::LaneIsa isa : laneIsas()) {
    kernels::setLaneIsa(isa);
    auto bws = c.makeBatchWorkspace();
    std::vector<std::uint8_t> got(n);
    std::size_t mismatches = 0;
    for (std::size_t s = 0, batch = 1; s < n; s += batch, batch = batch % kernels::kLanes + 1) {
      const std::size_t count = std::min(batch, n - s);
      const std::span<const double> rows(states.data() + s * d, count * d);
      c.checkBatch(rows, count, bws, got.data() + s);
      bool all = true;
      for (std::size_t k = 0; k < count; ++k) all = all && expected[s + k];
      EXPECT_EQ(c.allValid(rows, count, bws), all) << kernels::laneIsaName(isa) << " at " << s;
    }
    for (std::size_t s = 0; s < n; ++s) mismatches += got[s] != expected[s];
    EXPECT_EQ(mismatches, 0u) << kernels::laneIsaName(isa) << ": " << n << " states";
  }
}

/// motionValid gives the scalar checker's verdict on `n` motions between random valid states.
/// Returns how many of them were valid.
inline std::size_t expectMotionVerdictsMatch(const roadmap::ConfigurationChecker& c, std::size_t n,
                                             std::uint64_t seed, double resolution) {
  const LaneIsaGuard guard;
  const std::size_t d = c.group().dimension();
  auto ws = c.makeWorkspace();
  const std::vector<double> pool = randomStates(c, 8 * n, seed);
  std::vector<std::span<const double>> valid;
  for (std::size_t s = 0; s < 8 * n; ++s) {
    const std::span<const double> q(pool.data() + s * d, d);
    if (c.isValid(q, ws)) valid.push_back(q);
  }
  if (valid.size() < 2) return 0;
  std::vector<std::vector<std::uint8_t>> verdicts;
  for (const kernels::LaneIsa isa : laneIsas()) {
    kernels::setLaneIsa(isa);
    roadmap::MotionWorkspace mws(c);
    std::vector<std::uint8_t> v(n);
    for (std::size_t k = 0; k < n; ++k) {
      const auto a = valid[k % valid.size()], b = valid[(k * 7 + 1) % valid.size()];
      // Every third motion short, so both long blocked motions and short free ones occur.
      std::vector<double> end(b.begin(), b.end());
      if (k % 3 == 0) roadmap::interpolate(a, b, 0.1, end);
      v[k] = roadmap::motionValid(c, mws, a, end, resolution);
    }
    verdicts.push_back(std::move(v));
  }
  std::size_t valid_motions = 0;
  for (std::size_t k = 0; k < n; ++k) valid_motions += verdicts[0][k];
  for (std::size_t i = 1; i < verdicts.size(); ++i) {
    std::size_t mismatches = 0;
    for (std::size_t k = 0; k < n; ++k) mismatches += verdicts[i][k] != verdicts[0][k];
    EXPECT_EQ(mismatches, 0u) << kernels::laneIsaName(laneIsas()[i]) << ": " << n << " motions";
  }
  return valid_motions;
}

}  // namespace privmap::test
