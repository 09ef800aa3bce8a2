#include "privmap/experiment/stage_inputs.hpp"

#include "privmap/experiment/run_manifest.hpp"
#include "privmap/labels/label_settings.hpp"

namespace privmap::batch {

nlohmann::json stageInputsJson(const StageFiles& paths, const StageFolderInputs& in) {
  const roadmap::Roadmap& roadmap = in.roadmap;
  const LabelFile& labels = in.labels;
  const LabelInfo& info = labels.info;
  nlohmann::json labels_json = visibilityJson(info.visibility);
  labels_json.update({{"path", paths.labels.string()},
                      {"checksum", labels.checksum.hex()},
                      {"resolution", info.resolution},
                      {"regions", info.regions}});
  return {{"scene",
           {{"path", paths.scene.string()},
            {"file_hash", in.scene_file.hex()},
            {"validity_hash", roadmap.info.scene_hash.hex()},
            {"visibility_hash", info.visibility_hash.hex()}}},
          {"roadmap",
           {{"path", paths.roadmap.string()},
            {"checksum", roadmap.checksum.hex()},
            {"vertices", roadmap.graph.vertexCount()},
            {"edges", roadmap.graph.edgeCount()},
            {"seed", roadmap.info.seed},
            {"resolution", roadmap.info.resolution}}},
          {"labels", labels_json}};
}

nlohmann::json stageManifest(std::string_view format, int version, const StageFiles& files,
                             const StageFolderInputs& in, nlohmann::json settings,
                             nlohmann::json results) {
  nlohmann::json m = manifestHeader(format, version);
  m.update({{"inputs_hash", in.inputs.hex()},
            {"command", files.command},
            {"scene", in.scene.scene.file.stem().string()},
            {"group", in.roadmap.info.group},
            {"settings", std::move(settings)},
            {"inputs", stageInputsJson(files, in)},
            {"results", std::move(results)}});
  return m;
}

}  // namespace privmap::batch
