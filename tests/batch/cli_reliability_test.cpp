// The command line under hostile-but-fair use: outputs never destroy inputs or each other,
// values the cost model or the machine cannot meaningfully take are refused before any work,
// and every failure is one "privmap: error:" line with a documented status.

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "../test_support.hpp"
#include "command_runner.hpp"

namespace privmap::batch {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using test::CommandRun;
using test::expectCleanFailure;
using test::privmap;

std::string scene() { return test::shippedScene("manipulation_3.yaml").string(); }

/// A small manipulation_3 roadmap and its labels, built once for the suite.
class CliReliability : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new test::TempDir;
    const CommandRun r = privmap("roadmap --scene " + scene() +
                                 " --group arm_torso --vertices 80 --quiet -o " + roadmap());
    ASSERT_EQ(r.status, 0) << r.err;
    const CommandRun l = privmap("label --scene " + scene() + " --roadmap " + roadmap() +
                                 " --model analytic --quiet -o " + labels());
    ASSERT_EQ(l.status, 0) << l.err;
  }
  static void TearDownTestSuite() { delete dir_; }
  static std::string roadmap() { return (*dir_ / "m3.roadmap").string(); }
  static std::string labels() { return (*dir_ / "m3.labels").string(); }
  static std::string sweepArgs() {
    return "sweep --scene " + scene() + " --roadmap " + roadmap() + " --labels " + labels();
  }
  static test::TempDir* dir_;
};
test::TempDir* CliReliability::dir_ = nullptr;

TEST_F(CliReliability, ConcurrentSweepsOfOtherInputsIntoOneFolderNeverLoseAResult) {
  test::TempDir dir;
  const fs::path out = dir / "sweep";
  // Two sweeps started together: both work before either commits.
  const std::string one = std::string(PRIVMAP_EXE) + " " + sweepArgs() +
                          " --queries 40 --weights 1,2 -o " + out.string();
  const std::string two = std::string(PRIVMAP_EXE) + " " + sweepArgs() +
                          " --queries 40 --weights 1,-2 -o " + out.string();
  const std::string both = "(" + one + " >/dev/null 2>" + (dir / "e1").string() + "; echo $? >" +
                           (dir / "s1").string() + ") & (" + two + " >/dev/null 2>" +
                           (dir / "e2").string() + "; echo $? >" + (dir / "s2").string() +
                           ") & wait";
  ASSERT_EQ(std::system(both.c_str()), 0);
  const int s1 = std::stoi(test::readAll(dir / "s1")), s2 = std::stoi(test::readAll(dir / "s2"));
  EXPECT_EQ(s1 + s2, 1) << "exactly one sweep may win: " << test::readAll(dir / "e1")
                        << test::readAll(dir / "e2");
  const std::string loser = test::readAll(dir / (s1 ? "e1" : "e2"));
  EXPECT_NE(loser.find("other inputs"), std::string::npos) << loser;
  const json summary = json::parse(test::readAll(out / "summary.json"));
  EXPECT_EQ(summary["weights"][1]["weight"].get<double>(), s1 ? -2.0 : 2.0);
  for (const auto& e : fs::directory_iterator(dir.path()))
    EXPECT_EQ(e.path().filename().string().find(".partial-"), std::string::npos) << e.path();
}

TEST_F(CliReliability, AnOutputThatIsAnInputIsRefusedAndTheInputKept) {
  test::TempDir dir;
  const fs::path same = dir / "same.roadmap", link = dir / "link.roadmap";
  fs::copy_file(roadmap(), same);
  fs::create_symlink(same, link);
  const std::string before = test::readAll(same);
  expectCleanFailure(privmap("label --scene " + scene() + " --roadmap " + same.string() +
                             " --quiet -o " + same.string()),
                     "is the --roadmap input");
  expectCleanFailure(privmap("label --scene " + scene() + " --roadmap " + link.string() +
                             " --quiet -o " + same.string()),
                     "is the --roadmap input");
  expectCleanFailure(privmap("export --roadmap " + same.string() + " --format json -o " +
                             dir.path().string() + "/./same.roadmap"),
                     "is the --roadmap input");
  EXPECT_EQ(test::readAll(same), before);

  const fs::path robot = dir / "fetch.yaml";
  for (const char* file : {"fetch.yaml", "fetch.urdf", "fetch_allowed_collisions.yaml"})
    fs::copy_file(test::sourceDir() / "scenes/robots" / file, dir / file);
  const std::string robot_text = test::readAll(robot);
  expectCleanFailure(
      privmap("robot allowed-collisions --robot " + robot.string() + " -o " + robot.string()),
      "is the --robot input");
  EXPECT_EQ(test::readAll(robot), robot_text);
  // A sweep folder that would replace (and so delete) one of its own inputs.
  const fs::path folder = dir / "inputs";
  fs::create_directory(folder);
  fs::copy_file(labels(), folder / "m3.labels");
  expectCleanFailure(privmap("sweep --scene " + scene() + " --roadmap " + roadmap() + " --labels " +
                             (folder / "m3.labels").string() + " -o " + folder.string()),
                     "holds the --labels input");
}

TEST_F(CliReliability, WeightsBeyondWhatTheCostsResolveAreRefused) {
  test::TempDir dir;
  for (const char* w : {"-1e308", "1e308", "1e7"})
    expectCleanFailure(
        privmap(sweepArgs() + " --queries 5 --weights 1," + w + " -o " + (dir / "x").string()),
        "must be at most 1e6");
  EXPECT_FALSE(fs::exists(dir / "x"));
  // The largest weights allowed still solve every query with finite costs.
  const CommandRun ok =
      privmap(sweepArgs() + " --queries 5 --weights 1e6,-1e6 -o " + (dir / "ok").string());
  ASSERT_EQ(ok.status, 0) << ok.err;
  const json summary = json::parse(test::readAll(dir / "ok/summary.json"));
  for (const json& w : summary["weights"]) EXPECT_EQ(w["solved"], 5) << w.dump();
}

TEST_F(CliReliability, WorkSizesOverTheLimitsAreRefusedBeforeAnyWork) {
  test::TempDir dir;
  const std::string out = " -o " + (dir / "x").string();
  expectCleanFailure(privmap(sweepArgs() + " --queries 100000000" + out),
                     "--queries: 100000000 queries is more than the default limit of 100000; "
                     "pass --allow-large");
  expectCleanFailure(privmap(sweepArgs() + " --queries 1e11 --allow-large" + out),
                     "more than privmap can hold");
  const std::string label = "label --scene " + scene() + " --roadmap " + roadmap() + " --quiet";
  expectCleanFailure(privmap(label + " --resolution 1e-6" + out),
                     "segments (at resolution 1e-06) is more than the default limit of "
                     "200000000; pass --allow-large");
  expectCleanFailure(privmap(label + " --resolution 1e-9 --allow-large" + out),
                     "more than a label can count");
  expectCleanFailure(privmap(label + " --rays 100000000" + out), "--rays: 100000000 rays");
  expectCleanFailure(
      privmap("roadmap --scene " + scene() + " --group arm_torso --vertices 1e12" + out),
      "at most 4294967295");
  expectCleanFailure(privmap("robot allowed-collisions --robot " + test::sourceDir().string() +
                             "/scenes/robots/fetch.yaml --samples 0" + out),
                     "--samples: must be at least 10000, found 0");
  EXPECT_FALSE(fs::exists(dir / "x"));
}

TEST_F(CliReliability, EveryFailureIsOneErrorLineWithItsStatus) {
  test::TempDir dir;
  const std::string out = " -o " + (dir / "x").string();
  expectCleanFailure(privmap("roadmap --scene " + scene() + " --group arm_torso --no-such" + out),
                     "--no-such", 2);
  expectCleanFailure(privmap("bogus"), "unknown command 'bogus' (expected one of: inspect,", 2);
  expectCleanFailure(
      privmap("roadmap --scene " + scene() + " --group arm_torso --vertices -5" + out),
      "--vertices: must be at least 2, found -5", 1);
  expectCleanFailure(privmap(sweepArgs() + " --seed -3" + out), "--seed", 2);
  expectCleanFailure(privmap(sweepArgs() + " --threads -1" + out), "--threads", 2);
  expectCleanFailure(
      privmap("label --scene " + scene() + " --roadmap " + roadmap() + " --rays -1" + out),
      "--rays: must be at least 1, found -1", 1);
  const CommandRun bench = privmap("bench --threads 0");
  expectCleanFailure(bench, "--threads", 2);
  EXPECT_LT(bench.err.size(), 120u) << bench.err;
  expectCleanFailure(privmap(sweepArgs() + " -o ''"), "-o: the output path is empty", 1);
  EXPECT_EQ(privmap("--help").status, 0);
}

TEST_F(CliReliability, OutputFoldersFollowTheUmask) {
  test::TempDir dir;
  const fs::path out = dir / "shared";
  const CommandRun run = privmap(sweepArgs() + " --queries 3 -o " + out.string());
  ASSERT_EQ(run.status, 0) << run.err;
  struct stat st {};
  ASSERT_EQ(::stat(out.c_str(), &st), 0);
  const mode_t mask = ::umask(0);
  ::umask(mask);
  EXPECT_EQ(st.st_mode & 0777, 0777 & ~mask);
}

}  // namespace
}  // namespace privmap::batch
