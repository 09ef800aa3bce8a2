#include "privmap/batch/roadmap_io.hpp"

#include "privmap/batch/atomic_file.hpp"
#include "privmap/roadmap/input_error.hpp"
#include "privmap/scenes/scene_hash.hpp"

namespace privmap::batch {

std::size_t saveRoadmap(const std::filesystem::path& file, const roadmap::RoadmapInfo& info,
                        const roadmap::RoadmapGraph& graph) {
  const std::string bytes = roadmap::serializeRoadmap(info, graph);
  writeFileAtomically(file, bytes);
  return bytes.size();
}

roadmap::Roadmap loadRoadmap(const std::filesystem::path& file) {
  return roadmap::parseRoadmap(readWholeFile(file, "roadmap"), file.string());
}

roadmap::Roadmap loadRoadmapFor(const std::filesystem::path& file, const LoadedScene& scene,
                                const std::string& group) {
  roadmap::Roadmap r = loadRoadmap(file);
  roadmap::requireRoadmapMatches(r, file.string(), scenes::validityHash(scene.scene, group),
                                 scene.scene.file.string(), group);
  return r;
}

}  // namespace privmap::batch
