// Fuzz target: roadmap file bytes, parsed as they come (corruption is refused by the checksum)
// and resealed (a forged file with a valid checksum reaches the semantic checks).

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fuzz_support.hpp"
#include "privmap/roadmap/roadmap_file.hpp"

namespace {
constexpr std::size_t kRoadmapHeaderBytes = 96;  // roadmap_file.hpp: the header's layout
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace privmap;
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  fuzz::acceptInputErrors([&] { roadmap::parseRoadmap(bytes, "input.roadmap"); });
  fuzz::acceptInputErrors([&] {
    roadmap::parseRoadmap(fuzz::resealed(bytes, kRoadmapHeaderBytes), "resealed.roadmap");
  });
  return 0;
}
