#include "privmap/batch/roadmap_io.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>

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
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(file.c_str(), "rb"), &std::fclose);
  auto fail = [&](const char* what) -> void {
    throw InputError(file.string() + ": " + what + ": " + std::strerror(errno));
  };
  if (!f) fail("cannot open the roadmap file");
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec))
    throw InputError(file.string() + ": is a folder, not a roadmap file");
  std::string bytes;
  char buffer[1 << 16];
  const auto size = std::filesystem::file_size(file, ec);
  if (!ec) bytes.reserve(size);
  while (const std::size_t n = std::fread(buffer, 1, sizeof buffer, f.get()))
    bytes.append(buffer, n);
  if (std::ferror(f.get())) fail("cannot read the roadmap file");
  return roadmap::parseRoadmap(bytes, file.string());
}

roadmap::Roadmap loadRoadmapFor(const std::filesystem::path& file, const LoadedScene& scene,
                                const std::string& group) {
  roadmap::Roadmap r = loadRoadmap(file);
  roadmap::requireRoadmapMatches(r, file.string(), scenes::validityHash(scene.scene, group),
                                 scene.scene.file.string(), group);
  return r;
}

}  // namespace privmap::batch
