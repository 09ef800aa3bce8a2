#pragma once
// The report's cameras-and-targets section (report.md of `privmap run`, docs/cameras.md): per
// study with `sensors: true`, its figure, what each camera and all of them see on the paths
// each plans, and what a double agent targeting one person captures against one seeking anyone.

#include <ostream>

#include "privmap/experiment/run_report.hpp"

namespace privmap::batch {

/// "### Several cameras and targeted double agents" for one study (nothing without one).
void sensorSection(std::ostream& md, const StudyOutcome& study);

}  // namespace privmap::batch
