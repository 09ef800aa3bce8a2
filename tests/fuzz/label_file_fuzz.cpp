// Fuzz target: label file bytes, parsed as they come and resealed (as roadmap_file_fuzz.cpp
// does); labels that parse are then checked against the tiny arm roadmap, as a sweep checks
// labels against its roadmap.

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fuzz_support.hpp"
#include "privmap/labels/label_file.hpp"
#include "tiny_files.hpp"

namespace {
constexpr std::size_t kLabelHeaderBytes = 112;  // label_file.hpp: the header's layout
}

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  privmap::fuzz::tinyArmRoadmap();  // built before the first input: not timed as one
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace privmap;
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  fuzz::acceptInputErrors([&] { batch::parseLabels(bytes, "input.labels"); });
  fuzz::acceptInputErrors([&] {
    const auto labels =
        batch::parseLabels(fuzz::resealed(bytes, kLabelHeaderBytes), "resealed.labels");
    batch::requireLabelsForRoadmap(labels, "resealed.labels", fuzz::tinyArmRoadmap(),
                                   "arm.roadmap");
  });
  return 0;
}
