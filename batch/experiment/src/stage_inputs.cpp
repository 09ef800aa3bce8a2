#include "privmap/experiment/stage_inputs.hpp"

#include "privmap/labels/label_settings.hpp"

namespace privmap::batch {

nlohmann::json stageInputsJson(const StageInputPaths& paths, const ContentHash& scene_file,
                               const roadmap::Roadmap& roadmap, const LabelFile& labels) {
  const LabelInfo& info = labels.info;
  nlohmann::json labels_json = visibilityJson(info.visibility);
  labels_json.update({{"path", paths.labels.string()},
                      {"checksum", labels.checksum.hex()},
                      {"resolution", info.resolution},
                      {"regions", info.regions}});
  return {{"scene",
           {{"path", paths.scene.string()},
            {"file_hash", scene_file.hex()},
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

}  // namespace privmap::batch
