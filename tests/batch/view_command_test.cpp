// `privmap view` and `privmap export --format gltf|glb` as a user runs them: the page's folder
// and what it holds, and bad input refused in one line with nothing written.

#include "view_fixture.hpp"

namespace privmap::test {
namespace {

namespace fs = std::filesystem;

TEST(ViewCommand, WritesAWholePageOfTheSceneAndTheChosenPaths) {
  const SweptTiny t;
  const fs::path page = t.dir / "page";
  const CommandRun run = privmap("view " + t.inputs() + " --path 0 --edges -o " + page.string());
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_NE(run.out.find("view: tiny (arm), 3 paths, roadmap edges -> "), std::string::npos)
      << run.out;
  for (const char* f : {"index.html", "privmap_viewer.js", "privmap_viewer.css", "view_data.js",
                        "three/three.min.js", "three/OrbitControls.js", "manifest.json"})
    EXPECT_TRUE(fs::is_regular_file(page / f)) << f;
  const std::string data = readAll(page / "view_data.js");
  const auto json_start = data.find('{');
  ASSERT_NE(json_start, std::string::npos);
  const nlohmann::json view =
      nlohmann::json::parse(data.substr(json_start, data.rfind('}') - json_start + 1));
  EXPECT_EQ(view["format"], "privmap-view");
  ASSERT_EQ(view["paths"].size(), 3u);
  for (const auto& p : view["paths"]) EXPECT_EQ(p["query"], 0);
  // One line (two points) per roadmap edge.
  const auto manifest = nlohmann::json::parse(readAll(t.sweep / "manifest.json"));
  const std::size_t edges = manifest["inputs"]["roadmap"]["edges"];
  EXPECT_EQ(view["edges"]["violation_fraction"].size(), edges);
  EXPECT_EQ(view["edges"]["lines"].size(), 6 * edges);
  EXPECT_EQ(view["regions"].size(), 2u);

  // The same page again may replace its folder (same contents); another may not.
  EXPECT_EQ(privmap("view " + t.inputs() + " --path 0 --edges -o " + page.string()).status, 0);
  expectCleanFailure(privmap("view " + t.inputs() + " --path 0:5 -o " + page.string()),
                     page.string());
}

TEST(ViewCommand, ASceneAloneNeedsNoRoadmap) {
  const SweptTiny t;
  const fs::path page = t.dir / "scene";
  const CommandRun run = privmap("view --scene " + t.scene.string() + " -o " + page.string());
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_NE(run.out.find("0 paths"), std::string::npos) << run.out;
}

TEST(ViewCommand, BadInputIsOneLineAndWritesNothing) {
  const SweptTiny t;
  const fs::path out = t.dir / "out";
  expectCleanFailure(privmap("view " + t.inputs() + " --path 99:1 -o " + out.string()),
                     "--path: 99:1: no such path in " + (t.sweep / "paths.jsonl").string());
  expectCleanFailure(privmap("view " + t.inputs() + " --path 0:7 -o " + out.string()),
                     "no such path");
  expectCleanFailure(privmap("view " + t.inputs() + " --path zero -o " + out.string()),
                     "--path: 'zero' is not a path id");
  // The sweep's paths belong to another roadmap.
  const fs::path other = t.otherRoadmap("other.roadmap");
  expectCleanFailure(privmap("view --scene " + t.scene.string() + " --roadmap " + other.string() +
                             " --paths " + t.sweep.string() + " -o " + out.string()),
                     "manifest.json: inputs.roadmap.checksum: the paths are of roadmap");
  expectCleanFailure(privmap("view --scene " + t.scene.string() + " --paths " + t.sweep.string() +
                             " -o " + out.string()),
                     "--paths: needs --roadmap");
  EXPECT_FALSE(fs::exists(out));
  // An output folder that holds something else.
  t.dir.write("taken/notes.txt", "mine\n");
  expectCleanFailure(privmap("view " + t.inputs() + " -o " + (t.dir / "taken").string()),
                     "exists and is not a privmap output folder");
  EXPECT_EQ(readAll(t.dir / "taken/notes.txt"), "mine\n");

  const fs::path glb = t.dir / "x.glb";
  expectCleanFailure(
      privmap("export " + t.inputs() + " --path 3:-7 --format glb -o " + glb.string()),
      "no such path");
  expectCleanFailure(
      privmap("export --roadmap " + t.roadmap.string() + " --format glb -o " + glb.string()),
      "--scene: needed by --format glb");
  EXPECT_FALSE(fs::exists(glb));
}

}  // namespace
}  // namespace privmap::test
