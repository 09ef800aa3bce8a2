#pragma once
// `privmap bench visibility`: the accuracy curve that justifies the default bundle size, and
// the visibility kernel's speed against raw Embree, all measured in one run.
//
// Per case study (navigation_9 / base_head, manipulation_3 / arm_torso), on random group
// configurations within the bounds (not collision-checked), through FK to the camera pose:
//  - "agreement": for N = 16, 32, ..., 4096, the share of poses on which the ray model without
//    occlusion sees exactly the regions the analytic model sees (100,000 poses; 4,000 quick),
//    with the deepest penetration (metres) of a sphere into the sector that the rays missed,
//    and a count of poses where rays saw a region the analytic model did not (must be 0).
//  - "speed", at the default N with occlusion, on one set of poses (20,000; 1,000 quick), each
//    measurement the best of 3 interleaved repetitions, in the thread's CPU time:
//    (a) kernel rays/s (its whole time, culls included, over the rays it traced) against raw
//        Embree tracing the identical rays with the identical calls (goal >= 0.8);
//    (b) kernel poses/s against the all-rays bound: raw Embree tracing every bundle ray of
//        every pose (occluded, tfar = range), the least any non-culling kernel pays (goal >= 2);
//        with the share of poses whose answers equal the exhaustive, cull-free reference;
//    (c) analytic poses/s;
//    plus the same for 8-wide packets and single rays, and rtcIntersect16 against
//    rtcOccluded16 on the first-stage rays.

#include <nlohmann/json.hpp>

namespace privmap::batch {

nlohmann::json benchVisibility(bool quick);

}  // namespace privmap::batch
