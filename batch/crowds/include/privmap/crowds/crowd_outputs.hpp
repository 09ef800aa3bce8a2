#pragma once
// The tables of a crowd study (columns documented in the README): runs.csv, one row per crowd
// instance × query × weight × planner; instances.csv, one row per crowd instance; and
// summary.json, per size, weight and planner, distributions of violation fraction,
// overestimate, length and length ratio.

#include <nlohmann/json_fwd.hpp>
#include <span>
#include <string>

#include "privmap/crowds/crowd_study.hpp"

namespace privmap::batch {

std::string crowdRunsCsv(std::span<const CrowdInstanceResult> instances);
std::string crowdInstancesCsv(std::span<const CrowdInstanceResult> instances);
nlohmann::json crowdSummaryJson(std::span<const CrowdInstanceResult> instances,
                                const CrowdStudySettings& settings);

}  // namespace privmap::batch
