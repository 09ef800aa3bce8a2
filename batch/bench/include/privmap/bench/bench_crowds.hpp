#pragma once
// `privmap bench crowds`: what one more crowd costs on a roadmap built without it, measured in
// one run on the work floor (scenes/workfloor.yaml, base_head, the group's default roadmap;
// 300 vertices quick).
//
// For crowds of 1, 2, 4, 8, 16, 32 and 64 people (1 and 8 quick), one seed: the crowd
// instance's time (mask the edges people stand on, label the rest with occlusion on and off),
// computed from scratch and grown from the previous size's crowd of the same seed (nested
// crowds: the same labels, work only near the new people), against a full rebuild for the same
// crowd (a roadmap built among the people, labelled with occlusion on and off, no culls), and
// their ratios (goal >= 5); the labelled segments and the
// labelling time per labelled segment and per roadmap segment, to see how labelling grows with
// N (it should grow far slower than N: the cull skips edges out of everyone's reach and the BVH
// keeps rays cheap). The
// per-roadmap envelopes (computed once for all crowds) are reported apart.

#include <cstddef>
#include <nlohmann/json.hpp>

namespace privmap::batch {

nlohmann::json benchCrowds(bool quick, std::size_t threads = 2);

}  // namespace privmap::batch
