#pragma once
// What a manifest records about the three files a stage on labels reads (a sweep, a front):
// their paths and the hashes that tie them together.

#include <filesystem>
#include <nlohmann/json.hpp>

#include "privmap/foundation/content_hash.hpp"
#include "privmap/labels/label_file.hpp"
#include "privmap/roadmap/roadmap_file.hpp"

namespace privmap::batch {

struct StageInputPaths {
  const std::filesystem::path& scene;
  const std::filesystem::path& roadmap;
  const std::filesystem::path& labels;
};

/// {"scene": {path, file_hash, validity_hash, visibility_hash}, "roadmap": {path, checksum,
/// vertices, edges, seed, resolution}, "labels": {model, occlusion, rays, path, checksum,
/// resolution, regions}}.
nlohmann::json stageInputsJson(const StageInputPaths& paths, const ContentHash& scene_file,
                               const roadmap::Roadmap& roadmap, const LabelFile& labels);

}  // namespace privmap::batch
