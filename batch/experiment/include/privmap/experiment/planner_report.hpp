#pragma once
// The report's planner section (report.md of `privmap run`): per study with a planner study,
// its figure, a row per planner × objective, and the two answers it is there for — how much
// the privacy-agnostic planners let the camera see beyond what their length needs, and how
// close the privacy-aware ones come to the roadmap's front within their time budget.

#include <ostream>

#include "privmap/experiment/run_report.hpp"

namespace privmap::batch {

/// "### OMPL planners" for one study (nothing when it has no planner study).
void plannerSection(std::ostream& md, const StudyOutcome& study);

}  // namespace privmap::batch
