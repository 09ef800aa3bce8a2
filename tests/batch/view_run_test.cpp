// privmap run's pictures: drawn through the viewer, cached like every stage, and changing
// nothing else the run writes; without Chromium the run says so once.

#include <cstdlib>
#include <sstream>

#include "../test_support.hpp"
#include "privmap/experiment/run_command.hpp"
#include "privmap/view/headless_renderer.hpp"

namespace privmap::test {
namespace {

namespace fs = std::filesystem;

/// The tiny scene and a one-study experiment on it, in a temporary folder.
struct PictureExperiment {
  TempDir dir;
  fs::path experiment;
  PictureExperiment() {
    dir.write("tiny.yaml", readAll(testData() / "tiny_scene.yaml"));
    fs::copy(testData() / "two_link.yaml", dir / "two_link.yaml");
    fs::copy(testData() / "two_link.urdf", dir / "two_link.urdf");
    experiment = dir.write("pictures.yaml",
                           "name: pictures\n"
                           "defaults: {weights: [1, 5, -5], queries: 5, roadmap: {vertices: 60}}\n"
                           "studies:\n"
                           "  - {name: arm, title: the arm, scene: tiny.yaml, group: arm}\n");
  }
  batch::RunSummary run(const fs::path& output, bool pictures, std::string* log_text) const {
    batch::RunOptions o;
    o.experiment = experiment;
    o.output = output;
    o.plots = false;  // the figures have tests of their own
    o.pictures = pictures;
    std::ostringstream out, log;
    const batch::RunSummary s = batch::runExperiment(o, out, log);
    *log_text = log.str();
    return s;
  }
};

TEST(RunPictures, WithoutChromiumTheRunSaysSoOnceAndWritesEverythingElse) {
  const PictureExperiment e;
  ::setenv("PRIVMAP_CHROMIUM", (e.dir / "no-such-browser").c_str(), 1);
  std::string log;
  const batch::RunSummary s = e.run(e.dir / "out", true, &log);
  ::unsetenv("PRIVMAP_CHROMIUM");
  EXPECT_EQ(s.stages_run, 3u);
  std::size_t notes = 0;
  for (std::size_t at = log.find("[picture] skipped"); at != std::string::npos;
       at = log.find("[picture] skipped", at + 1))
    ++notes;
  EXPECT_EQ(notes, 1u) << log;
  EXPECT_TRUE(fs::exists(e.dir / "out/studies/arm/runs.csv"));
  EXPECT_FALSE(fs::exists(e.dir / "out/figures/arm.paths.png"));
  EXPECT_NE(readAll(e.dir / "out/report.md").find("No pictures were drawn: Chromium was not found"),
            std::string::npos);
}

TEST(RunPictures, DrawnOnceThenCachedAndNothingElseChanges) {
  if (!view::findChromium()) GTEST_SKIP() << "Chromium is not installed (/usr/bin/chromium)";
  const PictureExperiment e;
  std::string log;
  const batch::RunSummary first = e.run(e.dir / "with", true, &log);
  EXPECT_NE(log.find("[picture] arm: query "), std::string::npos) << log;
  const fs::path figures = e.dir / "with/figures";
  const std::string scene = readAll(figures / "arm.scene.png");
  const std::string paths = readAll(figures / "arm.paths.png");
  EXPECT_EQ(scene.substr(1, 3), "PNG");
  EXPECT_EQ(paths.substr(1, 3), "PNG");
  const std::string report = readAll(e.dir / "with/report.md");
  for (const char* f :
       {"## Pictures: what the camera sees", "![arm scene](figures/arm.scene.png)",
        "| violating | -5 |", "| agnostic | 1 |", "| preserving | 5 |", "page/index.html"})
    EXPECT_NE(report.find(f), std::string::npos) << f;

  // Again: no browser, the same pictures; pictures are not stages.
  const batch::RunSummary again = e.run(e.dir / "with", true, &log);
  EXPECT_NE(log.find("[picture] 1 studies' pictures cached"), std::string::npos) << log;
  EXPECT_EQ(readAll(figures / "arm.paths.png"), paths);
  EXPECT_EQ(again.stages_cached, first.stages_run);

  // Without pictures the study's results are the same bytes.
  const batch::RunSummary plain = e.run(e.dir / "without", false, &log);
  EXPECT_EQ(plain.stages_run, first.stages_run);
  for (const char* f : {"studies/arm/runs.csv", "studies/arm/summary.json"})
    EXPECT_EQ(readAll(e.dir / "with" / f), readAll(e.dir / "without" / f)) << f;
  EXPECT_EQ(readAll(e.dir / "without/report.md").find("## Pictures"), std::string::npos);
}

}  // namespace
}  // namespace privmap::test
