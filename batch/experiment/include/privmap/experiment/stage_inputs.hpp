#pragma once
// The three files a stage on labels reads (a sweep, a front: a scene, a roadmap built in it,
// the roadmap's labels), the folder it writes, and what its manifest records about them: their
// paths and the hashes that tie them together.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "privmap/foundation/content_hash.hpp"
#include "privmap/labels/label_file.hpp"
#include "privmap/roadmap/roadmap_file.hpp"
#include "privmap/scenes/loaded_scene.hpp"

namespace privmap::batch {

/// A stage's files: the three it reads, the folder it writes, and how it was asked for.
struct StageFiles {
  std::filesystem::path scene, roadmap, labels, output;
  bool save_paths = false;  ///< also write paths.jsonl
  std::string command;      ///< the command line, for the manifest
};

/// What a stage folder is written from besides its run and settings: the inputs it was
/// computed on, loaded, and the hashes its manifest records.
struct StageFolderInputs {
  const scenes::LoadedScene& scene;
  const roadmap::Roadmap& roadmap;
  const LabelFile& labels;
  ContentHash scene_file;  ///< the scene file's bytes
  ContentHash inputs;      ///< the folder's "inputs_hash"
};

/// {"scene": {path, file_hash, validity_hash, visibility_hash}, "roadmap": {path, checksum,
/// vertices, edges, seed, resolution}, "labels": {model, occlusion, rays, path, checksum,
/// resolution, regions}}.
nlohmann::json stageInputsJson(const StageFiles& files, const StageFolderInputs& in);

/// A stage folder's manifest.json: manifestHeader(format, version) and {inputs_hash, command,
/// scene (the file's stem), group, settings, inputs (stageInputsJson), results}.
nlohmann::json stageManifest(std::string_view format, int version, const StageFiles& files,
                             const StageFolderInputs& in, nlohmann::json settings,
                             nlohmann::json results);

}  // namespace privmap::batch
