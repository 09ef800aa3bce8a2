// Edge labels: a hand-computed edge, agreement with `inspect visibility` at the midpoints,
// determinism across threads, the label file and its refusals, `privmap label` and export.

#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>

#include "../test_support.hpp"
#include "labelled_tiny.hpp"
#include "privmap/cli/export_command.hpp"
#include "privmap/cli/inspect_visibility.hpp"
#include "privmap/cli/label_command.hpp"
#include "privmap/cli/roadmap_command.hpp"
#include "privmap/labels/edge_labeller.hpp"
#include "privmap/labels/label_file.hpp"
#include "privmap/roadmap/roadmap_builder.hpp"
#include "privmap/roadmap/state_space.hpp"
#include "privmap/scenes/loaded_scene.hpp"
#include "privmap/scenes/occluders.hpp"
#include "privmap/scenes/scene_hash.hpp"

namespace privmap::batch {
namespace {

using nlohmann::json;

kernels::VisibilitySettings analytic() {
  kernels::VisibilitySettings s;
  s.model = kernels::VisibilityModel::Analytic;
  return s;
}

/// The two-link robot alone with one free privacy region 1.5 m in front of its camera's start
/// line: the "mobile" group slides the base along y, the tool camera (at base + (1, 0, 0.5))
/// looks along +x at the region centred at (2.5, 0, 0.5).
std::filesystem::path regionScene(const test::TempDir& dir, const std::string& region_x = "2.5") {
  return dir.write("region.yaml", "robot: " + (test::testData() / "two_link.yaml").string() +
                                      "\ngroups: [mobile]\nworkspace: {x: [-2, 2], y: [-2, 2]}\n"
                                      "privacy_regions:\n  - {name: spot, center: [" +
                                      region_x + ", 0.0, 0.5], radius: 0.4}\n");
}

/// A roadmap of two vertices and one edge, built by hand for `group` of the scene.
roadmap::Roadmap twoVertexRoadmap(const scenes::LoadedScene& scene, const std::string& group,
                                  std::vector<double> a, std::vector<double> b) {
  const auto checker = scene.checker(group);
  const auto space = roadmap::GroupStateSpace::fromGroup(*scene.scene.robot, checker.group());
  roadmap::RoadmapInfo info;
  info.group = group;
  info.joints = space.names;
  info.lower = space.lower;
  info.upper = space.upper;
  info.scene_hash = scenes::validityHash(scene.scene, group);
  info.resolution = 0.05;
  const double length = roadmap::euclideanDistance(a, b);
  std::vector<double> states = a;
  states.insert(states.end(), b.begin(), b.end());
  auto graph = roadmap::RoadmapGraph::fromEdges(a.size(), std::move(states), {{0, 1, length}});
  return roadmap::parseRoadmap(roadmap::serializeRoadmap(info, graph), "hand.roadmap");
}

/// By hand: a sphere (centre c, radius r) at distance d meets the sector iff the angle between
/// the axis and c − apex is at most the half-angle plus asin(r / d) (here every tangent point is
/// well inside the 2 m range, so the range does not cut in).
bool sphereInCone(double y) {
  const double half = 21.0 * std::numbers::pi / 180.0;
  const double ahead = 1.5, r = 0.4;
  const double d = std::hypot(ahead, y);
  return std::atan2(std::abs(y), ahead) <= half + std::asin(r / d);
}

TEST(EdgeLabel, HandBuiltEdgeInFrontOfARegionGetsTheExactViolation) {
  test::TempDir dir;
  const scenes::LoadedScene scene = scenes::LoadedScene::load(regionScene(dir));
  const auto r = twoVertexRoadmap(scene, "mobile", {0.0, -2.0, 0.0}, {0.0, 2.0, 0.0});
  ASSERT_EQ(r.graph.edgeCount(), 1u);
  ASSERT_DOUBLE_EQ(r.graph.length(0), 4.0);

  // 80 segments of 5 cm; midpoints at y = -1.975, …, 1.975. The cone reaches the sphere for
  // |y| ≤ 1.0008, so the 40 midpoints with |y| ≤ 0.975 violate: V = 40 · 0.05 = 2.0.
  std::uint32_t by_hand = 0;
  for (int i = 0; i < 80; ++i) by_hand += sphereInCone(-2.0 + 0.05 * (i + 0.5));
  ASSERT_EQ(by_hand, 40u);

  const auto checker = scene.checker("mobile");
  const auto exact = scenes::visibilityKernel(scene.scene, scene.device, analytic());
  const EdgeLabels labels = labelRoadmap(r.graph, EdgeLabeller(checker, exact, 0.05), 1, {});
  ASSERT_EQ(labels.edgeCount(), 1u);
  EXPECT_EQ(labels.segments[0], 80u);
  EXPECT_EQ(labels.violating[0], by_hand);
  const MotionMeasures m = labels.measuresOf(0, r.graph.length(0), 0);
  EXPECT_DOUBLE_EQ(m.violation, 2.0);
  EXPECT_EQ(m.exposure, 0.0);  // the analytic model has no exposure
  ASSERT_EQ(labels.regionsSeen(0).size(), 1u);
  EXPECT_EQ(labels.regionsSeen(0)[0], (RegionSeen{0, 40}));

  // The ray bundle may miss the two grazing midpoints, never sees more, and has exposure.
  const auto rays = scenes::visibilityKernel(scene.scene, scene.device, {});
  const EdgeLabels traced = labelRoadmap(r.graph, EdgeLabeller(checker, rays, 0.05), 1, {});
  EXPECT_LE(traced.violating[0], 40u);
  EXPECT_GE(traced.violating[0], 38u);
  const MotionMeasures t = traced.measuresOf(0, r.graph.length(0), kernels::kDefaultRayCount);
  EXPECT_GT(t.exposure, 0.0);
  EXPECT_LT(t.exposure, t.violation);  // exposure per segment is a fraction of the image

  // Moving the region 3 m further away puts it out of range: nothing is seen.
  test::TempDir far_dir;
  const scenes::LoadedScene far = scenes::LoadedScene::load(regionScene(far_dir, "5.5"));
  const auto far_kernel = scenes::visibilityKernel(far.scene, far.device, analytic());
  const auto far_checker = far.checker("mobile");
  const EdgeLabels none = labelRoadmap(r.graph, EdgeLabeller(far_checker, far_kernel, 0.05), 1, {});
  EXPECT_EQ(none.violating[0], 0u);
  EXPECT_TRUE(none.regionsSeen(0).empty());
}

/// A small roadmap of the tiny scene's arm (alice and the desk both come into view).
roadmap::BuildResult tinyArmRoadmap(const scenes::LoadedScene& scene, std::size_t vertices) {
  roadmap::RoadmapSettings s;
  s.vertices = vertices;
  s.seed = 5;
  s.threads = 2;
  return roadmap::buildRoadmap(scene.checker("arm"), s, scenes::validityHash(scene.scene, "arm"));
}

void putNumber(std::string& out, double v) {
  char text[32];
  const auto r = std::to_chars(text, text + sizeof text, v);
  out.append(text, r.ptr);
}

class LabelsVersusInspect : public ::testing::TestWithParam<bool> {};

TEST_P(LabelsVersusInspect, SampledEdgesEqualARecomputationAtTheMidpoints) {
  const bool use_rays = GetParam();
  const auto file = test::testData() / "tiny_scene.yaml";
  const scenes::LoadedScene scene = scenes::LoadedScene::load(file);
  const auto built = tinyArmRoadmap(scene, 60);
  const auto& g = built.graph;
  const auto checker = scene.checker("arm");
  const kernels::VisibilitySettings settings =
      use_rays ? kernels::VisibilitySettings{} : analytic();
  const auto kernel = scenes::visibilityKernel(scene.scene, scene.device, settings);
  const EdgeLabels labels = labelRoadmap(g, EdgeLabeller(checker, kernel, 0.05), 2, {});

  // Every 7th edge: its midpoints as a configuration file for `inspect visibility`.
  std::vector<std::size_t> sample;
  std::string csv = "shoulder,elbow\n";
  std::vector<double> q(2);
  for (std::size_t e = 0; e < g.edgeCount(); e += 7) {
    sample.push_back(e);
    const std::uint32_t n = labels.segments[e];
    for (std::uint32_t i = 0; i < n; ++i) {
      roadmap::interpolate(g.state(g.source(e)), g.state(g.target(e)),
                           (static_cast<double>(i) + 0.5) / static_cast<double>(n), q);
      putNumber(csv, q[0]);
      csv += ',';
      putNumber(csv, q[1]);
      csv += '\n';
    }
  }
  test::TempDir dir;
  dir.write("midpoints.csv", csv);
  std::ostringstream out;
  inspectVisibility(file, "arm", dir / "midpoints.csv", settings, out);
  std::istringstream lines(out.str());

  std::size_t violating_total = 0;
  for (const std::size_t e : sample) {
    std::uint32_t violating = 0;
    std::uint64_t exposed = 0;
    std::vector<std::uint32_t> per_region(scene.scene.regions.size(), 0);
    for (std::uint32_t i = 0; i < labels.segments[e]; ++i) {
      std::string text;
      ASSERT_TRUE(std::getline(lines, text));
      const json line = json::parse(text);
      violating += !line["seen"].empty();
      for (const auto& s : line["seen"]) ++per_region[s.get<std::size_t>()];
      if (use_rays)
        exposed += static_cast<std::uint64_t>(
            std::llround(line["exposure"].get<double>() * kernels::kDefaultRayCount));
    }
    EXPECT_EQ(labels.violating[e], violating) << "edge " << e;
    if (use_rays) {
      EXPECT_EQ(labels.exposed_rays[e], exposed) << "edge " << e;
    }
    std::vector<RegionSeen> expected;
    for (std::uint32_t r = 0; r < per_region.size(); ++r)
      if (per_region[r]) expected.push_back({r, per_region[r]});
    const auto seen = labels.regionsSeen(e);
    EXPECT_EQ(std::vector<RegionSeen>(seen.begin(), seen.end()), expected) << "edge " << e;
    violating_total += violating;
  }
  EXPECT_GT(violating_total, 0u) << "the sample should see someone";
}

INSTANTIATE_TEST_SUITE_P(Models, LabelsVersusInspect, ::testing::Values(false, true),
                         [](const auto& info) { return info.param ? "Rays" : "Analytic"; });

TEST(LabelRoadmap, SameBytesForOneAndTwoThreads) {
  const scenes::LoadedScene scene = scenes::LoadedScene::load(test::testData() / "tiny_scene.yaml");
  const auto built = tinyArmRoadmap(scene, 150);
  const auto checker = scene.checker("arm");
  const auto kernel = scenes::visibilityKernel(scene.scene, scene.device, {});
  const EdgeLabeller labeller(checker, kernel, 0.05);
  LabelStats one_stats, two_stats;
  const EdgeLabels one = labelRoadmap(built.graph, labeller, 1, {}, &one_stats);
  const EdgeLabels two = labelRoadmap(built.graph, labeller, 2, {}, &two_stats);
  EXPECT_EQ(one, two);
  LabelInfo info;
  info.resolution = 0.05;
  EXPECT_EQ(serializeLabels(info, one), serializeLabels(info, two));
  EXPECT_EQ(one_stats.threads, 1u);
  EXPECT_EQ(two_stats.threads, 2u);
  EXPECT_EQ(one_stats.rays_traced, two_stats.rays_traced);
  EXPECT_GT(one_stats.violating_length, 0.0);
  EXPECT_LT(one_stats.violating_length, one_stats.total_length);
}

TEST(LabelFile, RoundTripsAndRefusesEveryCorruption) {
  const scenes::LoadedScene scene = scenes::LoadedScene::load(test::testData() / "tiny_scene.yaml");
  const auto built = tinyArmRoadmap(scene, 40);
  const auto checker = scene.checker("arm");
  const auto kernel = scenes::visibilityKernel(scene.scene, scene.device, {});
  LabelInfo info;
  info.roadmap_checksum = ContentHash{1, 2};
  info.visibility_hash = scenes::visibilityHash(scene.scene, kernel.settings());
  info.visibility = kernel.settings();
  info.resolution = 0.05;
  info.regions = {"alice", "desk"};
  const EdgeLabels labels = labelRoadmap(built.graph, EdgeLabeller(checker, kernel, 0.05), 2, {});
  const std::string bytes = serializeLabels(info, labels);
  EXPECT_EQ(bytes.size() % 8, 0u);

  const LabelFile back = parseLabels(bytes, "t.labels");
  EXPECT_EQ(back.labels, labels);
  EXPECT_EQ(back.info.regions, info.regions);
  EXPECT_EQ(back.info.visibility_hash, info.visibility_hash);
  EXPECT_EQ(back.info.roadmap_checksum, info.roadmap_checksum);
  EXPECT_EQ(back.info.resolution, 0.05);
  EXPECT_EQ(back.info.visibility.rays, kernels::kDefaultRayCount);
  EXPECT_TRUE(back.info.visibility.occlusion);
  EXPECT_EQ(back.checksum, hashBytes(std::string_view(bytes).substr(0, bytes.size() - 16)));

  for (std::size_t i = 0; i < bytes.size(); i += 1 + bytes.size() / 97) {
    std::string bad = bytes;
    bad[i] = static_cast<char>(bad[i] ^ 0x20);
    EXPECT_THROW(parseLabels(bad, "t.labels"), InputError) << "byte " << i;
  }
  test::expectInputError([&] { parseLabels(bytes.substr(0, bytes.size() - 8), "t.labels"); },
                         {"t.labels", "size", "truncated"});
  test::expectInputError([&] { parseLabels(bytes.substr(0, 50), "t.labels"); },
                         {"t.labels", "header", "truncated"});
  roadmap::RoadmapInfo rinfo = built.info;
  test::expectInputError(
      [&] { parseLabels(roadmap::serializeRoadmap(rinfo, built.graph), "r.roadmap"); },
      {"r.roadmap", "magic", "not a privmap label file"});
  // A crowd instance's labels carry their blocked edges (which see nobody).
  EdgeLabels masked = labels;
  masked.blocked.assign(labels.edgeCount(), 0);
  std::size_t blocked = 0;
  for (std::size_t e = 0; e < labels.edgeCount(); ++e)
    if (labels.violating[e] == 0 && labels.regionsSeen(e).empty() && e % 3 == 0) {
      masked.blocked[e] = 1;
      ++blocked;
    }
  ASSERT_GT(blocked, 0u);
  EXPECT_EQ(parseLabels(serializeLabels(info, masked), "m.labels").labels, masked);
  EdgeLabels bad_mask = labels;
  bad_mask.blocked.assign(labels.edgeCount(), 0);
  for (std::size_t e = 0; e < labels.edgeCount(); ++e)
    if (labels.violating[e] > 0) {
      bad_mask.blocked[e] = 1;
      break;
    }
  test::expectInputError([&] { parseLabels(serializeLabels(info, bad_mask), "m.labels"); },
                         {"blocked mask", "sees someone"});

  std::string future = bytes;
  future[8] = 9;
  test::expectInputError([&] { parseLabels(future, "t.labels"); }, {"version", "format 9"});
}

TEST(LabelCommand, WritesTheFileAndOneSummaryLine) {
  const test::LabelledTiny t;
  EXPECT_EQ(std::count(t.line.begin(), t.line.end(), '\n'), 1) << t.line;
  for (const char* f :
       {"labels: ", " edges, ", " segments, ", " M rays traced, ", "% of segments needed rays, ",
        "% of roadmap length violating, ", "(rays 1024, occlusion on, ", " bytes/edge -> "})
    EXPECT_NE(t.line.find(f), std::string::npos) << f << " not in " << t.line;

  const scenes::LoadedScene scene = scenes::LoadedScene::load(t.scene);
  const roadmap::Roadmap r = scenes::loadRoadmapFor(t.roadmap, scene, "arm");
  const LabelFile l = loadLabels(t.labels);
  requireLabelsForRoadmap(l, t.labels.string(), r, t.roadmap.string());
  requireLabelsForScene(l, t.labels.string(),
                        scenes::visibilityHash(scene.scene, l.info.visibility), t.scene.string());
  EXPECT_EQ(l.labels.edgeCount(), r.graph.edgeCount());
  EXPECT_EQ(t.summary.stats.edges, r.graph.edgeCount());
  EXPECT_EQ(l.info.regions, (std::vector<std::string>{"alice", "desk"}));
  EXPECT_EQ(t.summary.file_bytes, std::filesystem::file_size(t.labels));
  EXPECT_EQ(l.info.resolution, r.info.resolution);
}

TEST(LabelCommand, LabelsOfAnotherRoadmapOrSceneAreRefused) {
  const test::LabelledTiny t;
  const LabelFile l = loadLabels(t.labels);
  const scenes::LoadedScene scene = scenes::LoadedScene::load(t.scene);

  // Another roadmap of the same scene (another seed).
  RoadmapCommandOptions r;
  r.scene = t.scene;
  r.group = "arm";
  r.vertices = 50;
  r.seed = 99;
  r.quiet = true;
  r.output = t.dir / "other.roadmap";
  std::ostringstream ignored;
  buildRoadmapCommand(r, ignored);
  const roadmap::Roadmap other = roadmap::loadRoadmap(r.output);
  test::expectInputError(
      [&] { requireLabelsForRoadmap(l, t.labels.string(), other, r.output.string()); },
      {t.labels.string(), "roadmap checksum", r.output.string(), "privmap label"});

  // The same scene with alice's privacy region larger: what the camera sees changed.
  std::string text = test::readAll(t.scene);
  text += "  - {name: extra, center: [0.0, 1.5, 1.0], radius: 0.3}\n";
  const auto moved = t.dir.write("moved.yaml", text);
  const scenes::LoadedScene moved_scene = scenes::LoadedScene::load(moved);
  test::expectInputError(
      [&] {
        requireLabelsForScene(l, t.labels.string(),
                              scenes::visibilityHash(moved_scene.scene, l.info.visibility),
                              moved.string());
      },
      {t.labels.string(), "visibility hash", moved.string()});
  // Other visibility settings are another hash too.
  EXPECT_NE(scenes::visibilityHash(scene.scene, analytic()),
            scenes::visibilityHash(scene.scene, l.info.visibility));

  // `privmap label` itself refuses a roadmap of another scene and writes nothing.
  LabelCommandOptions o;
  o.scene = moved;
  o.roadmap = t.dir / "other.roadmap";
  o.output = t.dir / "never.labels";
  o.quiet = true;
  std::string shifted = test::readAll(t.scene);
  shifted.replace(shifted.find("[0.0, 0.8, 0.5]"), 15, "[0.0, 0.9, 0.5]");
  o.scene = t.dir.write("shifted.yaml", shifted);
  std::ostringstream out;
  test::expectInputError([&] { labelCommand(o, out); }, {"scene hash", "privmap roadmap"});
  EXPECT_FALSE(std::filesystem::exists(o.output));
  EXPECT_TRUE(out.str().empty());
}

TEST(Export, LabelsAddViolationExposureAndSeenLengthsPerEdge) {
  const test::LabelledTiny t;
  const roadmap::Roadmap r = roadmap::loadRoadmap(t.roadmap);
  const LabelFile l = loadLabels(t.labels);

  ExportOptions o{t.roadmap, "json", t.dir / "r.json", t.labels};
  exportCommand(o);
  const json j = json::parse(test::readAll(t.dir / "r.json"));
  EXPECT_EQ(j["labels"]["regions"], (std::vector<std::string>{"alice", "desk"}));
  EXPECT_EQ(j["labels"]["model"], "rays");
  ASSERT_EQ(j["edge_labels"].size(), r.graph.edgeCount());
  double violating = 0.0;
  for (std::size_t e = 0; e < r.graph.edgeCount(); ++e) {
    const json& el = j["edge_labels"][e];
    const MotionMeasures m = l.labels.measuresOf(e, r.graph.length(e), l.info.bundleRays());
    EXPECT_EQ(el["violation"].get<double>(), m.violation);
    EXPECT_EQ(el["exposure"].get<double>(), m.exposure);
    EXPECT_EQ(el["segments"].get<std::uint32_t>(), l.labels.segments[e]);
    EXPECT_EQ(el["seen"].size(), l.labels.regionsSeen(e).size());
    for (const auto& [name, length] : el["seen"].items())
      EXPECT_LE(length.get<double>(), m.violation);
    violating += m.violation;
  }
  EXPECT_GT(violating, 0.0);

  o.format = "graphml";
  o.output = t.dir / "r.graphml";
  exportCommand(o);
  const std::string g = test::readAll(o.output);
  for (const char* f : {"attr.name=\"violation\"", "attr.name=\"exposure\"",
                        "attr.name=\"seen:alice\"", "attr.name=\"seen:desk\""})
    EXPECT_NE(g.find(f), std::string::npos) << f;

  // Labels of another roadmap are refused, and nothing is written.
  ExportOptions bad{t.roadmap, "json", t.dir / "bad.json", t.dir / "arm.roadmap"};
  test::expectInputError([&] { exportCommand(bad); }, {"magic", "not a privmap label file"});
  EXPECT_FALSE(std::filesystem::exists(bad.output));
}

}  // namespace
}  // namespace privmap::batch
