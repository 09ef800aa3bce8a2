// fuzz_make_seeds DIR: writes the binary fuzz targets' seeds, DIR/roadmap_file/*.roadmap and
// DIR/label_file/*.labels, made from the tests' tiny scene with this build's library (so they
// always have the current format). scripts/fuzz runs it before fuzzing.

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "tiny_files.hpp"

namespace {

void writeAll(const std::filesystem::path& folder,
              const std::vector<std::pair<std::string, std::string>>& files) {
  std::filesystem::create_directories(folder);
  for (const auto& [name, bytes] : files) {
    std::ofstream out(folder / name, std::ios::binary);
    out << bytes;
    if (!out.flush()) {
      std::fprintf(stderr, "fuzz_make_seeds: cannot write %s\n", (folder / name).c_str());
      std::exit(1);
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: fuzz_make_seeds DIR\n");
    return 2;
  }
  const std::filesystem::path dir = argv[1];
  writeAll(dir / "roadmap_file", privmap::fuzz::tinyRoadmapFiles());
  writeAll(dir / "label_file", privmap::fuzz::tinyLabelFiles());
  return 0;
}
