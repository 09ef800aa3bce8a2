#pragma once
// A study's `planners:` entry in an experiment file (experiment.hpp documents the format).

#include "privmap/experiment/experiment.hpp"
#include "privmap/foundation/yaml_input.hpp"

namespace privmap::batch {

/// `planners: true` (the default planner study), `planners: false` (none), or a map of the
/// fields experiment.hpp lists; nullopt for false. `study` gives the queries' seed and the
/// most queries a planner study may take (its own). Fails (InputError at the field) on an
/// unknown planner, a budget that is not a number > 0, more queries than the study has, or
/// anything else requireValidPlannerStudySettings refuses.
std::optional<PlannerStudySettings> readStudyPlanners(const yaml::YamlNode& node,
                                                      const Study& study);

}  // namespace privmap::batch
