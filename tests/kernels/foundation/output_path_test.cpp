// An output that would destroy an input is refused, however the two paths are spelled.

#include "privmap/foundation/output_path.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "../../test_support.hpp"

namespace privmap {
namespace {

namespace fs = std::filesystem;

TEST(OutputPath, RefusesAnInputUnderAnyNameAndAFolderHoldingOne) {
  test::TempDir dir;
  const fs::path input = dir.write("r.roadmap", "bytes");
  fs::create_hard_link(input, dir / "hard.roadmap");
  fs::create_symlink(input, dir / "soft.roadmap");
  fs::create_directory(dir / "sub");
  for (const fs::path& out : {input, dir / "hard.roadmap", dir / "soft.roadmap",
                              dir / "." / "r.roadmap", dir / "sub/../r.roadmap"})
    test::expectInputError(
        [&] {
          requireSafeOutput("-o", out, {{"--roadmap", input}});
        },
        {"-o: ", "is the --roadmap input"});
  test::expectInputError(
      [&] {
        requireSafeOutput("-o", dir.path(), {{"--roadmap", input}});
      },
      {"holds the --roadmap input"});
  test::expectInputError([&] { requireSafeOutput("-o", "", {}); },
                         {"-o: the output path is empty"});
  EXPECT_NO_THROW(requireSafeOutput("-o", dir / "new.labels", {{"--roadmap", input}}));
  EXPECT_NO_THROW(requireSafeOutput("-o", dir / "other", {{"--roadmap", input}}));
}

}  // namespace
}  // namespace privmap
