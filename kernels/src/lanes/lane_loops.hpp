#pragma once
// Internal: the lane loops (lane_loops.inc), once per instruction set. The driver
// (lane_collision.cpp) calls the AVX-512 copy only where the CPU has AVX-512F.

#include "lanes/lane_job.hpp"

namespace privmap::kernels::detail {

#define PRIVMAP_DECLARE_LANE_LOOPS(ns)                                        \
  namespace ns {                                                              \
  void fkLanes(const FkJob& job) noexcept;                                    \
  void placeLanes(const PlaceJob& job) noexcept;                              \
  void obstacleLanes(const WorldJob& world, const ObstacleJob& job) noexcept; \
  void pairLanes(const PairJob& job) noexcept;                                \
  }
PRIVMAP_DECLARE_LANE_LOOPS(lanes_portable)
#if PRIVMAP_LANES_AVX512
PRIVMAP_DECLARE_LANE_LOOPS(lanes_avx512)
#endif
#undef PRIVMAP_DECLARE_LANE_LOOPS

}  // namespace privmap::kernels::detail
