#pragma once
// Roadmap files on disk: atomic writes, checked reads, and the scene match later stages need.

#include <filesystem>
#include <string>

#include "privmap/batch/loaded_scene.hpp"
#include "privmap/roadmap/roadmap_file.hpp"

namespace privmap::batch {

/// Writes the roadmap file atomically; returns its size in bytes. Throws std::runtime_error
/// naming the path when it cannot be written.
std::size_t saveRoadmap(const std::filesystem::path& file, const roadmap::RoadmapInfo& info,
                        const roadmap::RoadmapGraph& graph);

/// Reads and checks a roadmap file (InputError for a missing, corrupt, truncated or
/// wrong-version file).
roadmap::Roadmap loadRoadmap(const std::filesystem::path& file);

/// loadRoadmap, then refuses (InputError naming both files) a roadmap that was not built for
/// `group` of this scene as it is now.
roadmap::Roadmap loadRoadmapFor(const std::filesystem::path& file, const LoadedScene& scene,
                                const std::string& group);

}  // namespace privmap::batch
