// The cameras-and-targets study in experiments (docs/cameras.md): the `labels.cameras`,
// `focus` and `sensors` entries, their refusals, and a miniature `privmap run` with the stage,
// its tables, its cache and its report section.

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

/// A folder with the two-camera test scene and its robot.
struct TwoCameraFolder {
  test::TempDir dir;
  TwoCameraFolder() {
    dir.write("scene.yaml", test::readAll(test::testData() / "two_cameras_scene.yaml"));
    fs::copy(test::testData() / "two_link.yaml", dir / "two_link.yaml");
    fs::copy(test::testData() / "two_link.urdf", dir / "two_link.urdf");
  }
  fs::path experiment(const std::string& study) {
    return dir.write("e.yaml",
                     "name: mini\ndefaults:\n  queries: 8\n  roadmap: {vertices: 60}\n"
                     "studies:\n  - name: arm\n    scene: scene.yaml\n    group: arm\n" +
                         study);
  }
};

TEST(ExperimentSensors, CamerasFocusAndSensorsAreReadAndChecked) {
  TwoCameraFolder f;
  const Experiment e = loadExperiment(
      f.experiment("    labels: {cameras: [camera, head]}\n"
                   "    focus: {cameras: [head], targets: [bob], others_weight: 3}\n"));
  const Study& s = e.studies[0];
  EXPECT_EQ(s.labels.cameras, (std::vector<std::string>{"camera", "head"}));
  EXPECT_EQ(s.focus.cameras, std::vector<std::string>{"head"});
  EXPECT_EQ(s.focus.targets, std::vector<std::string>{"bob"});
  EXPECT_EQ(s.focus.others_weight, 3.0);
  EXPECT_NE(describeStudy(s).find("cameras camera+head, weights see head, targets bob (others "
                                  "w = 3)"),
            std::string::npos)
      << describeStudy(s);
  const auto bad = [&](const std::string& study, std::initializer_list<std::string> fragments) {
    const fs::path file = f.experiment(study);
    SCOPED_TRACE(study);
    test::expectInputError([&] { loadExperiment(file); }, fragments);
  };
  bad("    labels: {cameras: [nose]}\n",
      {"e.yaml:9: studies[0].labels.cameras: labels.cameras: unknown camera 'nose' (scene.yaml "
       "has: camera, head)"});
  bad("    focus: {targets: [carol]}\n",
      {"studies[0].focus.targets: focus.targets: unknown person 'carol' (scene.yaml has: bob, "
       "desk)"});
  bad("    focus: {targets: [bob], others_weight: 0.5}\n",
      {"studies[0].focus.others_weight: privacy weight 0.5 is not allowed"});
  bad("    focus: {others_weight: 2}\n", {"weighs the people who are not targets"});
  bad("    labels: {cameras: [camera]}\n    focus: {cameras: [head]}\n",
      {"focus.cameras: 'head' is not among the labels' cameras (camera)"});
  bad("    sensors: true\n", {"studies[0].sensors: compares cameras"});
  bad("    labels: {cameras: [head, head]}\n", {"camera 'head' is listed twice"});
}

TEST(ExperimentSensors, MiniatureRunWritesTheStudyCachesItAndReportsIt) {
  TwoCameraFolder f;
  RunOptions o;
  o.experiment = f.experiment(
      "    weights: [1, -2]\n    labels: {model: analytic, cameras: [camera, head]}\n"
      "    sensors: true\n");
  o.output = f.dir / "out";
  o.plots = false;  // the figure has a test of its own
  std::ostringstream out, log;
  const RunSummary first = runExperiment(o, out, log);
  EXPECT_EQ(first.stages_run, 4u) << log.str();  // roadmap, labels, sweep, sensors
  EXPECT_NE(log.str().find("[sensors] arm: 2 cameras, 2 people, 8 queries x 2 weights"),
            std::string::npos)
      << log.str();
  const fs::path study = o.output / "studies/arm.sensors";
  const test::CsvTable cameras(test::readAll(study / "cameras.csv"));
  EXPECT_EQ(cameras.rows.size(), 8u * 2 * 3);  // queries x weights x views
  const test::CsvTable targets(test::readAll(study / "targets.csv"));
  EXPECT_EQ(targets.rows.size(), 8u * 1 * 3 * 2 * 2);  // queries x weights x views x people x modes
  // Through both cameras a path is seen at least as much as through either one alone.
  for (std::size_t i = 0; i < cameras.rows.size(); ++i) {
    const auto& row = cameras.rows[i];
    if (row.at("solved") != "1") continue;
    const double tool = std::stod(row.at("seen_by:camera"));
    const double head = std::stod(row.at("seen_by:head"));
    const double both = std::stod(row.at("seen_by:camera+head"));
    EXPECT_GE(both, std::max(tool, head));
    EXPECT_LE(both, tool + head + 1e-12);
    // The head camera sees bob all along every path of the arm.
    EXPECT_EQ(head, 1.0);
  }
  const json summary = json::parse(test::readAll(study / "summary.json"));
  EXPECT_EQ(summary["views"], json({"camera", "head", "camera+head"}));
  EXPECT_EQ(summary["targets"].size(), 12u);  // one weight x 3 views x 2 people x 2 modes
  const std::string report = test::readAll(o.output / "report.md");
  for (const char* s : {"### Several cameras and targeted double agents", "| w | planned through |",
                        "| w | through | others |"})
    EXPECT_NE(report.find(s), std::string::npos) << s << " not in\n" << report;
  EXPECT_EQ(json::parse(test::readAll(o.output / "run.json"))["studies"][0]["sensors"]["cached"],
            false);

  std::ostringstream again_log;
  const RunSummary again = runExperiment(o, out, again_log);
  EXPECT_EQ(again.stages_run, 0u) << again_log.str();
  EXPECT_NE(again_log.str().find("[sensors] arm: cached"), std::string::npos);
}

TEST(ExperimentSensors, PlotSensorsDrawsTheStudyFolder) {
  if (!plottingAvailable()) GTEST_SKIP() << "no matplotlib and pandas for /usr/bin/python3";
  TwoCameraFolder f;
  RunOptions o;
  o.experiment = f.experiment(
      "    weights: [1, -2, -5]\n    labels: {model: analytic, cameras: [camera, head]}\n"
      "    sensors: true\n");
  o.output = f.dir / "out";
  std::ostringstream out, log;
  runExperiment(o, out, log);
  EXPECT_TRUE(fs::exists(o.output / "figures/arm.sensors.png")) << log.str();
  EXPECT_NE(test::readAll(o.output / "report.md").find("![arm sensors](figures/arm.sensors.png)"),
            std::string::npos);
}

}  // namespace
}  // namespace privmap::batch
