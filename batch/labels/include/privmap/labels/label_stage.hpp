#pragma once
// The labelling stage as one library call: a loaded scene and a roadmap built in it in, the
// labels of every edge (and what they were computed from) out. The command line (`privmap
// label`) and the experiment runner both call it; neither prints from here nor reads a file.

#include <cstddef>
#include <string>

#include "privmap/foundation/progress.hpp"
#include "privmap/labels/edge_labeller.hpp"
#include "privmap/labels/label_file.hpp"
#include "privmap/labels/label_settings.hpp"
#include "privmap/roadmap/roadmap_file.hpp"
#include "privmap/scenes/loaded_scene.hpp"

namespace privmap::batch {

/// The labels of a roadmap with their provenance (as a label file stores them) and the work
/// done.
struct LabelResult {
  LabelInfo info;
  EdgeLabels labels;
  LabelStats stats;
};

/// Labels every edge of `roadmap` (built for `scene`: InputError otherwise, naming both
/// labels) with `settings`. `progress` advances once per edge and may cancel (Cancelled).
/// `scene_label` and `roadmap_label` name the inputs in errors (their files, usually).
LabelResult computeLabels(const scenes::LoadedScene& scene, const roadmap::Roadmap& roadmap,
                          const LabelSettings& settings, const Progress& progress = {},
                          const std::string& scene_label = "scene",
                          const std::string& roadmap_label = "roadmap");

/// One line for people: "52011 edges, 401234 segments, 12.30 M rays traced, 8.1% of segments
/// needed rays, 3.20% of roadmap length violating, 14.2 s (rays 1024, occlusion on, 2
/// threads), 24.1 bytes/edge".
std::string describeLabelling(const LabelStats& stats,
                              const kernels::VisibilitySettings& visibility,
                              std::size_t file_bytes);

}  // namespace privmap::batch
