// Fuzz target: a configuration CSV (`privmap inspect --configs`, and `privmap audit
// --trajectory` with its optional time column), read for both groups of the shipped Fetch:
// arm_torso (8 joints) and base_head (the planar base and the head).

#include <cstddef>
#include <cstdint>

#include "fuzz_support.hpp"
#include "privmap/cli/config_csv.hpp"
#include "privmap/scenes/data_dir.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace privmap;
  static const auto robot = roadmap::RobotModel::load(scenes::shippedFetch());
  const auto file = fuzz::writeInput("configs.csv", data, size);
  for (const char* group : {"arm_torso", "base_head"}) {
    fuzz::acceptInputErrors([&] { batch::readConfigurations(file, robot, robot.group(group)); });
    fuzz::acceptInputErrors(
        [&] { batch::readTimedConfigurations(file, robot, robot.group(group)); });
  }
  return 0;
}
