#pragma once
// What `privmap view` and `privmap export --format gltf|glb` show: a scene, optionally a
// roadmap built in it and its labels, and paths a sweep saved, loaded and checked against each
// other and turned into the viewer's scene and tracks.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "privmap/labels/label_file.hpp"
#include "privmap/scenes/loaded_scene.hpp"
#include "privmap/view/path_track.hpp"
#include "privmap/view/view_scene.hpp"

namespace privmap::batch {

struct ViewInputs {
  std::filesystem::path scene;
  std::string group;                  ///< empty: the roadmap's, else the scene's first
  std::filesystem::path roadmap;      ///< optional; needed by paths
  std::filesystem::path labels;       ///< optional: the roadmap's labels (camera model of tracks)
  std::filesystem::path paths;        ///< optional: a sweep folder with paths.jsonl
  std::vector<std::string> path_ids;  ///< "Q:W" or "Q"; empty: the folder's first query
};

struct LoadedView {
  scenes::LoadedScene scene;
  std::optional<roadmap::Roadmap> roadmap;
  std::optional<LabelFile> labels;
  view::ViewScene view;
  std::vector<view::PathTrack> tracks;
};

/// Loads and checks everything (InputError naming the file and field: a roadmap of another
/// scene or group, labels of another roadmap, paths of another roadmap, an unknown path id).
/// Tracks use the labels' camera model and resolution, or without labels the default rays
/// model at the roadmap's resolution.
LoadedView loadView(const ViewInputs& inputs);

/// requireSafeOutput for an output of a command on these inputs.
void requireSafeViewOutput(const std::filesystem::path& output, const ViewInputs& in);

}  // namespace privmap::batch
