#pragma once
// The report's trade-off sections (report.md of `privmap run`): per study with fronts, its
// figure (curves over w, trade-offs), how many paths the weights actually reach, the lookups
// checked against the sweep, and the length budget table; and a table of all studies.

#include <ostream>
#include <vector>

#include "privmap/experiment/run_report.hpp"

namespace privmap::batch {

/// "### Every weight at once" for one study (nothing when it has no fronts).
void frontSection(std::ostream& md, const StudyOutcome& study);

/// "## Every weight at once: trade-off fronts": one row per study with fronts (nothing when
/// none has them), under the overview figure.
void frontsOverviewSection(std::ostream& md, const RunFacts& facts,
                           const std::vector<StudyOutcome>& studies);

}  // namespace privmap::batch
