// `privmap run` on a miniature experiment: every stage end to end, the cache (nothing changed,
// a weight changed, the crowd changed), a failure that keeps finished stages, the figures.

#include "privmap/experiment/run_command.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <sstream>

#include "../test_support.hpp"
#include "labelled_tiny.hpp"
#include "privmap/experiment/python_scripts.hpp"
#include "privmap/scenes/data_dir.hpp"

namespace privmap::batch {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

/// The tiny scene (robot files beside it) and a two-study experiment over its arm.
struct MiniExperiment {
  test::TempDir dir;
  fs::path scene, experiment, output;

  MiniExperiment() {
    scene = dir.write("tiny.yaml", test::readAll(test::testData() / "tiny_scene.yaml"));
    fs::copy(test::testData() / "two_link.yaml", dir / "two_link.yaml");
    fs::copy(test::testData() / "two_link.urdf", dir / "two_link.urdf");
    output = dir / "out";
    write("[1, 2, -2]");
  }
  void write(const std::string& rays_weights) {
    experiment = dir.write("mini.yaml",
                           "name: mini\n"
                           "defaults:\n"
                           "  queries: 5\n"
                           "  roadmap: {vertices: 60}\n"
                           "studies:\n"
                           "  - name: arm_cone\n"
                           "    scene: tiny.yaml\n"
                           "    group: arm\n"
                           "    weights: [1, 2, -2]\n"
                           "    labels: {model: analytic}\n"
                           "  - name: arm_rays\n"
                           "    title: the arm with occlusion\n"
                           "    scene: tiny.yaml\n"
                           "    group: arm\n"
                           "    weights: " +
                               rays_weights + "\n");
  }
  RunSummary run(std::string* log_text = nullptr) const {
    RunOptions o;
    o.experiment = experiment;
    o.output = output;
    o.command = "privmap run mini.yaml";
    std::ostringstream out, log;
    const RunSummary s = runExperiment(o, out, log);
    EXPECT_NE(out.str().find("run mini: 2 studies"), std::string::npos) << out.str();
    if (log_text) *log_text = log.str();
    return s;
  }
  std::size_t cachedSweeps() const {
    std::size_t n = 0;
    for (const auto& e : fs::directory_iterator(output / "cache/sweeps")) n += e.is_directory();
    return n;
  }
};

TEST(RunCommand, MiniatureExperimentEndToEndWithItsCache) {
  MiniExperiment m;
  std::string log;
  const RunSummary first = m.run(&log);
  // One roadmap (both studies use the same scene and group), two labels, two sweeps.
  EXPECT_EQ(first.stages_run, 5u) << log;
  EXPECT_EQ(first.stages_cached, 0u);
  for (const char* f : {"[roadmap] tiny arm: built", "[labels] tiny arm (analytic)",
                        "[labels] tiny arm (rays 1024, occlusion on)",
                        "[sweep] arm_cone: 5 queries", "[sweep] arm_rays: 5 queries"})
    EXPECT_NE(log.find(f), std::string::npos) << f << " not in\n" << log;

  for (const char* study : {"arm_cone", "arm_rays"}) {
    const fs::path folder = m.output / "studies" / study;
    for (const char* file : {"runs.csv", "summary.json", "manifest.json"})
      EXPECT_TRUE(fs::exists(folder / file)) << folder / file;
    std::istringstream runs(test::readAll(folder / "runs.csv"));
    std::size_t rows = 0;
    for (std::string line; std::getline(runs, line);) ++rows;
    EXPECT_EQ(rows, 1u + 5u * 3u);
  }
  const std::string report = test::readAll(m.output / "report.md");
  for (const char* f : {"# privmap run: mini", "## The paper's claims", "## arm_cone",
                        "## arm_rays: the arm with occlusion", "| weight | mean violation fraction",
                        "At w = −2 violations exceed 0.58"})
    EXPECT_NE(report.find(f), std::string::npos) << f;
  const json run = json::parse(test::readAll(m.output / "run.json"));
  EXPECT_EQ(run["experiment_name"], "mini");
  EXPECT_EQ(run["studies"].size(), 2u);

  if (plottingAvailable()) {
    for (const char* f : {"arm_cone.png", "arm_cone.pdf", "arm_rays.png", "overview.png"})
      EXPECT_TRUE(fs::exists(m.output / "figures" / f)) << f;
    EXPECT_NE(report.find("![arm_rays](figures/arm_rays.png)"), std::string::npos);
  } else {
    EXPECT_NE(log.find("[figure] skipped"), std::string::npos) << log;
  }

  // Nothing changed: nothing runs.
  const RunSummary again = m.run(&log);
  EXPECT_EQ(again.stages_run, 0u) << log;
  EXPECT_EQ(again.stages_cached, 5u);
  EXPECT_NE(log.find("[sweep] arm_rays: cached"), std::string::npos) << log;

  // One study's weights changed: only its sweep runs; the earlier sweep stays in the cache.
  m.write("[1, 5, -5]");
  const RunSummary weights = m.run(&log);
  EXPECT_EQ(weights.stages_run, 1u) << log;
  EXPECT_NE(log.find("[sweep] arm_rays: 5 queries"), std::string::npos) << log;
  EXPECT_EQ(m.cachedSweeps(), 3u);
  EXPECT_NE(test::readAll(m.output / "studies/arm_rays/runs.csv").find("\n0,5,"),
            std::string::npos);

  // The person moved (people are obstacles): the roadmap is rebuilt, both studies relabelled.
  std::string scene = test::readAll(m.scene);
  scene.replace(scene.find("[1.5, 0.0, 0.0]"), 15, "[1.6, 0.0, 0.0]");
  m.dir.write("tiny.yaml", scene);
  const RunSummary crowd = m.run(&log);
  EXPECT_EQ(crowd.stages_run, 5u) << log;
}

TEST(RunCommand, AFailureKeepsEveryFinishedStage) {
  MiniExperiment m;
  // A folder where the run wants to put a study's link: the run fails after the sweeps.
  m.dir.write("out/studies/arm_cone/mine.txt", "in the way");
  m.dir.write("out/run.json", "{\"experiment_name\": \"mini\"}");
  RunOptions o;
  o.experiment = m.experiment;
  o.output = m.output;
  std::ostringstream out, log;
  EXPECT_ANY_THROW(runExperiment(o, out, log));
  fs::remove_all(m.output / "studies/arm_cone");
  const RunSummary after = m.run();
  EXPECT_EQ(after.stages_run, 0u);  // roadmap, labels and sweeps were all kept
  EXPECT_EQ(after.stages_cached, 5u);
}

TEST(RunCommand, CrowdStudyEndToEndWithItsCacheAndFigure) {
  test::TempDir dir;
  const auto experiment =
      dir.write("crowds.yaml",
                "name: crowds\n"
                "studies:\n"
                "  - name: floor\n"
                "    scene: " +
                    (scenes::dataDirectory() / "workfloor.yaml").string() +
                    "\n"
                    "    group: base_head\n"
                    "    weights: [1, 10]\n"
                    "    queries: 3\n"
                    "    roadmap: {vertices: 80}\n"
                    "    crowd: {sizes: [1, 4], seeds: 1, region: {x: [-3, 3], y: [-2, 2]}}\n");
  RunOptions o;
  o.experiment = experiment;
  o.output = dir / "out";
  std::ostringstream out, log;
  const RunSummary first = runExperiment(o, out, log);
  EXPECT_EQ(first.stages_run, 2u) << log.str();  // the roadmap and the crowd study
  EXPECT_NE(log.str().find("[crowd] floor: 4 people (seed 1)"), std::string::npos) << log.str();
  for (const char* f : {"runs.csv", "instances.csv", "summary.json", "manifest.json"})
    EXPECT_TRUE(fs::exists(o.output / "studies/floor" / f)) << f;
  const std::string report = test::readAll(o.output / "report.md");
  EXPECT_NE(report.find("## floor"), std::string::npos);
  EXPECT_NE(report.find("| people | w = 1: violation"), std::string::npos) << report;
  EXPECT_EQ(report.find("The paper's claims"), std::string::npos);  // no sweep studies
  if (plottingAvailable()) {
    EXPECT_TRUE(fs::exists(o.output / "figures/floor.png"));
  }

  std::ostringstream again_log;
  const RunSummary again = runExperiment(o, out, again_log);
  EXPECT_EQ(again.stages_run, 0u) << again_log.str();
  EXPECT_NE(again_log.str().find("[crowd] floor: cached"), std::string::npos);
}

TEST(RunCommand, AnInterruptedRunResumesIntoItsFolderWithTheSameResults) {
  MiniExperiment whole;
  whole.run();
  MiniExperiment m;
  RunOptions o;
  o.experiment = m.experiment;
  o.output = m.output;
  o.cancelled = [] { return true; };  // Ctrl-C at the first chance
  std::ostringstream out, log;
  EXPECT_THROW(runExperiment(o, out, log), Cancelled);
  EXPECT_FALSE(fs::exists(m.output / "run.json"));
  const RunSummary resumed = m.run();  // the same command again: not refused
  EXPECT_EQ(resumed.stages_run + resumed.stages_cached, 5u);
  for (const char* study : {"arm_cone", "arm_rays"})
    EXPECT_EQ(test::readAll(m.output / "studies" / study / "runs.csv"),
              test::readAll(whole.output / "studies" / study / "runs.csv"))
        << study;
}

TEST(RunCommand, ABadExperimentCreatesNoFolder) {
  MiniExperiment m;
  std::string text = test::readAll(m.experiment);
  text.replace(text.find("{vertices: 60}"), 14, "{vertices: 1e12}");
  m.dir.write("mini.yaml", text);
  test::expectInputError([&] { m.run(); }, {"mini.yaml:4: defaults.roadmap.vertices: "});
  EXPECT_FALSE(fs::exists(m.output));
}

// The segments a labelling would take are known once the roadmap exists: a resolution that
// makes too many is refused then, for a crowd study as for a fixed scene, and the roadmap kept.
TEST(RunCommand, AResolutionOverTheSegmentLimitIsRefusedBeforeAnyLabelling) {
  test::TempDir dir;
  const std::string study =
      "name: fine\n"
      "studies:\n"
      "  - name: floor\n"
      "    scene: " +
      (scenes::dataDirectory() / "workfloor.yaml").string() +
      "\n"
      "    group: base_head\n"
      "    queries: 3\n"
      "    roadmap: {vertices: 40}\n"
      "    labels: {resolution: 1e-6}\n";
  for (const std::string& crowd :
       {std::string(), std::string("    crowd: {sizes: [1], seeds: 1, region: {x: [-3, 3], y: "
                                   "[-2, 2]}}\n")}) {
    RunOptions o;
    o.experiment = dir.write("fine.yaml", study + crowd);
    o.output = dir / (crowd.empty() ? "fixed" : "crowd");
    std::ostringstream out, log;
    test::expectInputError([&] { runExperiment(o, out, log); },
                           {"study 'floor': labels.resolution", "allow_large: true"});
    EXPECT_EQ(log.str().find("[labels]"), std::string::npos) << log.str();
    EXPECT_EQ(log.str().find("[crowd]"), std::string::npos) << log.str();
    EXPECT_FALSE(fs::is_empty(o.output / "cache/roadmaps")) << "the roadmap is kept";
  }
}

TEST(RunCommand, RefusesAFolderThatIsNotItsOwn) {
  MiniExperiment m;
  m.dir.write("out/thesis.tex", "mine");
  test::expectInputError([&] { m.run(); }, {m.output.string(), "not a privmap run folder"});
  fs::remove(m.output / "thesis.tex");
  m.dir.write("out/run.json", "{\"experiment_name\": \"other\"}");
  test::expectInputError([&] { m.run(); }, {"holds the run of experiment 'other'"});
}

}  // namespace
}  // namespace privmap::batch
