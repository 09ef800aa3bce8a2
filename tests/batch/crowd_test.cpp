// Crowd instances on a roadmap built without the crowd: the mask, the culled labels against
// full labelling and against the same people written as a fixed scene, occlusion against the
// occlusion-free model, and a small crowd study's folder.

#include "privmap/scenes/crowd.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>

#include "../test_support.hpp"
#include "labelled_tiny.hpp"
#include "privmap/crowds/crowd_study.hpp"
#include "privmap/experiment/crowd_study_folder.hpp"
#include "privmap/labels/edge_labeller.hpp"
#include "privmap/labels/label_file.hpp"
#include "privmap/roadmap/motion_validation.hpp"
#include "privmap/roadmap/roadmap_builder.hpp"
#include "privmap/roadmap/state_space.hpp"
#include "privmap/scenes/data_dir.hpp"
#include "privmap/scenes/occluders.hpp"
#include "privmap/scenes/scene_hash.hpp"

namespace privmap::batch {
namespace {

namespace fs = std::filesystem;

scenes::LoadedScene withCrowd(const scenes::LoadedScene& environment,
                              const scenes::CrowdSpec& spec) {
  return scenes::LoadedScene::fromScene(sceneWithCrowd(environment.scene, spec),
                                        environment.device);
}

scenes::CrowdSpec crowdIn(double x_min, double x_max, double y_min, double y_max, std::size_t count,
                          std::uint64_t seed = 1) {
  scenes::CrowdSpec c;
  c.region = {x_min, x_max, y_min, y_max};
  c.count = count;
  c.seed = seed;
  c.min_spacing = 0.6;
  c.mesh = scenes::shippedHumanMesh();
  return c;
}

roadmap::Roadmap asRoadmap(const roadmap::BuildResult& built) {
  return roadmap::parseRoadmap(roadmap::serializeRoadmap(built.info, built.graph), "r");
}

TEST(CrowdMask, AnEdgeThroughANewPersonIsMaskedAndAnEdgeClearOfEveryoneIsNot) {
  // The two-link robot's base slides along y at x = -1.5 (through the person) and at x = 1.5
  // (its arm reaches to x = 2.5, the person stands at x = -1.5: clear).
  test::TempDir dir;
  const auto file =
      dir.write("empty.yaml", "robot: " + (test::testData() / "two_link.yaml").string() +
                                  "\ngroups: [mobile]\nworkspace: {x: [-2, 2], y: [-2, 2]}\n");
  const scenes::LoadedScene environment = scenes::LoadedScene::load(file);
  const auto checker = environment.checker("mobile");
  std::vector<double> states{
      -1.5, -1.5, 0,   -1.5, 1.5,  0,   1.5, -1.5,
      0,    1.5,  1.5, 0,    -1.5, 0.0, 0.0};  // vertex 4 where the person will stand
  const auto graph = roadmap::RoadmapGraph::fromEdges(
      3, states,
      {{0, 1, 3.0},
       {2, 3, 3.0},
       {2, 4,
        roadmap::euclideanDistance(std::vector<double>{1.5, -1.5, 0},
                                   std::vector<double>{-1.5, 0, 0})}});
  const EdgeEnvelopes envelopes = edgeEnvelopes(graph, checker, 0.05, 0.05, 2);
  EXPECT_TRUE(envelopes.edge_robot[0].contains(Eigen::Vector3d(-1.5, 0.0, 0.4)));

  const scenes::LoadedScene crowd = withCrowd(environment, crowdIn(-1.51, -1.49, -0.01, 0.01, 1));
  ASSERT_EQ(crowd.scene.humans.size(), 1u);
  const auto crowd_checker = crowd.checker("mobile");
  const CrowdMask mask = maskCrowd(graph, envelopes, crowd_checker, crowd.scene.humans, 0.05, 2);
  EXPECT_EQ(mask.edge_blocked[0], 1) << "the edge through the person";
  EXPECT_EQ(mask.edge_blocked[1], 0) << "the edge clear of everyone";
  EXPECT_EQ(mask.vertex_blocked[4], 1) << "the robot at the person's place";
  EXPECT_EQ(mask.edge_blocked[2], 1) << "an edge to a blocked vertex";
  EXPECT_EQ(mask.vertex_blocked[0], 0);
  EXPECT_EQ(mask.blocked_edges, 2u);
  EXPECT_LE(mask.checked_edges, 2u);  // the clear edge's box misses the person: not checked
}

/// The work floor with a small base_head roadmap and a crowd of `count` people in its middle.
struct WorkfloorCrowd {
  scenes::LoadedScene environment =
      scenes::LoadedScene::load(scenes::dataDirectory() / "workfloor.yaml");
  roadmap::ConfigurationChecker checker = environment.checker("base_head");
  roadmap::Roadmap roadmap;
  EdgeEnvelopes envelopes;

  explicit WorkfloorCrowd(std::size_t vertices = 120) {
    roadmap::RoadmapSettings s;
    s.vertices = vertices;
    s.seed = 3;
    roadmap = asRoadmap(
        roadmap::buildRoadmap(checker, s, scenes::validityHash(environment.scene, "base_head")));
    envelopes = edgeEnvelopes(roadmap.graph, checker, 0.05, 0.05, 2);
  }
};

TEST(CrowdScene, AGeneratedNameThatTakesARegionOfTheSceneIsRefused) {
  test::TempDir dir;
  const auto file =
      dir.write("env.yaml", "robot: " + (test::testData() / "two_link.yaml").string() +
                                "\ngroups: [mobile]\nworkspace: {x: [-2, 2], y: [-2, 2]}\n"
                                "privacy_regions:\n  - {name: crowd_1, center: [0, 0, 1]}\n");
  const scenes::Scene environment = scenes::loadScene(file);
  EXPECT_EQ(sceneWithCrowd(environment, crowdIn(-2, 2, -2, 2, 1)).regions.size(), 2u);
  test::expectInputError([&] { sceneWithCrowd(environment, crowdIn(-2, 2, -2, 2, 2)); },
                         {"env.yaml: crowd: the generated person 'crowd_1' takes the name of a "
                          "privacy region"});
}

TEST(CrowdMask, EqualsCheckingEveryVertexAndEdgeAmongTheCrowd) {
  const WorkfloorCrowd w;
  const scenes::LoadedScene crowd = withCrowd(w.environment, crowdIn(-3.0, 3.0, -2.0, 2.0, 10));
  const auto checker = crowd.checker("base_head");
  const auto& g = w.roadmap.graph;
  const CrowdMask mask = maskCrowd(g, w.envelopes, checker, crowd.scene.humans, 0.05, 2);
  roadmap::MotionWorkspace ws(checker);
  std::size_t blocked = 0;
  for (std::size_t v = 0; v < g.vertexCount(); ++v)
    ASSERT_EQ(mask.vertex_blocked[v], !checker.isValid(g.state(v), ws.checker)) << "vertex " << v;
  for (std::size_t e = 0; e < g.edgeCount(); ++e) {
    const auto a = g.state(g.source(e)), b = g.state(g.target(e));
    const bool expected = !checker.isValid(a, ws.checker) || !checker.isValid(b, ws.checker) ||
                          !roadmap::motionValid(checker, ws, a, b, 0.05);
    ASSERT_EQ(mask.edge_blocked[e], expected) << "edge " << e;
    blocked += expected;
  }
  EXPECT_GT(blocked, 0u);
  EXPECT_LT(blocked, g.edgeCount());
  EXPECT_LT(mask.checked_edges, g.edgeCount());  // the boxes spared some motion checks
}

EdgeLabels labels(const scenes::LoadedScene& scene, const roadmap::RoadmapGraph& g, bool occlusion,
                  std::span<const std::uint8_t> active = {}) {
  kernels::VisibilitySettings v;
  v.occlusion = occlusion;
  const auto kernel = scenes::visibilityKernel(scene.scene, scene.device, v);
  const auto checker = scene.checker("base_head");
  return labelRoadmap(g, EdgeLabeller(checker, kernel, 0.05), 2, {}, nullptr, active);
}

void expectEqualOnOpenEdges(const EdgeLabels& a, const EdgeLabels& b, const CrowdMask& mask) {
  std::size_t compared = 0, seen = 0;
  for (std::size_t e = 0; e < a.edgeCount(); ++e) {
    if (mask.edge_blocked[e]) continue;
    ++compared;
    seen += a.violating[e] > 0;
    ASSERT_EQ(a.segments[e], b.segments[e]) << "edge " << e;
    ASSERT_EQ(a.violating[e], b.violating[e]) << "edge " << e;
    ASSERT_EQ(a.exposed_rays[e], b.exposed_rays[e]) << "edge " << e;
    const auto ra = a.regionsSeen(e), rb = b.regionsSeen(e);
    ASSERT_EQ(std::vector<RegionSeen>(ra.begin(), ra.end()),
              std::vector<RegionSeen>(rb.begin(), rb.end()))
        << "edge " << e;
  }
  EXPECT_GT(compared, 0u);
  EXPECT_GT(seen, 0u) << "the crowd should be seen from some edge";
}

/// A crowd's two camera models on its checker: occlusion-aware and occlusion-free labellers.
struct BothModels {
  roadmap::ConfigurationChecker checker;
  kernels::VisibilityKernel with, without;
  EdgeLabeller on, off;

  explicit BothModels(const scenes::LoadedScene& crowd)
      : checker(crowd.checker("base_head")),
        with(scenes::visibilityKernel(crowd.scene, crowd.device, settings(true))),
        without(scenes::visibilityKernel(crowd.scene, crowd.device, settings(false))),
        on(checker, with, 0.05),
        off(checker, without, 0.05) {}
  static kernels::VisibilitySettings settings(bool occlusion) {
    kernels::VisibilitySettings v;
    v.occlusion = occlusion;
    return v;
  }
};

TEST(CrowdLabels, CulledLabelsEqualFullLabellingAndTheSamePeopleAsAFixedScene) {
  const WorkfloorCrowd w;
  const scenes::LoadedScene crowd = withCrowd(w.environment, crowdIn(-2.0, 2.0, -1.5, 1.5, 6));
  const auto crowd_checker = crowd.checker("base_head");
  const auto& g = w.roadmap.graph;
  const CrowdMask mask = maskCrowd(g, w.envelopes, crowd_checker, crowd.scene.humans, 0.05, 2);
  const auto active = edgesInReach(w.envelopes, mask, crowd.scene);
  EXPECT_LT(std::count(active.begin(), active.end(), 1), static_cast<long>(g.edgeCount()));

  // The cull is exact: with occlusion on and off, the instance's labels (culled edges, cached
  // midpoint poses, occlusion only where the occlusion-free model sees someone) equal
  // labelling every edge with FK.
  const BothModels models(crowd);
  const CrowdLabels culled = labelCrowd(g, w.envelopes, active, models.on, models.off, 2);
  expectEqualOnOpenEdges(culled.with_occlusion, labels(crowd, g, true), mask);
  expectEqualOnOpenEdges(culled.without_occlusion, labels(crowd, g, false), mask);

  // The same people written into a scene file (occlusion off: only their regions matter).
  std::string text = test::readAll(scenes::dataDirectory() / "workfloor.yaml");
  text += "\nhumans:\n";
  for (const scenes::Human& h : crowd.scene.humans) {
    const Eigen::Vector3d p = h.pose.translation();
    const double yaw = std::atan2(h.pose.linear()(1, 0), h.pose.linear()(0, 0));
    char line[256];
    std::snprintf(line, sizeof line,
                  "  - {name: %s, pose: {xyz: [%.17g, %.17g, %.17g], yaw: %.17g}, height: %.17g}\n",
                  h.name.c_str(), p.x(), p.y(), p.z(), yaw, h.scale * scenes::kShippedHumanHeight);
    text += line;
  }
  // The shipped scene names its robot relative to the data folder.
  const std::string robot = "robot: robots/fetch.yaml";
  ASSERT_NE(text.find(robot), std::string::npos);
  text.replace(text.find(robot), robot.size(),
               "robot: " + (scenes::dataDirectory() / "robots/fetch.yaml").string());
  test::TempDir dir;
  const scenes::LoadedScene fixed = scenes::LoadedScene::load(dir.write("fixed.yaml", text));
  ASSERT_EQ(fixed.scene.regions.size(), crowd.scene.regions.size());
  expectEqualOnOpenEdges(labels(crowd, g, false, active), labels(fixed, g, false), mask);
}

TEST(CrowdLabels, OcclusionNeverSeesWhatTheOcclusionFreeModelDoesNot) {
  const WorkfloorCrowd w;
  // Twelve people close together: some hide others.
  const scenes::LoadedScene crowd = withCrowd(w.environment, crowdIn(-2.0, 2.0, -1.5, 1.5, 12));
  const BothModels models(crowd);
  const EdgeLabeller &l_on = models.on, &l_off = models.off;
  auto ws_on = l_on.makeWorkspace();
  auto ws_off = l_off.makeWorkspace();
  const auto& g = w.roadmap.graph;
  std::size_t hidden = 0, segments = 0;
  for (std::size_t e = 0; e < g.edgeCount(); ++e) {
    std::vector<std::vector<std::uint32_t>> seen_off;
    const auto a = g.state(g.source(e)), b = g.state(g.target(e));
    l_off.visitMidpoints(a, b, g.length(e), ws_off, [&](std::uint32_t, const SegmentSight& s) {
      seen_off.emplace_back(s.seen.begin(), s.seen.end());
    });
    l_on.visitMidpoints(a, b, g.length(e), ws_on, [&](std::uint32_t i, const SegmentSight& p) {
      ++segments;
      for (const std::uint32_t r : p.seen)
        ASSERT_TRUE(std::binary_search(seen_off[i].begin(), seen_off[i].end(), r))
            << "edge " << e << " segment " << i << " region " << r;
      hidden += p.seen.size() < seen_off[i].size();
    });
  }
  EXPECT_GT(hidden, 0u) << "some segment should have someone hidden behind someone, of "
                        << segments;
}

TEST(CrowdQueries, RelabellingEqualsDrawingAgainWithTheOtherModel) {
  const WorkfloorCrowd w;
  const scenes::LoadedScene crowd = withCrowd(w.environment, crowdIn(-3.0, 3.0, -2.0, 2.0, 8));
  const BothModels models(crowd);
  const EdgeLabeller &l_on = models.on, &l_off = models.off;
  QueryOptions q;
  q.count = 8;
  q.seed = 3;
  const auto& g = w.roadmap.graph;
  const auto expected = makeQueries(g, l_off, 0.05, q);
  const auto relabelled = relabelQueries(makeQueries(g, l_on, 0.05, q), g, l_off, q);
  ASSERT_EQ(relabelled.size(), expected.size());
  std::size_t connections = 0;
  for (std::size_t i = 0; i < expected.size(); ++i)
    for (const auto& [a, b] : {std::pair{&expected[i].start, &relabelled[i].start},
                               std::pair{&expected[i].goal, &relabelled[i].goal}}) {
      EXPECT_EQ(a->q, b->q);
      EXPECT_EQ(a->in_view, b->in_view);
      ASSERT_EQ(a->connections.size(), b->connections.size());
      for (std::size_t c = 0; c < a->connections.size(); ++c) {
        const QueryConnection &x = a->connections[c], &y = b->connections[c];
        EXPECT_EQ(x.vertex, y.vertex);
        EXPECT_EQ(x.segments, y.segments);
        EXPECT_EQ(x.measures.violation, y.measures.violation);
        EXPECT_EQ(x.measures.exposure, y.measures.exposure);
        EXPECT_EQ(x.regions_seen, y.regions_seen);
        ++connections;
      }
    }
  EXPECT_GT(connections, 0u);
}

TEST(CrowdStudy, WritesRunsInstancesAndSummaryWithCrowdColumns) {
  const WorkfloorCrowd w(100);
  CrowdStudySettings s;
  s.spec = crowdIn(-3.0, 3.0, -2.0, 2.0, 0);
  s.sizes = {1, 4};
  s.seeds = {1, 2};
  s.instance.weights = {1, 10};
  s.instance.queries = 3;
  s.instance.threads = 2;
  test::TempDir dir;
  std::vector<std::string> lines;
  Hasher environment_file;
  environment_file.fileBytes(w.environment.scene.file);
  const CrowdStudySummary summary = writeCrowdStudy(
      w.environment, environment_file.digest(), "base_head", w.roadmap, s, dir / "study",
      {{"study", "test"}}, [&](const std::string& l) { lines.push_back(l); });
  EXPECT_EQ(summary.instances, 4u);
  EXPECT_EQ(lines.size(), 4u);
  EXPECT_EQ(summary.runs, 4u * 3u * 2u * 2u);

  std::istringstream runs(test::readAll(dir / "study/runs.csv"));
  std::string header;
  std::getline(runs, header);
  EXPECT_EQ(header.rfind("crowd_size,crowd_seed,query,weight,planner,solved,", 0), 0u) << header;
  std::size_t rows = 0, solved = 0;
  for (std::string line; std::getline(runs, line); ++rows) {
    const std::vector<std::string> f = test::splitCsvLine(line);
    ASSERT_EQ(f.size(), 14u) << line;
    if (f[5] != "1") continue;
    ++solved;
    EXPECT_GE(std::stod(f[10]), -1e-12) << "occlusion only hides: " << line;  // overestimate
  }
  EXPECT_EQ(rows, summary.runs);
  EXPECT_GT(solved, 0u);
  const auto summary_json = nlohmann::json::parse(test::readAll(dir / "study/summary.json"));
  EXPECT_EQ(summary_json["cells"].size(), 2u * 2u * 2u);
  const auto manifest = nlohmann::json::parse(test::readAll(dir / "study/manifest.json"));
  EXPECT_EQ(manifest["study"], "test");
  EXPECT_EQ(manifest["inputs_hash"].get<std::string>().size(), 32u);
  std::istringstream instances(test::readAll(dir / "study/instances.csv"));
  std::string instance_header, line;
  std::getline(instances, instance_header);
  std::size_t instance_rows = 0;
  for (; std::getline(instances, line); ++instance_rows) {
    // Each crowd's labels are stored with the edges its people block.
    const auto f = test::splitCsvLine(line);
    for (const char* model : {"occlusion", "no_occlusion"}) {
      const LabelFile l =
          loadLabels(dir / "study/labels" / (f[0] + "_" + f[1] + "_" + model + ".labels"));
      requireLabelsForRoadmap(l, "crowd labels", w.roadmap, "roadmap");
      EXPECT_EQ(
          static_cast<std::size_t>(std::count(l.labels.blocked.begin(), l.labels.blocked.end(), 1)),
          std::stoul(f[3]))
          << line;
      EXPECT_EQ(l.info.visibility.occlusion, std::string(model) == "occlusion");
      EXPECT_EQ(l.info.regions.size(), std::stoul(f[0]));
    }
  }
  EXPECT_EQ(instance_rows, 4u);
}

TEST(CrowdStudy, GrowingEachSeedsCrowdGivesWhatComputingEveryCrowdFromScratchGives) {
  // The work floor with a free privacy region too, which a grown crowd renumbers.
  std::string text = test::readAll(scenes::dataDirectory() / "workfloor.yaml");
  const std::string robot = "robot: robots/fetch.yaml";
  ASSERT_NE(text.find(robot), std::string::npos);
  text.replace(text.find(robot), robot.size(),
               "robot: " + (scenes::dataDirectory() / "robots/fetch.yaml").string());
  text += "\nprivacy_regions:\n  - {name: window, center: [0.5, 0.5, 1.2], radius: 0.5}\n";
  test::TempDir dir;
  const scenes::LoadedScene environment = scenes::LoadedScene::load(dir.write("env.yaml", text));
  roadmap::RoadmapSettings rs;
  rs.vertices = 100;
  rs.seed = 3;
  const roadmap::Roadmap r = asRoadmap(roadmap::buildRoadmap(
      environment.checker("base_head"), rs, scenes::validityHash(environment.scene, "base_head")));

  // Nested by construction: a crowd's first people are the smaller crowd of its seed.
  const auto nine = scenes::generateCrowd(crowdIn(-3.0, 3.0, -2.0, 2.0, 9, 2), {}, "crowd",
                                          environment.scene.obstacles);
  const auto five = scenes::generateCrowd(crowdIn(-3.0, 3.0, -2.0, 2.0, 5, 2), {}, "crowd",
                                          environment.scene.obstacles);
  for (std::size_t i = 0; i < five.size(); ++i) {
    EXPECT_EQ(five[i].name, nine[i].name);
    EXPECT_TRUE(five[i].pose.isApprox(nine[i].pose, 0.0)) << i;
  }

  CrowdStudySettings s;
  s.spec = crowdIn(-3.0, 3.0, -2.0, 2.0, 0);
  s.sizes = {2, 5, 9, 9};
  s.seeds = {1, 2};
  s.instance.weights = {1, 10, -10};
  s.instance.queries = 4;
  s.instance.threads = 2;
  const CrowdStudyResult grown = runCrowdStudy(environment, "base_head", r, s);
  s.reuse_smaller_crowds = false;
  const CrowdStudyResult scratch = runCrowdStudy(environment, "base_head", r, s);
  ASSERT_EQ(grown.instances.size(), scratch.instances.size());
  std::size_t labelled_grown = 0, labelled_scratch = 0;
  for (std::size_t i = 0; i < grown.instances.size(); ++i) {
    const CrowdInstanceResult &g = grown.instances[i], &f = scratch.instances[i];
    SCOPED_TRACE(std::to_string(g.size) + " people, seed " + std::to_string(g.seed));
    ASSERT_EQ(g.labels.size(), 2u);
    for (std::size_t m = 0; m < 2; ++m) {
      EXPECT_EQ(g.labels[m].info.regions, f.labels[m].info.regions);
      EXPECT_TRUE(g.labels[m].labels == f.labels[m].labels)
          << (m ? "without" : "with") << " occlusion";
    }
    EXPECT_EQ(g.stats.blocked_edges, f.stats.blocked_edges);
    ASSERT_EQ(g.runs.size(), f.runs.size());
    for (std::size_t k = 0; k < g.runs.size(); ++k) {
      EXPECT_EQ(g.runs[k].solved, f.runs[k].solved);
      EXPECT_EQ(g.runs[k].length, f.runs[k].length);
      EXPECT_EQ(g.runs[k].violation_fraction, f.runs[k].violation_fraction);
      EXPECT_EQ(g.runs[k].violation_fraction_unoccluded, f.runs[k].violation_fraction_unoccluded);
    }
    if (g.size > 2) {
      labelled_grown += g.stats.labelled_edges;
      labelled_scratch += f.stats.labelled_edges;
    }
  }
  EXPECT_LT(labelled_grown, labelled_scratch) << "growing labels only near the new people";
  // The free region is seen, so its renumbering was exercised.
  const CrowdLabelFile& last = grown.instances.back().labels[1];
  const auto window = static_cast<std::uint32_t>(
      std::find(last.info.regions.begin(), last.info.regions.end(), "window") -
      last.info.regions.begin());
  std::size_t seeing_window = 0;
  for (std::size_t e = 0; e < last.labels.edgeCount(); ++e)
    for (const RegionSeen& seen : last.labels.regionsSeen(e))
      seeing_window += seen.region == window;
  EXPECT_GT(seeing_window, 0u);
}

}  // namespace
}  // namespace privmap::batch
