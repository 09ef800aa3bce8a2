#pragma once
// A crowd study written as a folder: runs.csv, instances.csv and summary.json
// (crowd_outputs.hpp), labels/<people>_<seed>_occlusion.labels and _no_occlusion.labels (each
// crowd's label files, blocked-edge mask included), and manifest.json with the "inputs_hash"
// of everything the folder is computed from. Folder rules as OutputFolder's: an existing
// folder of other inputs is refused before any work.

#include <filesystem>
#include <functional>
#include <nlohmann/json_fwd.hpp>
#include <string>

#include "privmap/crowds/crowd_study.hpp"
#include "privmap/foundation/content_hash.hpp"
#include "privmap/foundation/output_folder.hpp"

namespace privmap::batch {

/// What the study folder is computed from (the "inputs_hash" of its manifest).
ContentHash crowdStudyInputsHash(const ContentHash& environment_file,
                                 const ContentHash& roadmap_checksum,
                                 const CrowdStudySettings& settings);

/// Runs the study (runCrowdStudy) and writes its folder whole. `environment_file`: the hash
/// of the environment scene file's bytes; `manifest` is merged into manifest.json (command,
/// names, …); `log` gets one line per instance; `progress` may cancel between instances.
CrowdStudySummary writeCrowdStudy(
    const scenes::LoadedScene& environment, const ContentHash& environment_file,
    const std::string& group, const roadmap::Roadmap& roadmap, const CrowdStudySettings& settings,
    const std::filesystem::path& folder, const nlohmann::json& manifest,
    const std::function<void(const std::string&)>& log, const Progress& progress = {});

/// Writes every file of the folder of a study already run (runCrowdStudy, or its instances
/// computed elsewhere and gathered in sizes × seeds order) into `out` (commit() is the
/// caller's): the same bytes writeCrowdStudy writes for the same inputs.
void writeCrowdStudyFolder(OutputFolder& out, const CrowdStudyResult& study,
                           const scenes::LoadedScene& environment,
                           const ContentHash& environment_file, const std::string& group,
                           const roadmap::Roadmap& roadmap, const CrowdStudySettings& settings,
                           const nlohmann::json& manifest);

/// labels/<people>_<seed>_<model>.labels: where a study folder keeps one label file of a crowd.
std::string crowdLabelFileName(const CrowdInstanceResult& instance, const CrowdLabelFile& file);

}  // namespace privmap::batch
