#pragma once
// The three files a command on labels reads (`privmap sweep`, `privmap front`, `privmap
// audit --roadmap`), loaded and checked against each other once, in the order their errors
// are reported: the scene, the labels, the roadmap.

#include "privmap/experiment/stage_inputs.hpp"
#include "privmap/foundation/content_hash.hpp"
#include "privmap/labels/label_file.hpp"
#include "privmap/roadmap/roadmap_file.hpp"
#include "privmap/scenes/loaded_scene.hpp"
#include "privmap/sweep/sweep_stage.hpp"

namespace privmap::batch {

/// Refuses (InputError) an empty output path or one that is one of the stage's inputs.
void requireSafeStageOutput(const StageFiles& files);

struct StageFileInputs {
  /// Loads the files and
  /// refuses a roadmap of another scene or labels of another roadmap or scene
  /// (requireSweepInputsMatch), naming the files as given.
  explicit StageFileInputs(const StageFiles& files);

  /// What the stage's folder is written from, with the folder's inputs hash.
  StageFolderInputs folderInputs(const ContentHash& inputs_hash) const {
    return {scene, roadmap, labels, scene_file, inputs_hash};
  }

  SweepInputNames names;  ///< the files as given, for messages
  scenes::LoadedScene scene;
  LabelFile labels;
  roadmap::Roadmap roadmap;
  ContentHash scene_file;  ///< the scene file's bytes
};

}  // namespace privmap::batch
