// The privmap executable end to end: real output for good input; for bad input one line on
// stderr, a non-zero exit and nothing on stdout.

#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "../test_support.hpp"
#include "command_runner.hpp"

namespace privmap::batch {
namespace {

using nlohmann::json;

using test::CommandRun;
using test::expectCleanFailure;
using test::privmap;

std::string scene(const std::string& name) { return test::shippedScene(name).string(); }

TEST(Cli, InspectSceneListsGroupsRegionsAndCamera) {
  const CommandRun run = privmap("inspect scene --scene " + scene("navigation_9.yaml"));
  ASSERT_EQ(run.status, 0) << run.err;
  const auto lines = run.lines();
  ASSERT_FALSE(lines.empty());
  EXPECT_EQ(lines[0]["type"], "scene");
  EXPECT_EQ(lines[0]["privacy_regions"], 9);
  EXPECT_DOUBLE_EQ(lines[0]["camera"]["fov_deg"].get<double>(), 42.0);
  std::size_t regions = 0, groups = 0;
  for (const auto& l : lines) {
    regions += l["type"] == "region";
    if (l["type"] == "group") {
      ++groups;
      EXPECT_EQ(l["name"], "base_head");
      EXPECT_EQ(l["joints"][0]["name"], "base_x");
      EXPECT_DOUBLE_EQ(l["joints"][0]["upper"].get<double>(), 4.0);
    }
  }
  EXPECT_EQ(regions, 9u);
  EXPECT_EQ(groups, 1u);
}

TEST(Cli, InspectFkAndCollisionAnswerEveryRow) {
  test::TempDir dir;
  const auto csv = dir.write("c.csv",
                             "base_x,base_y,base_yaw,head_pan_joint,head_tilt_joint\n"
                             "3.3,-1.0,0.0,0.0,0.0\n"
                             "-2.8,-2.0,0.0,0.0,0.0\n");
  CommandRun run = privmap("inspect fk --scene " + scene("navigation_9.yaml") +
                           " --group base_head --configs " + csv.string());
  ASSERT_EQ(run.status, 0) << run.err;
  auto lines = run.lines();
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_NEAR(lines[0]["links"]["base_link"]["xyz"][0].get<double>(), 3.3, 1e-12);
  EXPECT_EQ(lines[0]["camera"]["link"], "head_camera_rgb_optical_frame");
  EXPECT_NEAR(lines[0]["camera"]["axis"][0].get<double>(), 1.0, 1e-9);
  EXPECT_EQ(lines[0]["links"].count("world"), 0u) << "virtual links are not reported";

  run = privmap("inspect collision --scene " + scene("navigation_9.yaml") +
                " --group base_head --configs " + csv.string());
  ASSERT_EQ(run.status, 0) << run.err;
  lines = run.lines();
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_TRUE(lines[0]["valid"].get<bool>());
  EXPECT_FALSE(lines[1]["valid"].get<bool>());
  EXPECT_EQ(lines[1]["reason"], "obstacle");
  EXPECT_EQ(lines[1]["obstacle"], "human 'worker_1'");
}

TEST(Cli, AnUnknownLaneInstructionSetIsRefused) {
  ::setenv("PRIVMAP_LANES", "sse9", 1);
  const auto run = privmap("robot --help");
  ::unsetenv("PRIVMAP_LANES");
  expectCleanFailure(run, "PRIVMAP_LANES: must be avx512, portable or off, found 'sse9'", 1);
}

TEST(Cli, BadInputFailsCleanly) {
  test::TempDir dir;
  expectCleanFailure(privmap("inspect scene --scene " + (dir / "none.yaml").string()), "none.yaml");
  const auto bad_scene = dir.write("bad.yaml", "groups: [arm_torso]\nwings: 2\n");
  expectCleanFailure(privmap("inspect scene --scene " + bad_scene.string()), "bad.yaml:2: wings");
  const auto rows = dir.write("rows.csv",
                              "base_x,base_y,base_yaw,head_pan_joint,head_tilt_joint\n"
                              "0,0,0,0,0\n1,2,3\n");
  expectCleanFailure(privmap("inspect collision --scene " + scene("navigation_9.yaml") +
                             " --group base_head --configs " + rows.string()),
                     "rows.csv:3: expected 5 values, found 3");
  const auto nan = dir.write("nan.csv",
                             "base_x,base_y,base_yaw,head_pan_joint,head_tilt_joint\n"
                             "0,0,0,0,0\nnan,0,0,0,0\n");
  expectCleanFailure(privmap("inspect fk --scene " + scene("navigation_9.yaml") +
                             " --group base_head --configs " + nan.string()),
                     "nan.csv:3:1: column 'base_x'");
  expectCleanFailure(privmap("inspect fk --scene " + scene("navigation_9.yaml") +
                             " --group arm_torso --configs " + nan.string()),
                     "arm_torso");
}

TEST(Cli, FrontOptionsFailCleanlyAndWriteNothing) {
  test::TempDir dir;
  const std::string files = " --scene " + scene("navigation_9.yaml") + " --roadmap " +
                            (dir / "r.roadmap").string() + " --labels " +
                            (dir / "l.labels").string() + " -o " + (dir / "out").string();
  expectCleanFailure(privmap("front" + files + " --budgets 1.1"), "--budgets: ");
  expectCleanFailure(privmap("front" + files + " --full --budgets 1.1,1"),
                     "--budgets: length budget '1' is not allowed");
  expectCleanFailure(privmap("front" + files + " --weights 2,0.5"), "--weights: ");
  expectCleanFailure(privmap("front" + files), "l.labels: cannot open");
  // The sweep's limits and option checks (docs/limits.md), checked before any file is read.
  expectCleanFailure(privmap("front" + files + " --queries -5"), "--queries: ");
  expectCleanFailure(privmap("front" + files + " --queries 2e5"), "--allow-large");
  expectCleanFailure(privmap("front" + files + " --seed 1.5"), "--seed: ", 2);
  expectCleanFailure(privmap("front" + files + " --threads 5000"), "--threads: ", 2);
  const std::string same = " --scene " + scene("navigation_9.yaml") + " --roadmap " +
                           (dir / "r.roadmap").string() + " --labels " +
                           (dir / "l.labels").string() + " -o " + (dir / "l.labels").string();
  std::ofstream(dir / "l.labels") << "kept";
  expectCleanFailure(privmap("front" + same), "-o: ");
  EXPECT_EQ(test::readAll(dir / "l.labels"), "kept");
  expectCleanFailure(privmap("sweep" + files + " --from-front " + (dir / "none").string()),
                     "none/manifest.json");
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));
}

TEST(Cli, QuickBenchReportsFkAndCollisionRates) {
  const CommandRun run = privmap("bench --quick");
  ASSERT_EQ(run.status, 0) << run.err;
  const json report = json::parse(run.out);
  for (const char* group : {"arm_torso", "base_head"}) {
    EXPECT_GT(report["fk"][group]["fk_calls_per_second"].get<double>(), 0.0);
    EXPECT_GT(report["collision"][group]["checks_per_second_1_thread"].get<double>(), 0.0);
    const double valid = report["collision"][group]["valid_fraction"].get<double>();
    EXPECT_GT(valid, 0.0);
    EXPECT_LT(valid, 1.0);
  }
  for (const char* file : {"manipulation_1.yaml", "manipulation_3.yaml", "navigation_9.yaml"}) {
    const json& l = report["label"][file];
    EXPECT_TRUE(l["identical_labels_threads_vs_1"].get<bool>()) << file;
    EXPECT_GT(l["rays"]["segments_per_second"].get<double>(), 0.0) << file;
    EXPECT_GT(l["sample"]["segment_agreement_with_reference"].get<double>(), 0.99) << file;
    EXPECT_GT(l["sample"]["speedup_over_all_rays_bound"].get<double>(), 1.0) << file;
  }
  const json& sweep = report["sweep"];
  EXPECT_TRUE(sweep["costs_equal"].get<bool>());
  EXPECT_GT(sweep["marginal_cost_ratio"].get<double>(), 1.0);
  EXPECT_TRUE(sweep["sweep"]["identical_results_threads_vs_1"].get<bool>());
  for (const json& crowd : report["crowds"]["crowds"]) {
    EXPECT_GT(crowd["speedup_instance_over_rebuild"].get<double>(), 1.0) << crowd.dump();
    EXPECT_GT(crowd["labelled_segments"].get<double>(), 0.0);
  }
}

TEST(Cli, LabelRefusesARoadmapOfAnotherSceneAndWritesNothing) {
  test::TempDir dir;
  const auto r = dir / "m3.roadmap";
  const CommandRun built = privmap("roadmap --scene " + scene("manipulation_3.yaml") +
                                   " --group arm_torso --vertices 60 --quiet -o " + r.string());
  ASSERT_EQ(built.status, 0) << built.err;
  const auto labels = dir / "m.labels";
  expectCleanFailure(privmap("label --scene " + scene("manipulation_1.yaml") + " --roadmap " +
                             r.string() + " --quiet -o " + labels.string()),
                     "scene hash");
  EXPECT_FALSE(std::filesystem::exists(labels));
  expectCleanFailure(privmap("label --scene " + scene("manipulation_3.yaml") + " --roadmap " +
                             r.string() + " --rays 0 --quiet -o " + labels.string()),
                     "--rays");
  EXPECT_FALSE(std::filesystem::exists(labels));

  const CommandRun ok = privmap("label --scene " + scene("manipulation_3.yaml") + " --roadmap " +
                                r.string() + " -o " + labels.string());
  ASSERT_EQ(ok.status, 0) << ok.err;
  EXPECT_NE(ok.out.find("labels: "), std::string::npos) << ok.out;
  EXPECT_NE(ok.err.find("label arm_torso"), std::string::npos) << ok.err;  // progress lines
  EXPECT_TRUE(std::filesystem::exists(labels));
}

}  // namespace
}  // namespace privmap::batch
