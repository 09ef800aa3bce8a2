#pragma once
// `privmap bench roadmap`: both builders on the same N in one run.
//
// Per group (manipulation_3 / arm_torso and navigation_9 / base_head): build time of OMPL's
// PRMstar (serial) and of the parallel builder on `threads` threads and on 1 thread, their
// ratios (goal: OMPL / parallel >= 1.8 on 2 cores), candidate edges validated per second, the
// roadmap file's bytes per edge, and the share of 100 random queries the parallel roadmap
// connects. Each build also reports its CPU seconds and cores_used = CPU / wall: on a shared
// machine a cores_used well below the thread count means the ratio was measured starved.

#include <cstddef>
#include <nlohmann/json.hpp>

namespace privmap::batch {

/// quick: N = 300 (a smoke test, a few seconds); otherwise each group's default N.
nlohmann::json benchRoadmap(bool quick, std::size_t threads = 2);

}  // namespace privmap::batch
