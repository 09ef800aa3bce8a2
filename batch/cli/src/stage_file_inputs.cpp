#include "privmap/cli/stage_file_inputs.hpp"

#include "privmap/foundation/output_path.hpp"

namespace privmap::batch {

namespace {

ContentHash fileHash(const std::filesystem::path& file) {
  Hasher h;
  h.fileBytes(file);
  return h.digest();
}

}  // namespace

void requireSafeStageOutput(const StageFiles& files) {
  requireSafeOutput(
      "-o", files.output,
      {{"--scene", files.scene}, {"--roadmap", files.roadmap}, {"--labels", files.labels}});
}

StageFileInputs::StageFileInputs(const StageFiles& files)
    : names{files.scene.string(), files.roadmap.string(), files.labels.string()},
      scene(scenes::LoadedScene::load(files.scene)),
      labels(loadLabels(files.labels)),
      roadmap(roadmap::loadRoadmap(files.roadmap)),
      scene_file(fileHash(files.scene)) {
  requireSweepInputsMatch(scene, roadmap, labels, names);
}

}  // namespace privmap::batch
