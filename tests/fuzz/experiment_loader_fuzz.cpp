// Fuzz target: experiment YAML text, as `privmap run` reads it (written in experiments/ of the
// work folder, so the shipped ../scenes/*.yaml resolve), then each study's summary line.

#include <cstddef>
#include <cstdint>

#include "fuzz_support.hpp"
#include "privmap/experiment/experiment.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace privmap;
  const auto file = fuzz::writeInput("experiments/experiment.yaml", data, size);
  fuzz::acceptInputErrors([&] {
    for (const auto& study : batch::loadExperiment(file).studies) batch::describeStudy(study);
  });
  return 0;
}
