#include "privmap/scenes/data_dir.hpp"

#include <cstdlib>

namespace privmap::scenes {

std::filesystem::path dataDirectory() {
  if (const char* env = std::getenv("PRIVMAP_DATA_DIR"); env && *env) return env;
  return PRIVMAP_DATA_DIR;
}

std::filesystem::path shippedHumanMesh() { return dataDirectory() / "assets" / "human.obj"; }
std::filesystem::path shippedFetch() { return dataDirectory() / "robots" / "fetch.yaml"; }

}  // namespace privmap::scenes
