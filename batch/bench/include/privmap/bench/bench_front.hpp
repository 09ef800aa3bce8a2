#pragma once
// `privmap bench front`: every weight at once against sweeping weights, measured in one run on
// the same roadmaps and queries: manipulation_3 / arm_torso and navigation_9 / base_head with
// their default roadmaps, and a 16,000-vertex arm_torso roadmap of manipulation_3 (200 and
// 600 vertices quick), labelled with the default rays model.
//
// Per roadmap, on 100 random-configuration queries (10 quick), threads as given:
//  (a) the hull per query against a dense sweep of 1,000 weights log-spaced over both sides
//      (|w| from 1 to 1,000, on 20 of the queries; 3 quick), every dense answer compared with
//      the hull's lookup at its weight: the same path, a tie (another path of equal cost, to
//      1e-12), or a disagreement (must be 0); goal: hull ≥ 50× faster per query;
//  (b) the hull against the paper's 7-weight sweep on all queries (goal: ≤ 4× its time);
//      and at 200 random weights per query (sign and log10 |w| in [0, 3] uniform), the largest
//      relative difference between Dijkstra's cost and the lookup path's;
//  (c) the full front per query as the stage computes it (the bounds, the hull, then BOA*
//      started from the hull) and its size, against label-setting with the textbook dominance
//      checks (label_setting_baseline.hpp) on 10 queries (2 quick), single-threaded, with equal
//      fronts: plain (Martins; goal: ≥ 10× slower than everything the stage pays), goal-pruned,
//      and NAMOA* given what BOA* is given (against BOA* alone: what its O(1) checks save).
// Short measurements (hulls, the 7-weight sweep, BOA*) are the best of three runs.

#include <cstddef>
#include <nlohmann/json.hpp>

namespace privmap::batch {

nlohmann::json benchFront(bool quick, std::size_t threads = 2);

}  // namespace privmap::batch
