// `privmap roadmap` / `privmap export` as functions: files, summary, refusals, progress.

#include "privmap/cli/roadmap_command.hpp"

#include <gtest/gtest.h>
#include <tbb/parallel_for.h>

#include <fstream>
#include <sstream>

#include "../test_support.hpp"
#include "privmap/cli/export_command.hpp"
#include "privmap/cli/progress_bar.hpp"
#include "privmap/scenes/loaded_scene.hpp"

namespace privmap::batch {
namespace {

std::string readAll(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

/// The tiny scene without its human (the shipped mesh is not needed).
std::filesystem::path tinyScene(const test::TempDir& dir, const std::string& block_x = "0.0") {
  return dir.write(
      "tiny.yaml",
      "robot: " + (test::testData() / "two_link.yaml").string() +
          "\ngroups: [arm, mobile]\nworkspace: {x: [-2, 2], y: [-2, 2]}\n"
          "obstacles:\n"
          "  - {name: block, type: box, size: [0.2, 0.2, 0.2], pose: {xyz: [" +
          block_x +
          ", 0.8, 0.5]}}\n"
          "  - {name: ball, type: sphere, radius: 0.1, pose: {xyz: [-0.8, 0.0, 0.5]}}\n");
}

RoadmapCommandOptions options(const test::TempDir& dir, const std::string& out = "r.roadmap") {
  RoadmapCommandOptions o;
  o.scene = tinyScene(dir);
  o.group = "mobile";
  o.output = dir / out;
  o.vertices = 300;
  o.seed = 3;
  o.quiet = true;
  return o;
}

TEST(RoadmapCommand, WritesAFileAndPrintsOneSummaryLine) {
  test::TempDir dir;
  std::ostringstream out;
  const RoadmapSummary s = buildRoadmapCommand(options(dir), out);
  EXPECT_EQ(s.vertices, 300u);
  EXPECT_GT(s.edges, 300u);
  EXPECT_EQ(s.components, 1u);
  EXPECT_EQ(s.largest_component, 300u);
  EXPECT_NEAR(s.mean_degree, 2.0 * static_cast<double>(s.edges) / 300.0, 1e-12);
  const std::string line = out.str();
  EXPECT_EQ(std::count(line.begin(), line.end(), '\n'), 1) << line;
  for (const char* f :
       {"roadmap mobile: 300 vertices", " edges, 1 component (largest 300 = 100.0%)", "mean degree",
        "(parallel, ", "-> "})
    EXPECT_NE(line.find(f), std::string::npos) << f << " not in " << line;
  const auto r = roadmap::loadRoadmap(dir / "r.roadmap");
  EXPECT_EQ(r.graph.vertexCount(), 300u);
  EXPECT_EQ(r.info.group, "mobile");
  EXPECT_EQ(r.info.joints, (std::vector<std::string>{"base_x", "base_y", "base_yaw"}));
  EXPECT_EQ(std::filesystem::file_size(dir / "r.roadmap"), s.file_bytes);
}

TEST(RoadmapCommand, SameSeedSameBytesForOneAndTwoThreads) {
  test::TempDir dir;
  std::ostringstream out;
  auto one = options(dir, "one.roadmap");
  one.threads = 1;
  auto two = options(dir, "two.roadmap");
  two.threads = 2;
  buildRoadmapCommand(one, out);
  buildRoadmapCommand(two, out);
  EXPECT_EQ(readAll(dir / "one.roadmap"), readAll(dir / "two.roadmap"));
}

TEST(RoadmapCommand, BadInputLeavesNoFile) {
  test::TempDir dir;
  std::ostringstream out;
  auto o = options(dir);
  o.vertices = 1;
  test::expectInputError([&] { buildRoadmapCommand(o, out); }, {"--vertices", "at least 2"});
  o = options(dir);
  o.group = "legs";
  test::expectInputError([&] { buildRoadmapCommand(o, out); }, {"tiny.yaml", "legs"});
  o = options(dir);
  o.builder = "rrt";
  test::expectInputError([&] { buildRoadmapCommand(o, out); }, {"--builder", "rrt"});
  EXPECT_FALSE(std::filesystem::exists(dir / "r.roadmap"));
  EXPECT_TRUE(out.str().empty());
}

TEST(RoadmapCommand, OmplBuilderWritesTheSameKindOfFile) {
  test::TempDir dir;
  std::ostringstream out;
  auto o = options(dir);
  o.builder = "ompl";
  o.vertices = 150;
  const auto s = buildRoadmapCommand(o, out);
  EXPECT_NE(out.str().find("(ompl, 1 thread)"), std::string::npos) << out.str();
  const auto r = roadmap::loadRoadmap(dir / "r.roadmap");
  EXPECT_EQ(r.info.builder, roadmap::BuilderKind::Ompl);
  EXPECT_EQ(r.graph.vertexCount(), 150u);
  EXPECT_EQ(r.graph.edgeCount(), s.edges);
}

TEST(RoadmapIo, LaterStagesRefuseARoadmapOfAnotherSceneOrGroup) {
  test::TempDir dir;
  std::ostringstream out;
  buildRoadmapCommand(options(dir), out);
  const scenes::LoadedScene same = scenes::LoadedScene::load(tinyScene(dir));
  EXPECT_NO_THROW(scenes::loadRoadmapFor(dir / "r.roadmap", same, "mobile"));
  test::expectInputError([&] { scenes::loadRoadmapFor(dir / "r.roadmap", same, "arm"); },
                         {"r.roadmap", "tiny.yaml", "group", "'mobile'", "'arm'"});
  const scenes::LoadedScene moved =
      scenes::LoadedScene::load(tinyScene(dir, "0.3"));  // the block moved
  test::expectInputError([&] { scenes::loadRoadmapFor(dir / "r.roadmap", moved, "mobile"); },
                         {"r.roadmap", "tiny.yaml", "scene hash", "rebuild"});
}

TEST(RoadmapIo, MissingCorruptAndTruncatedFilesAreRefused) {
  test::TempDir dir;
  std::ostringstream out;
  buildRoadmapCommand(options(dir), out);
  const std::string good = readAll(dir / "r.roadmap");
  test::expectInputError([&] { roadmap::loadRoadmap(dir / "absent.roadmap"); },
                         {"absent.roadmap", "cannot open"});
  dir.write("short.roadmap", good.substr(0, good.size() / 2));
  test::expectInputError([&] { roadmap::loadRoadmap(dir / "short.roadmap"); },
                         {"short.roadmap", "truncated"});
  std::string flipped = good;
  flipped[good.size() / 2] = static_cast<char>(flipped[good.size() / 2] ^ 0x10);
  { std::ofstream(dir / "bad.roadmap", std::ios::binary) << flipped; }
  test::expectInputError([&] { roadmap::loadRoadmap(dir / "bad.roadmap"); },
                         {"bad.roadmap", "checksum", "corrupt"});
  dir.write("scene.roadmap", readAll(tinyScene(dir)));
  test::expectInputError([&] { roadmap::loadRoadmap(dir / "scene.roadmap"); },
                         {"scene.roadmap", "not a privmap roadmap"});
}

TEST(Export, GraphmlAndJsonCarryEveryVertexAndEdge) {
  test::TempDir dir;
  std::ostringstream out;
  auto o = options(dir);
  o.vertices = 40;
  buildRoadmapCommand(o, out);
  const auto r = roadmap::loadRoadmap(dir / "r.roadmap");

  exportCommand({dir / "r.roadmap", "json", dir / "r.json", {}});
  const auto j = nlohmann::json::parse(readAll(dir / "r.json"));
  EXPECT_EQ(j["format"], "privmap-roadmap");
  EXPECT_EQ(j["group"], "mobile");
  ASSERT_EQ(j["vertices"].size(), 40u);
  ASSERT_EQ(j["edges"].size(), r.graph.edgeCount());
  for (std::size_t e = 0; e < r.graph.edgeCount(); ++e) {
    EXPECT_EQ(j["edges"][e][0].get<std::uint32_t>(), r.graph.source(e));
    EXPECT_EQ(j["edges"][e][1].get<std::uint32_t>(), r.graph.target(e));
    EXPECT_EQ(j["edges"][e][2].get<double>(), r.graph.length(e));  // exact round trip
  }
  EXPECT_EQ(j["vertices"][7][1].get<double>(), r.graph.state(7)[1]);

  exportCommand({dir / "r.roadmap", "graphml", dir / "r.graphml", {}});
  const std::string g = readAll(dir / "r.graphml");
  EXPECT_NE(g.find("attr.name=\"coords\" attr.type=\"string\""), std::string::npos);
  EXPECT_NE(g.find("attr.name=\"weight\" attr.type=\"double\""), std::string::npos);
  EXPECT_NE(g.find("edgedefault=\"undirected\""), std::string::npos);
  std::size_t nodes = 0, edges = 0;
  for (std::size_t p = g.find("<node "); p != std::string::npos; p = g.find("<node ", p + 1))
    ++nodes;
  for (std::size_t p = g.find("<edge "); p != std::string::npos; p = g.find("<edge ", p + 1))
    ++edges;
  EXPECT_EQ(nodes, 40u);
  EXPECT_EQ(edges, r.graph.edgeCount());

  test::expectInputError(
      [&] {
        exportCommand({dir / "r.roadmap", "dot", dir / "r.dot", {}});
      },
      {"--format", "dot"});
  EXPECT_FALSE(std::filesystem::exists(dir / "r.dot"));
}

TEST(Progress, PlainLinesEveryTenthAndThreadSafeTicks) {
  std::ostringstream log;
  {
    ProgressBar bar("labelling", 1000, ProgressBar::Options{false, &log, false});
    tbb::parallel_for(0, 1000, [&](int) { bar.tick(); });
    EXPECT_EQ(bar.done(), 1000u);
  }
  const std::string text = log.str();
  const auto lines = std::count(text.begin(), text.end(), '\n');
  EXPECT_GE(lines, 2);
  EXPECT_LE(lines, 11);
  EXPECT_NE(text.find("labelling: 1000/1000 done in"), std::string::npos) << text;
  EXPECT_EQ(text.find('\r'), std::string::npos);

  std::ostringstream tty;
  {
    ProgressBar bar("sampling", 10, ProgressBar::Options{false, &tty, true});
    bar.tick(5);
  }
  EXPECT_NE(tty.str().find('\r'), std::string::npos);
  EXPECT_NE(tty.str().find("ETA"), std::string::npos);

  std::ostringstream silent;
  {
    ProgressBar bar("quiet", 10, ProgressBar::Options{true, &silent, false});
    bar.tick(10);
  }
  EXPECT_TRUE(silent.str().empty());
}

}  // namespace
}  // namespace privmap::batch
