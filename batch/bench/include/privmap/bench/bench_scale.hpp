#pragma once
// `privmap bench scale`: how each stage grows with the roadmap.
//
// manipulation_3 / arm_torso at 1,000, 4,000 and 16,000 vertices (and 64,000 with `large`):
// the parallel build, the labels (rays, occlusion, default settings) and a sweep of 100
// queries × the paper's 7 weights, each on `threads` threads, with the process's peak resident
// memory after each size. The growth exponent b of each stage's time ~ a·N^b is fitted by least
// squares on log–log and printed; scripts/plot_scale.py draws the table.

#include <cstddef>
#include <nlohmann/json.hpp>

namespace privmap::batch {

/// quick: 300 and 600 vertices (a smoke test).
nlohmann::json benchScale(bool quick, bool large, std::size_t threads = 2);

/// The least-squares slope of log(y) against log(x) (points with x, y > 0).
double growthExponent(const std::vector<double>& x, const std::vector<double>& y);

}  // namespace privmap::batch
