// The lane loops for AVX-512F: the only lane file compiled with -mavx512f
// (kernels/CMakeLists.txt). The driver calls them only where cpuHasAvx512() holds.
#include "lanes/lane_loops.hpp"

namespace privmap::kernels::detail {
#define PRIVMAP_LANE_BYTES 64  // AVX-512: 8 doubles a vector
#define PRIVMAP_LANE_NAMESPACE lanes_avx512
#include "lanes/lane_loops.inc"
}  // namespace privmap::kernels::detail
