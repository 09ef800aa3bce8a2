#pragma once
// `privmap bench label`: labelling the shipped scenes' default roadmaps, measured in one run.
//
// Per case study (manipulation_1 and manipulation_3 / arm_torso, navigation_9 / base_head), on
// the group's default roadmap (300 vertices quick), with the default ray model (N = 1024,
// occlusion on):
//  - edges and segments labelled per second on `threads` threads and on 1, their ratio
//    (goal >= 1.85 on 2 cores), whether both wrote the same bytes, and the bytes per edge;
//    the same pass with occlusion off and with the analytic model, for comparison;
//  - on a sample of edges (every k-th, about 60,000 segments; 6,000 quick), in the thread's CPU
//    time: the labeller's time against the all-rays bound, raw Embree tracing every bundle ray
//    of every segment's midpoint (occluded, tfar = range), the least a labeller without culls
//    pays (goal >= 2);
//  - on the same sample, agreement of each segment's verdict (violating or not) with a
//    4,096-ray reference (goal >= 99.5%), and among the segments either model marks violating.

#include <cstddef>
#include <nlohmann/json.hpp>

namespace privmap::batch {

nlohmann::json benchLabel(bool quick, std::size_t threads = 2);

}  // namespace privmap::batch
