#pragma once
// `privmap bench checker`: the batch (SIMD lane) validity checks against the scalar checker,
// on the same random states and motions, one thread, in one run.
//
// Per group (manipulation_3 / arm_torso and navigation_9 / base_head): 1 M uniform states and
// 100 k motions (from a valid state towards another, 0.1 to 1.0 long, both ends valid), checked
// by the scalar checker (PRIVMAP_LANES=off's path), the portable lanes and, where the CPU has
// it, the AVX-512 lanes. Reports checks per second of each (thread CPU time), the speed-ups
// over the scalar checker (goal: >= 5), and whether every verdict agrees (it must).

#include <nlohmann/json.hpp>

namespace privmap::batch {

/// quick: 20 k states and 2 k motions (a smoke test).
nlohmann::json benchChecker(bool quick);

}  // namespace privmap::batch
