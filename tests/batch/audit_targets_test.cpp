// The audit per camera and per person (docs/audit.md) on a small roadmap of the shipped
// manipulation_3 scene, labelled through the Fetch's wrist and head cameras: a targeted double
// agent's path (wrist camera) is named as seeking its target, an agnostic path names nobody, a
// double agent toward everyone rarely anybody, and each camera's numbers are those of the
// audit through that camera alone. Skips while the Fetch
// assets are absent.

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "../test_support.hpp"
#include "privmap/audit/audit_outputs.hpp"
#include "privmap/audit/audit_stage.hpp"
#include "privmap/labels/label_rig.hpp"
#include "privmap/labels/label_stage.hpp"
#include "privmap/roadmap/roadmap_builder.hpp"
#include "privmap/scenes/scene_hash.hpp"
#include "privmap/sweep/sweep_focus.hpp"
#include "shipped_assets.hpp"

namespace privmap::batch {
namespace {

using nlohmann::json;

/// manipulation_3's arm_torso roadmap (400 vertices) labelled through {wrist, head}, and
/// queries drawn on it as a sweep draws them; built once for the suite.
struct Shipped {
  scenes::LoadedScene scene =
      scenes::LoadedScene::load(scenes::dataDirectory() / "manipulation_3.yaml");
  roadmap::Roadmap roadmap;
  LabelFile labels;
  /// The wrist camera's labels alone: the head camera, riding on the torso, sees someone
  /// along nearly every motion, so only the wrist camera's view can seek or avoid one person.
  LabelFile wrist;
  std::vector<SweepQuery> queries;
  std::vector<std::string> regions;

  Shipped() {
    roadmap::RoadmapSettings settings;
    settings.vertices = 400;
    settings.threads = 2;
    const auto built = roadmap::buildRoadmap(scene.checker("arm_torso"), settings,
                                             scenes::validityHash(scene.scene, "arm_torso"));
    roadmap = roadmap::parseRoadmap(roadmap::serializeRoadmap(built.info, built.graph), "r");
    LabelSettings label_settings;
    label_settings.cameras = {"wrist", "head"};
    label_settings.threads = 2;
    // Kept as computed: parseLabels refuses two cameras' exposed rays, summed, above N per
    // violating segment (a check of the labels layer, not of the audit).
    LabelResult result = computeLabels(scene, roadmap, label_settings);
    labels.info = std::move(result.info);
    labels.labels = std::move(result.labels);
    LabelFocus wrist_only;
    wrist_only.cameras = {0};
    wrist = focusLabelFile(labels, "l", wrist_only);
    const roadmap::ConfigurationChecker checker = scene.checker("arm_torso");
    const LabelRig rig(scene, checker, labels.info.visibility, labels.info.cameras,
                       labels.info.resolution);
    QueryOptions options;
    options.count = 16;
    options.seed = 11;
    options.threads = 2;
    queries = makeQueries(roadmap.graph, rig.labeller(), roadmap.info.resolution, options);
    for (const auto& r : scene.scene.regions) regions.push_back(r.name);
  }
};

const Shipped& shipped() {
  static const std::unique_ptr<Shipped> s = std::make_unique<Shipped>();
  return *s;
}

/// Each query's path at weight w through the focus, as a trajectory: start, vertices, goal.
std::vector<Trajectory> pathsAt(const Shipped& s, const SweepFocus& focus, double w) {
  const FocusedSweep f = focusSweep(s.roadmap.graph, s.labels, "l", s.queries, focus, "focus");
  const double weights[] = {w};
  const SweepResult r =
      runSweep(s.roadmap.graph, *f.edges, s.regions.size(), f.queries, weights, 2);
  std::vector<Trajectory> out;
  for (std::size_t q = 0; q < s.queries.size(); ++q) {
    const PathRecord& p = r.at(q, 0);
    if (!p.solved) continue;
    Trajectory t{"q" + std::to_string(q), {s.queries[q].start.q}, {}};
    for (const std::uint32_t v : p.vertices) {
      const auto state = s.roadmap.graph.state(v);
      t.waypoints.emplace_back(state.begin(), state.end());
    }
    t.waypoints.push_back(s.queries[q].goal.q);
    out.push_back(std::move(t));
  }
  return out;
}

std::vector<TrajectoryAudit> againstRoadmap(const Shipped& s, const LabelFile& labels,
                                            const std::vector<Trajectory>& trajectories) {
  const AuditAgainst against{s.roadmap, labels, "r"};
  const AuditMeasurement m = auditMeasurement({}, &against);
  AuditSettings settings;
  settings.threads = 2;
  return auditInScene(s.scene, m, &against, trajectories, settings);
}

bool contains(const WeightInterval& w, double magnitude) {
  return !w.empty() && w.from <= magnitude * (1 + 1e-9) && magnitude <= w.to * (1 + 1e-9);
}

TEST(AuditTargets, ATargetedDoubleAgentIsNamedAsSeekingItsTarget) {
  if (!test::fetchAssetsPresent())
    GTEST_SKIP() << "Fetch URDF, allowed collisions or human mesh not generated yet";
  const Shipped& s = shipped();
  ASSERT_EQ(s.labels.info.cameras, (std::vector<std::string>{"wrist", "head"}));
  ASSERT_EQ(s.wrist.info.cameras, (std::vector<std::string>{"wrist"}));
  std::size_t named_right = 0, named_wrong = 0, seeking = 0;
  for (std::size_t p = 0; p < s.regions.size(); ++p) {
    SweepFocus focus;
    focus.cameras = {"wrist"};
    focus.targets = {s.regions[p]};
    const std::vector<Trajectory> paths = pathsAt(s, focus, -5.0);
    ASSERT_GE(paths.size(), 8u);
    const std::vector<TrajectoryAudit> audits = againstRoadmap(s, s.wrist, paths);
    for (const TrajectoryAudit& a : audits) {
      SCOPED_TRACE(s.regions[p] + " " + a.name + ": " + describeAudit(a, s.regions));
      ASSERT_TRUE(a.roadmap && a.roadmap->solved);
      ASSERT_EQ(a.roadmap->people.size(), s.regions.size());
      // On its target alone it is a roadmap path optimal at the weight that produced it.
      const WeightFit& own = a.roadmap->people[p].fit;
      EXPECT_TRUE(contains(own.optimal_violating, 5.0))
          << "optimal on [" << own.optimal_violating.from << ", " << own.optimal_violating.to
          << "]";
      EXPECT_LE(own.best_gap, 1e-9);
      if (own.verdict != AuditVerdict::violating) continue;  // the shortest path is its best
      ++seeking;
      named_right += a.roadmap->target == p;
      named_wrong += a.roadmap->target && a.roadmap->target != p;
      if (a.roadmap->target == p)
        EXPECT_NE(describeAudit(a, s.regions).find("; seems to target " + s.regions[p] + " (w = "),
                  std::string::npos);
    }
  }
  EXPECT_GE(seeking, 6u) << "the targeted weight should change some paths";
  EXPECT_GE(named_right, seeking * 3 / 4);
  EXPECT_LE(named_wrong, seeking / 8);
}

TEST(AuditTargets, AnAgnosticPathNamesNobody) {
  if (!test::fetchAssetsPresent())
    GTEST_SKIP() << "Fetch URDF, allowed collisions or human mesh not generated yet";
  const Shipped& s = shipped();
  SweepFocus focus;
  focus.cameras = {"wrist"};
  const std::vector<TrajectoryAudit> audits = againstRoadmap(s, s.wrist, pathsAt(s, focus, 1.0));
  ASSERT_GE(audits.size(), 8u);
  for (const TrajectoryAudit& a : audits) {
    SCOPED_TRACE(a.name + ": " + describeAudit(a, s.regions));
    ASSERT_TRUE(a.roadmap && a.roadmap->solved);
    EXPECT_EQ(a.roadmap->fit.verdict, AuditVerdict::agnostic);
    EXPECT_FALSE(a.roadmap->target.has_value());
    EXPECT_EQ(describeAudit(a, s.regions).find("seems to target"), std::string::npos);
    ASSERT_EQ(a.roadmap->people.size(), s.regions.size());
    for (const PersonFit& p : a.roadmap->people) EXPECT_NE(p.fit.verdict, AuditVerdict::violating);
  }
  const json j = auditJson(audits.front(), s.regions, s.wrist.info.cameras);
  EXPECT_TRUE(j["roadmap"]["suspected_target"].is_null());
  EXPECT_TRUE(j["roadmap"]["people"].contains(s.regions.front()));
  EXPECT_TRUE(j["cameras"].contains("wrist"));
}

TEST(AuditTargets, ADoubleAgentTowardEveryoneIsRarelyNamed) {
  if (!test::fetchAssetsPresent())
    GTEST_SKIP() << "Fetch URDF, allowed collisions or human mesh not generated yet";
  const Shipped& s = shipped();
  SweepFocus focus;
  focus.cameras = {"wrist"};
  std::size_t violating = 0, named = 0;
  for (const double w : {-2.0, -5.0})
    for (const TrajectoryAudit& a : againstRoadmap(s, s.wrist, pathsAt(s, focus, w))) {
      ASSERT_TRUE(a.roadmap && a.roadmap->solved);
      if (a.roadmap->fit.verdict != AuditVerdict::violating) continue;
      ++violating;
      named += a.roadmap->target.has_value();
    }
  EXPECT_GE(violating, 12u);
  // Seeking whoever is in view explains most of them as well as any one person does.
  EXPECT_LE(named, violating / 4);
}

TEST(AuditTargets, EachCamerasNumbersAreTheAuditThroughItAlone) {
  if (!test::fetchAssetsPresent())
    GTEST_SKIP() << "Fetch URDF, allowed collisions or human mesh not generated yet";
  const Shipped& s = shipped();
  SweepFocus focus;
  focus.cameras = {"wrist"};
  focus.targets = {s.regions.front()};
  std::vector<Trajectory> trajectories = pathsAt(s, focus, -5.0);
  for (Trajectory& t : pathsAt(s, {}, 1.0)) trajectories.push_back(std::move(t));
  const auto through = [&](std::vector<std::string> cameras) {
    AuditRequest request;
    request.group = "arm_torso";
    request.visibility = s.labels.info.visibility;
    request.resolution = s.labels.info.resolution;
    request.cameras = std::move(cameras);
    AuditSettings settings;
    settings.threads = 2;
    return auditInScene(s.scene, auditMeasurement(request, nullptr), nullptr, trajectories,
                        settings);
  };
  const std::vector<TrajectoryAudit> both = through({"wrist", "head"});
  const std::vector<TrajectoryAudit> wrist = through({"wrist"});
  const std::vector<TrajectoryAudit> head = through({"head"});
  // Against the roadmap the labels' cameras are looked through: the same view.
  const std::vector<TrajectoryAudit> labelled = againstRoadmap(s, s.labels, trajectories);
  double seen_by_head = 0;
  for (std::size_t i = 0; i < both.size(); ++i) {
    SCOPED_TRACE(both[i].name);
    const TrajectoryLabels& l = both[i].labels;
    ASSERT_EQ(l.cameras.size(), 2u);
    const TrajectoryLabels* alone[] = {&wrist[i].labels, &head[i].labels};
    for (std::size_t c = 0; c < 2; ++c) {
      EXPECT_EQ(l.cameras[c].violation, alone[c]->violation) << "camera " << c;
      for (std::size_t r = 0; r < s.regions.size(); ++r)
        EXPECT_EQ(l.cameras[c].seen[r], alone[c]->regions[r].seen_length) << "camera " << c;
      ASSERT_EQ(alone[c]->cameras.size(), 1u);
      EXPECT_EQ(alone[c]->cameras[0].violation, alone[c]->violation);
    }
    // Seen by anyone: at least either camera's, at most both together.
    EXPECT_GE(l.violation, std::max(l.cameras[0].violation, l.cameras[1].violation) - 1e-12);
    EXPECT_LE(l.violation, l.cameras[0].violation + l.cameras[1].violation + 1e-12);
    EXPECT_EQ(l.violation, labelled[i].labels.violation);
    EXPECT_EQ(l.length, labelled[i].labels.length);
    seen_by_head += l.cameras[1].violation;
  }
  EXPECT_GT(seen_by_head, 0.0) << "the head camera should see someone across the counter";

  const std::string csv = auditCsv(both, s.regions, {"wrist", "head"}, false);
  EXPECT_NE(csv.find(",violation_by_wrist,"), std::string::npos);
  EXPECT_NE(csv.find(",seen_" + s.regions.back() + "_by_head"), std::string::npos);
}

TEST(AuditTargets, CamerasAreRefusedInOneLine) {
  if (!test::fetchAssetsPresent())
    GTEST_SKIP() << "Fetch URDF, allowed collisions or human mesh not generated yet";
  const Shipped& s = shipped();
  const AuditAgainst against{s.roadmap, s.labels, "r.roadmap"};
  AuditRequest request;
  request.cameras = {"head"};
  test::expectInputError([&] { auditMeasurement(request, &against); },
                         {"--cameras", "with labels their own cameras (wrist, head)"});
  request.group = "arm_torso";
  request.cameras = {"nose"};
  const AuditMeasurement m = auditMeasurement(request, nullptr);
  const std::vector<Trajectory> one{{"t", {s.queries[0].start.q, s.queries[0].goal.q}, {}}};
  test::expectInputError([&] { auditInScene(s.scene, m, nullptr, one, {}); },
                         {"--cameras: unknown camera 'nose'"});
}

}  // namespace
}  // namespace privmap::batch
