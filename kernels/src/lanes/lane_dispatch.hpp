#pragma once
// Internal: the lane loops of the instruction set laneIsa() names.

#include "lanes/lane_loops.hpp"

namespace privmap::kernels::detail {

struct LaneLoops {
  void (*fk)(const FkJob&) noexcept;
  void (*place)(const PlaceJob&) noexcept;
  void (*obstacles)(const WorldJob&, const ObstacleJob&) noexcept;
  void (*pairs)(const PairJob&) noexcept;
};

LaneLoops laneLoops() noexcept;

}  // namespace privmap::kernels::detail
