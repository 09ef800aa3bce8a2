// Output folders under concurrent writers and after killed ones: a result is never silently
// replaced by one of other inputs, and what a dead writer left is cleaned by the next.

#include "privmap/foundation/output_folder.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "../../test_support.hpp"
#include "privmap/foundation/folder_lock.hpp"

namespace privmap {
namespace {

namespace fs = std::filesystem;

ContentHash hashOf(const std::string& text) {
  Hasher h;
  h.string(text);
  return h.digest();
}

void writeManifest(const OutputFolder& folder, const ContentHash& inputs) {
  folder.write("manifest.json", "{\"inputs_hash\": \"" + inputs.hex() + "\"}\n");
}

std::size_t temporaries(const fs::path& parent) {
  std::size_t n = 0;
  for (const auto& e : fs::directory_iterator(parent))
    n += e.path().filename().string().find(".partial-") != std::string::npos;
  return n;
}

TEST(OutputFolder, ASecondWriterOfOtherInputsIsRefusedAtCommitAndTheFirstKept) {
  test::TempDir dir;
  const fs::path out = dir / "sweep";
  const ContentHash a = hashOf("a"), b = hashOf("b");
  OutputFolder first(out, a), second(out, b);  // both start before either commits
  writeManifest(first, a);
  first.write("runs.csv", "first\n");
  writeManifest(second, b);
  second.write("runs.csv", "second\n");
  first.commit();
  test::expectInputError([&] { second.commit(); }, {out.string(), "other inputs"});
  EXPECT_EQ(test::readAll(out / "runs.csv"), "first\n");
  test::expectInputError([&] { OutputFolder third(out, b); }, {"other inputs"});
}

TEST(OutputFolder, WritersOfTheSameInputsBothCommit) {
  test::TempDir dir;
  const fs::path out = dir / "sweep";
  const ContentHash a = hashOf("a");
  OutputFolder first(out, a), second(out, a);
  for (OutputFolder* f : {&first, &second}) writeManifest(*f, a);
  first.commit();
  second.commit();
  EXPECT_EQ(recordedInputsHash(out), a.hex());
  EXPECT_EQ(temporaries(dir.path()), 0u);
}

TEST(OutputFolder, TemporariesOfDeadWritersAreRemovedAndLiveOnesKept) {
  test::TempDir dir;
  const fs::path out = dir / "sweep";
  fs::create_directories(dir / ".sweep.partial-AbCdEf");  // a killed writer's: no lock on it
  fs::create_directories(dir / ".sweep.partial-XyZxYz.previous");
  const ContentHash a = hashOf("a");
  OutputFolder live(out, a);
  EXPECT_EQ(temporaries(dir.path()), 1u) << "only the live writer's temporary is left";
  OutputFolder another(out, a);
  EXPECT_EQ(temporaries(dir.path()), 2u) << "a live writer's temporary is never removed";
}

TEST(FolderLock, IsExclusiveUntilReleased) {
  test::TempDir dir;
  std::optional<FolderLock> held = FolderLock::tryExclusive(dir.path());
  ASSERT_TRUE(held);
  EXPECT_FALSE(FolderLock::tryExclusive(dir.path()));
  held.reset();
  EXPECT_TRUE(FolderLock::tryExclusive(dir.path()));
}

}  // namespace
}  // namespace privmap
