// Planner studies in experiments: the `planners:` entry (defaults, refusals), and a miniature
// `privmap run` asking for one: the stage, its cache, its figure and the report's section.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <sstream>

#include "../test_support.hpp"
#include "privmap/experiment/experiment.hpp"
#include "privmap/experiment/python_scripts.hpp"
#include "privmap/experiment/run_command.hpp"

namespace privmap::batch {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

/// An experiment file of one study on manipulation_1 with `study` lines added.
fs::path experimentFile(const test::TempDir& dir, const std::string& study) {
  static int count = 0;
  std::string text = "name: t\ndefaults:\n  queries: 30\nstudies:\n  - name: a\n    scene: ";
  text += test::shippedScene("manipulation_1.yaml").string();
  text += "\n    group: arm_torso\n";
  text += study;
  return dir.write("e" + std::to_string(++count) + ".yaml", text);
}

TEST(ExperimentPlanners, TrueGivesTheDefaultStudyAndAMapReplacesItsFields) {
  test::TempDir dir;
  Experiment e = loadExperiment(experimentFile(dir, ""));
  EXPECT_FALSE(e.studies[0].planners.has_value());
  e = loadExperiment(experimentFile(dir, "    planners: true\n"));
  ASSERT_TRUE(e.studies[0].planners.has_value());
  const PlannerStudySettings& d = *e.studies[0].planners;
  EXPECT_EQ(d.agnostic_planners.size(), 6u);
  EXPECT_EQ(d.privacy_planners.size(), 3u);
  EXPECT_EQ(d.queries, 10u);  // at most 10 of the study's 30
  EXPECT_EQ(d.time_budget, 1.0);
  e = loadExperiment(experimentFile(
      dir,
      "    planners: {agnostic: [PRM], privacy: [], weights: [2], budget: 0.5, queries: 30, "
      "runs: 2, seed: 7, simplify: false}\n"));
  const PlannerStudySettings& p = *e.studies[0].planners;
  EXPECT_EQ(p.agnostic_planners, std::vector<std::string>{"PRM"});
  EXPECT_TRUE(p.privacy_planners.empty());
  EXPECT_EQ(p.weights, std::vector<double>{2});
  EXPECT_EQ(p.time_budget, 0.5);
  EXPECT_EQ(p.queries, 30u);
  EXPECT_EQ(p.runs, 2u);
  EXPECT_EQ(p.planner_seed, 7u);
  EXPECT_EQ(p.seed, 1u);  // the study's query seed: the sweep's queries
  EXPECT_FALSE(p.simplify);
}

TEST(ExperimentPlanners, BadPlannersNameFileLineAndField) {
  test::TempDir dir;
  const auto bad = [&](const std::string& study, std::initializer_list<std::string> fragments) {
    const fs::path file = experimentFile(dir, study);
    SCOPED_TRACE(study);
    test::expectInputError([&] { loadExperiment(file); }, {file.string() + ":8: "});
    test::expectInputError([&] { loadExperiment(file); }, fragments);
  };
  bad("    planners: {agnostic: [RRTConect]}\n",
      {"studies[0].planners.agnostic[0]: unknown planner 'RRTConect'", "RRTConnect"});
  bad("    planners: {agnostic: [PRM, PRM]}\n", {"planner 'PRM' is listed twice"});
  bad("    planners: {budget: 0}\n", {"studies[0].planners.budget", "greater than 0"});
  bad("    planners: {budget: .nan}\n", {"studies[0].planners.budget", "finite number"});
  bad("    planners: {queries: 31}\n", {"studies[0].planners.queries", "from 1 to 30"});
  bad("    planners: {weights: [0.5]}\n", {"studies[0].planners.weights[0]", "0.5"});
  bad("    planners: {agnostic: [], privacy: []}\n", {"at least one planner"});
  bad("    planners: {speed: 2}\n", {"studies[0].planners", "speed"});
}

TEST(ExperimentPlanners, MiniatureRunWritesThePlannerStudyCachesItAndReportsIt) {
  test::TempDir dir;
  dir.write("tiny.yaml", test::readAll(test::testData() / "tiny_scene.yaml"));
  fs::copy(test::testData() / "two_link.yaml", dir / "two_link.yaml");
  fs::copy(test::testData() / "two_link.urdf", dir / "two_link.urdf");
  const auto file =
      dir.write("mini.yaml",
                "name: mini\ndefaults:\n  queries: 4\n  roadmap: {vertices: 60}\nstudies:\n"
                "  - name: arm\n    scene: tiny.yaml\n    group: arm\n    weights: [1, -2]\n"
                "    planners: {agnostic: [RRTConnect, PRM], privacy: [RRTstar], weights: [5, -5], "
                "budget: 0.05, queries: 2}\n");
  RunOptions o;
  o.experiment = file;
  o.output = dir / "out";
  o.plots = plottingAvailable();
  std::ostringstream out, log;
  const RunSummary first = runExperiment(o, out, log);
  EXPECT_EQ(first.stages_run, 4u) << log.str();  // roadmap, labels, sweep, planners
  EXPECT_NE(log.str().find("[planners] arm: 8 solves (2 queries"), std::string::npos) << log.str();
  const fs::path planners = o.output / "studies/arm.planners";
  for (const char* f : {"runs.csv", "summary.json", "manifest.json", "logs/length_q0.log",
                        "logs/privacy_w-5_q1.log"})
    EXPECT_TRUE(fs::exists(planners / f)) << f;
  const test::CsvTable runs(test::readAll(planners / "runs.csv"));
  EXPECT_EQ(runs.rows.size(), 8u);  // 2 queries x (2 planners + 1 planner x 2 weights)
  const std::string report = test::readAll(o.output / "report.md");
  for (const char* f : {"### OMPL planners", "| RRTConnect | path length |",
                        "| RRTstar | privacy, w = -5 |", "By accident, the path-length planners: "})
    EXPECT_NE(report.find(f), std::string::npos) << f << " not in\n" << report;
  if (o.plots) EXPECT_TRUE(fs::exists(o.output / "figures/arm.planners.png")) << log.str();
  const json run = json::parse(test::readAll(o.output / "run.json"));
  EXPECT_EQ(run["studies"][0]["planners"]["cached"], false);

  std::ostringstream again_log;
  const RunSummary again = runExperiment(o, out, again_log);
  EXPECT_EQ(again.stages_run, 0u) << again_log.str();
  EXPECT_EQ(again.stages_cached, 4u);
  EXPECT_NE(again_log.str().find("[planners] arm: cached"), std::string::npos);
}

}  // namespace
}  // namespace privmap::batch
