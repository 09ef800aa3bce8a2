#pragma once
// A study's `fronts:` entry in an experiment file (experiment.hpp documents the format).

#include "privmap/experiment/experiment.hpp"
#include "privmap/foundation/yaml_input.hpp"

namespace privmap::batch {

/// `fronts: true` (the hull per query), `fronts: false` (none), or `fronts: {full: true,
/// budgets: [1.05, 1.1, 1.2, 1.4]}`; nullopt for false. Fails (InputError at the field) on
/// anything else, a budget ≤ 1 or repeated, or budgets without the full front.
std::optional<StudyFronts> readStudyFronts(const yaml::YamlNode& node);

}  // namespace privmap::batch
