#pragma once
// The environment variable PRIVMAP_LANES, which picks the lanes' instruction set
// (lane_collision.hpp: laneIsa()), checked before any lane runs.

#include <string>

namespace privmap::kernels {

/// What is wrong with PRIVMAP_LANES, as one line ("PRIVMAP_LANES: …"), or empty when it is
/// unset, empty, "portable", "off", or "avx512" on a CPU with AVX-512F. laneIsa() falls back to
/// its default for anything else, so commands refuse it up front.
std::string laneIsaEnvironmentProblem();

}  // namespace privmap::kernels
