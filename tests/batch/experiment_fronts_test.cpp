// Trade-off fronts in experiments: the `fronts:` entry (defaults, studies, refusals), and a
// miniature `privmap run` asking for them: the stage, its cache, the report's sections.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <sstream>
#include <tuple>

#include "../test_support.hpp"
#include "labelled_tiny.hpp"
#include "privmap/cli/front_command.hpp"
#include "privmap/cli/sweep_command.hpp"
#include "privmap/experiment/experiment.hpp"
#include "privmap/experiment/python_scripts.hpp"
#include "privmap/experiment/run_command.hpp"

namespace privmap::batch {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

/// An experiment file of one study on manipulation_1 with `defaults` and `study` lines added.
fs::path experimentFile(const test::TempDir& dir, const std::string& defaults,
                        const std::string& study) {
  static int count = 0;
  std::string text = "name: t\ndefaults:\n  queries: 3\n";
  text += defaults;
  text += "studies:\n  - name: a\n    scene: ";
  text += test::shippedScene("manipulation_1.yaml").string();
  text += "\n    group: arm_torso\n";
  text += study;
  return dir.write("e" + std::to_string(++count) + ".yaml", text);
}

TEST(ExperimentFronts, PaperFileAsksForFullFrontsOnEveryStudy) {
  const Experiment e = loadExperiment(test::sourceDir() / "experiments" / "paper.yaml");
  ASSERT_EQ(e.studies.size(), 6u);
  for (const Study& s : e.studies) {
    ASSERT_TRUE(s.fronts.has_value()) << s.name;
    EXPECT_TRUE(s.fronts->full);
    EXPECT_EQ(s.fronts->budgets, defaultLengthBudgets());
  }
}

TEST(ExperimentFronts, TrueFalseAndFullFrontsMergeOverDefaults) {
  test::TempDir dir;
  Experiment e = loadExperiment(experimentFile(dir, "", ""));
  EXPECT_FALSE(e.studies[0].fronts.has_value());
  e = loadExperiment(experimentFile(dir, "  fronts: true\n", ""));
  ASSERT_TRUE(e.studies[0].fronts.has_value());
  EXPECT_FALSE(e.studies[0].fronts->full);
  e = loadExperiment(experimentFile(dir, "  fronts: {full: true}\n", "    fronts: false\n"));
  EXPECT_FALSE(e.studies[0].fronts.has_value());
  e = loadExperiment(experimentFile(dir, "", "    fronts: {full: yes, budgets: [1.5, 1.01]}\n"));
  ASSERT_TRUE(e.studies[0].fronts.has_value());
  EXPECT_TRUE(e.studies[0].fronts->full);
  EXPECT_EQ(e.studies[0].fronts->budgets, (std::vector<double>{1.5, 1.01}));
}

TEST(ExperimentFronts, BadFrontsNameFileLineAndField) {
  test::TempDir dir;
  const auto bad = [&](const std::string& study, std::initializer_list<std::string> fragments) {
    const fs::path file = experimentFile(dir, "", study);
    SCOPED_TRACE(study);
    test::expectInputError([&] { loadExperiment(file); }, {file.string() + ":8: "});
    test::expectInputError([&] { loadExperiment(file); }, fragments);
  };
  bad("    fronts: maybe\n", {"studies[0].fronts: expected true or false", "'maybe'"});
  bad("    fronts: [1]\n", {"studies[0].fronts: expected true or false"});
  bad("    fronts: {whole: true}\n", {"studies[0].fronts", "whole"});
  bad("    fronts: {budgets: [1.1]}\n", {"studies[0].fronts.budgets", "add full: true"});
  bad("    fronts: {full: true, budgets: [1.1, 1]}\n",
      {"studies[0].fronts.budgets[1]: length budget 1 is not allowed", "greater than 1"});
  bad("    fronts: {full: true, budgets: [1.1, 1.1]}\n",
      {"studies[0].fronts.budgets[1]: length budget 1.1 is listed twice"});
  bad("    fronts: {full: true, budgets: []}\n", {"list at least one length budget"});
  const fs::path crowd =
      dir.write("crowd.yaml", "name: t\nstudies:\n  - name: a\n    scene: " +
                                  test::shippedScene("workfloor.yaml").string() +
                                  "\n    group: base_head\n    fronts: true\n"
                                  "    crowd: {sizes: [1], region: {x: [-3, 3], y: [-2, 2]}}\n");
  test::expectInputError(
      [&] { loadExperiment(crowd); },
      {"crowd.yaml:6: studies[0].fronts: a crowd study has no trade-off fronts"});
}

TEST(ExperimentFronts, MiniatureRunWritesFrontsCachesThemAndReportsThem) {
  test::TempDir dir;
  const auto scene = dir.write("tiny.yaml", test::readAll(test::testData() / "tiny_scene.yaml"));
  fs::copy(test::testData() / "two_link.yaml", dir / "two_link.yaml");
  fs::copy(test::testData() / "two_link.urdf", dir / "two_link.urdf");
  const auto file =
      dir.write("mini.yaml",
                "name: mini\ndefaults:\n  queries: 8\n  roadmap: {vertices: 60}\n"
                "  fronts: {full: true}\nstudies:\n"
                "  - {name: arm, scene: tiny.yaml, group: arm, weights: [1, 2, -2]}\n");
  RunOptions o;
  o.experiment = file;
  o.output = dir / "out";
  o.plots = false;  // the figure has a test of its own
  std::ostringstream out, log;
  const RunSummary first = runExperiment(o, out, log);
  EXPECT_EQ(first.stages_run, 4u) << log.str();  // roadmap, labels, sweep, fronts
  EXPECT_NE(log.str().find("[fronts] arm: 8 queries"), std::string::npos) << log.str();
  const fs::path fronts = o.output / "studies/arm.fronts";
  for (const char* f : {"fronts.csv", "budgets.csv", "curves.csv", "summary.json", "manifest.json"})
    EXPECT_TRUE(fs::exists(fronts / f)) << f;
  const std::string report = test::readAll(o.output / "report.md");
  for (const char* f : {"## Every weight at once: trade-off fronts", "### Every weight at once",
                        "Within 10% more length, a double agent reaches",
                        "The hulls' lookups at the sweep's weights give its means (largest "
                        "difference in mean violation fraction or length ratio: 0)",
                        "| length budget | careful planner"})
    EXPECT_NE(report.find(f), std::string::npos) << f << " not in\n" << report;
  const json run = json::parse(test::readAll(o.output / "run.json"));
  EXPECT_EQ(run["studies"][0]["fronts"]["cached"], false);

  std::ostringstream again_log;
  const RunSummary again = runExperiment(o, out, again_log);
  EXPECT_EQ(again.stages_run, 0u) << again_log.str();
  EXPECT_EQ(again.stages_cached, 4u);
  EXPECT_NE(again_log.str().find("[fronts] arm: cached"), std::string::npos);
}

TEST(ExperimentFronts, PlotFrontsDrawsAFrontFolderWithItsSweepMarked) {
  if (!plottingAvailable()) GTEST_SKIP() << "no matplotlib and pandas for /usr/bin/python3";
  const test::LabelledTiny t({}, 60);
  FrontOptions f;
  f.queries = 10;
  SweepOptions s;
  s.queries = 10;
  std::tie(f.scene, f.roadmap, f.labels) = std::tie(t.scene, t.roadmap, t.labels);
  f.output = t.dir / "front";
  std::tie(s.scene, s.roadmap, s.labels) = std::tie(t.scene, t.roadmap, t.labels);
  s.output = t.dir / "sweep";
  std::ostringstream ignored;
  frontCommand(f, ignored);
  sweepCommand(s, ignored);
  const fs::path prefix = t.dir / "figure";
  EXPECT_EQ(runPythonScript("plot_fronts.py",
                            {f.output.string(), "--sweeps", s.output.string(), "--labels", "tiny",
                             "-o", prefix.string()},
                            true),
            0);
  EXPECT_TRUE(fs::exists(t.dir / "figure.png"));
  EXPECT_TRUE(fs::exists(t.dir / "figure.pdf"));
}

}  // namespace
}  // namespace privmap::batch
