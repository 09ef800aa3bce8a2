// The lane loops for every x86-64 CPU (or any other target): the baseline instruction set.
#include "lanes/lane_loops.hpp"

namespace privmap::kernels::detail {
#define PRIVMAP_LANE_BYTES 16  // SSE2: 2 doubles a vector
#define PRIVMAP_LANE_NAMESPACE lanes_portable
#include "lanes/lane_loops.inc"
}  // namespace privmap::kernels::detail
