#include "privmap/roadmap/roadmap_settings.hpp"

#include "privmap/foundation/input_error.hpp"

namespace privmap::roadmap {

std::string_view builderName(BuilderKind kind) noexcept {
  return kind == BuilderKind::Ompl ? "ompl" : "parallel";
}

BuilderKind parseBuilder(std::string_view name, std::string_view field) {
  if (name == "parallel") return BuilderKind::Parallel;
  if (name == "ompl") return BuilderKind::Ompl;
  throw InputError(std::string(field) + ": unknown builder '" + std::string(name) +
                   "' (expected parallel or ompl)");
}

std::size_t defaultVertexCount(std::string_view group) noexcept {
  if (group == "arm_torso") return 4000;
  if (group == "base_head") return 2000;
  return 1000;
}

SettingCheck checkVertexCount(double vertices, bool allow_large) {
  return checkSize(vertices, {2, 2e5, 4294967295.0, "vertices"}, allow_large);
}

}  // namespace privmap::roadmap
