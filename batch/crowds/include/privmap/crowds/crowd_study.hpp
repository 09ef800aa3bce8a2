#pragma once
// A crowd study: one roadmap of an environment, many crowds (sizes × seeds), each masked,
// labelled with occlusion on and off, and queried on both (crowd_instance.hpp). Writes a study
// folder: runs.csv (tidy, one row per crowd instance × query × weight × planner), instances.csv
// (one row per crowd instance), summary.json (per size, weight and planner: distributions),
// manifest.json (inputs_hash and the inputs' hashes): see crowd_outputs.hpp and, for the
// folder, privmap/experiment/crowd_study_folder.hpp.

#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "privmap/crowds/crowd_instance.hpp"
#include "privmap/foundation/progress.hpp"

namespace privmap::batch {

struct CrowdStudySettings {
  scenes::CrowdSpec spec;  ///< region, spacing, heights, facing, radius, mesh (count, seed unused)
  std::vector<std::size_t> sizes;
  std::vector<std::uint64_t> seeds;
  CrowdInstanceSettings instance;
  /// Grow each seed's crowd from its previous, smaller size (nested_crowd.hpp): the same
  /// labels, masks and runs, with the work only near the new people. False computes every
  /// instance from scratch.
  bool reuse_smaller_crowds = true;
};

struct CrowdStudySummary {
  std::size_t instances = 0, runs = 0, solved = 0;
  double envelope_seconds = 0.0, seconds = 0.0;
};

/// One crowd of the study: its runs, the work it took and its two label files (with
/// occlusion, then without; the blocked-edge mask included).
struct CrowdInstanceResult {
  std::size_t size = 0;
  std::uint64_t seed = 0;
  CrowdInstanceStats stats;
  std::vector<CrowdRun> runs;
  std::vector<CrowdLabelFile> labels;
};

struct CrowdStudyResult {
  std::vector<CrowdInstanceResult> instances;  ///< sizes × seeds, in that order
  CrowdStudySummary summary;
};

/// Runs every instance (sizes × seeds, in that order) on `roadmap`, built in `environment`
/// for `group`. `log` (may be empty) gets one line per instance; `progress` advances once per
/// instance and may cancel between instances.
CrowdStudyResult runCrowdStudy(const scenes::LoadedScene& environment, const std::string& group,
                               const roadmap::Roadmap& roadmap, const CrowdStudySettings& settings,
                               const std::function<void(const std::string&)>& log = {},
                               const Progress& progress = {});

}  // namespace privmap::batch
