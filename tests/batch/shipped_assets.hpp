#pragma once
// Whether the shipped Fetch assets are generated: tests on the shipped scenes skip without them.

#include <filesystem>

#include "privmap/scenes/data_dir.hpp"

namespace privmap::test {

inline bool fetchAssetsPresent() {
  const auto robots = scenes::dataDirectory() / "robots";
  return std::filesystem::exists(robots / "fetch.urdf") &&
         std::filesystem::exists(robots / "fetch_allowed_collisions.yaml") &&
         std::filesystem::exists(scenes::shippedHumanMesh());
}

}  // namespace privmap::test
