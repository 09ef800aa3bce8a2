#pragma once
// Where the shipped data (robots, human mesh, scenes) lives.

#include <filesystem>

namespace privmap::scenes {

/// $PRIVMAP_DATA_DIR if set, else the source tree's scenes/ folder fixed at build time.
std::filesystem::path dataDirectory();

/// The shipped human mesh and the shipped Fetch description.
std::filesystem::path shippedHumanMesh();
std::filesystem::path shippedFetch();

}  // namespace privmap::scenes
