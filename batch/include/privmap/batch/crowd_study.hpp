#pragma once
// A crowd study: one roadmap of an environment, many crowds (sizes × seeds), each masked,
// labelled with occlusion on and off, and queried on both (crowd_instance.hpp). Writes a study
// folder: runs.csv (tidy, one row per crowd instance × query × weight × planner), instances.csv
// (one row per crowd instance), summary.json (per size, weight and planner: distributions),
// manifest.json (inputs_hash and the inputs' hashes). Columns documented in the README.

#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "privmap/batch/crowd_instance.hpp"
#include "privmap/roadmap/content_hash.hpp"

namespace privmap::batch {

struct CrowdStudySettings {
  scenes::CrowdSpec spec;  ///< region, spacing, heights, facing, radius, mesh (count, seed unused)
  std::vector<std::size_t> sizes;
  std::vector<std::uint64_t> seeds;
  CrowdInstanceSettings instance;
};

/// What the study folder is computed from (the "inputs_hash" of its manifest).
ContentHash crowdStudyInputsHash(const ContentHash& environment_file,
                                 const ContentHash& roadmap_checksum,
                                 const CrowdStudySettings& settings);

struct CrowdStudySummary {
  std::size_t instances = 0, runs = 0, solved = 0;
  double envelope_seconds = 0.0, seconds = 0.0;
};

/// Runs every instance (sizes × seeds, in that order) and writes the folder whole (OutputFolder
/// rules: an existing folder of other inputs is refused). `log` gets one line per instance.
/// `manifest` is merged into manifest.json (command, names, …).
CrowdStudySummary runCrowdStudy(const LoadedScene& environment, const std::string& group,
                                const roadmap::Roadmap& roadmap,
                                const CrowdStudySettings& settings,
                                const std::filesystem::path& folder,
                                const nlohmann::json& manifest,
                                const std::function<void(const std::string&)>& log);

}  // namespace privmap::batch
