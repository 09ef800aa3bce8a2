// `privmap audit` and the audit library: a sweep's paths recovered at their weights, the
// implied weights of hand-made hulls, dense labels against the labeller, and every refusal.

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>

#include "../test_support.hpp"
#include "labelled_tiny.hpp"
#include "privmap/audit/audit_outputs.hpp"
#include "privmap/audit/implied_weights.hpp"
#include "privmap/audit/trajectory_audit.hpp"
#include "privmap/cli/audit_command.hpp"
#include "privmap/labels/label_file.hpp"
#include "privmap/roadmap/roadmap_file.hpp"
#include "privmap/scenes/loaded_scene.hpp"
#include "privmap/scenes/occluders.hpp"
#include "privmap/sweep/sweep_stage.hpp"

namespace privmap::batch {
namespace {

using nlohmann::json;

/// The tiny scene's labelled roadmap, loaded, with the labeller of its labels.
struct LoadedTiny {
  test::LabelledTiny files;
  scenes::LoadedScene scene = scenes::LoadedScene::load(files.scene);
  roadmap::Roadmap roadmap = roadmap::loadRoadmap(files.roadmap);
  LabelFile labels = loadLabels(files.labels);
  roadmap::ConfigurationChecker checker = scene.checker("arm");
  kernels::VisibilityKernel kernel =
      scenes::visibilityKernel(scene.scene, scene.device, labels.info.visibility);
  EdgeLabeller labeller{checker, kernel, labels.info.resolution};

  AuditRoadmap auditRoadmap() const {
    return {roadmap.graph, labels.labels, roadmap.info.resolution};
  }
};

/// A sweep path as a trajectory: its start, its roadmap vertices, its goal.
Trajectory pathTrajectory(const PathRecord& path, const SweepQuery& query,
                          const roadmap::RoadmapGraph& graph, const std::string& name) {
  Trajectory t{name, {query.start.q}, {}};
  for (const std::uint32_t v : path.vertices) {
    const auto s = graph.state(v);
    t.waypoints.emplace_back(s.begin(), s.end());
  }
  t.waypoints.push_back(query.goal.q);
  return t;
}

bool contains(const WeightInterval& w, double magnitude) {
  return !w.empty() && w.from <= magnitude * (1 + 1e-9) && magnitude <= w.to * (1 + 1e-9);
}

TEST(Audit, EveryPathOfASweepIsOptimalAtTheWeightThatProducedIt) {
  const LoadedTiny t;
  SweepSettings settings;
  settings.weights = {1, 2, 5, -2, -5};
  settings.queries = 12;
  settings.seed = 3;
  const SweepRun run = runSweepStage(t.scene, t.roadmap, t.labels, settings);
  std::vector<Trajectory> trajectories;
  std::vector<double> weights;
  for (std::size_t q = 0; q < run.queries.size(); ++q)
    for (std::size_t w = 0; w < settings.weights.size(); ++w) {
      const PathRecord& path = run.result.records[q * settings.weights.size() + w];
      if (!path.solved) continue;
      trajectories.push_back(
          pathTrajectory(path, run.queries[q], t.roadmap.graph, "q" + std::to_string(q)));
      weights.push_back(settings.weights[w]);
    }
  ASSERT_GE(trajectories.size(), 40u);
  const auto audits = auditTrajectories(t.labeller, t.auditRoadmap(), trajectories, {});
  std::size_t not_agnostic = 0;
  for (std::size_t i = 0; i < audits.size(); ++i) {
    const TrajectoryAudit& a = audits[i];
    ASSERT_TRUE(a.roadmap && a.roadmap->solved) << a.name;
    EXPECT_TRUE(a.validity.valid) << a.name;
    const WeightFit& f = a.roadmap->fit;
    const double w = weights[i];
    const WeightInterval& side = w > 0 ? f.optimal_preserving : f.optimal_violating;
    EXPECT_TRUE(contains(side, std::abs(w)))
        << a.name << " w = " << w << ": optimal on [" << side.from << ", " << side.to << "]";
    EXPECT_LE(f.best_gap, 1e-9) << a.name;
    // A roadmap path: nothing on the roadmap of its length leaks less unless it is longer.
    ASSERT_TRUE(a.roadmap->excess_violation.has_value());
    EXPECT_GE(a.roadmap->length_ratio, 1.0 - 1e-12);
    not_agnostic += f.verdict != AuditVerdict::agnostic;
  }
  EXPECT_GT(not_agnostic, 0u);  // the weights did change some paths
}

FrontPoint point(double v, double u) {
  FrontPoint p;
  p.path.violation = v;
  p.path.length = v + u;
  p.unseen = u;
  return p;
}

TEST(ImpliedWeights, AHandMadeHullGivesEachVertexItsInterval) {
  // Breakpoints: A–B tie at λ = (10 − 5)/(2 − 0) = 2.5, B–C at λ = (5 − 1)/(6 − 2) = 1.
  const std::vector<FrontPoint> hull{point(0, 10), point(2, 5), point(6, 1)};
  const WeightFit a = fitWeights(hull, 0, 10, 0.0);
  EXPECT_NEAR(a.optimal_preserving.from, std::sqrt(2.5), 1e-6);
  EXPECT_EQ(a.optimal_preserving.to, kMaxPrivacyWeight);
  EXPECT_TRUE(a.optimal_violating.empty());
  EXPECT_EQ(a.verdict, AuditVerdict::preserving);

  const WeightFit b = fitWeights(hull, 2, 5, 0.0);
  EXPECT_NEAR(b.optimal_preserving.from, 1.0, 1e-6);
  EXPECT_NEAR(b.optimal_preserving.to, std::sqrt(2.5), 1e-6);
  EXPECT_NEAR(b.optimal_violating.from, 1.0, 1e-6);  // λ = 1 is its far end
  EXPECT_NEAR(b.optimal_violating.to, 1.0, 1e-6);
  EXPECT_EQ(b.verdict, AuditVerdict::agnostic);

  const WeightFit c = fitWeights(hull, 6, 1, 0.0);
  EXPECT_TRUE(c.optimal_preserving.empty() || c.optimal_preserving.to <= 1.0 + 1e-9);
  EXPECT_NEAR(c.optimal_violating.from, 1.0, 1e-6);
  EXPECT_EQ(c.optimal_violating.to, kMaxPrivacyWeight);
  EXPECT_EQ(c.verdict, AuditVerdict::agnostic);  // C ties with B at |w| = 1
  EXPECT_EQ(fitWeights(hull, 6.5, 1, 0.0).verdict, AuditVerdict::violating);  // V up, U same

  // Dominated by B: optimal nowhere; within 10% only where it is close.
  const WeightFit d = fitWeights(hull, 2.2, 5.2, 0.0);
  EXPECT_EQ(d.verdict, AuditVerdict::no_weight);
  EXPECT_GT(d.best_gap, 0.0);
  const WeightFit d10 = fitWeights(hull, 2.2, 5.2, 0.1);
  EXPECT_NE(d10.verdict, AuditVerdict::no_weight);
  EXPECT_LE(d10.best_gap, 0.1);
  // Below the hull (a path the roadmap lacks): optimal at every weight, gap negative.
  const WeightFit e = fitWeights(hull, 0, 0.5, 0.0);
  EXPECT_LT(e.best_gap, 0.0);
  EXPECT_EQ(e.optimal_preserving.from, 1.0);
  EXPECT_EQ(e.optimal_violating.to, kMaxPrivacyWeight);
}

TEST(Audit, DenseLabelsAreTheLabellersOnEveryMotionWithTheirViewIntervals) {
  const LoadedTiny t;
  const auto& g = t.roadmap.graph;
  std::mt19937 rng(5);
  std::uniform_int_distribution<std::uint32_t> pick(
      0, static_cast<std::uint32_t>(g.vertexCount() - 1));
  Trajectory traj{"random", {}, {}};
  for (int i = 0; i < 6; ++i) {
    const auto s = g.state(pick(rng));
    traj.waypoints.emplace_back(s.begin(), s.end());
    traj.times.push_back(2.0 * i);
  }
  const TrajectoryLabels l = labelTrajectory(t.labeller, traj);
  auto ws = t.labeller.makeWorkspace();
  double length = 0, violation = 0;
  std::vector<double> seen(t.kernel.regions().size(), 0.0);
  for (std::size_t m = 0; m + 1 < traj.waypoints.size(); ++m) {
    const double L = roadmap::euclideanDistance(traj.waypoints[m], traj.waypoints[m + 1]);
    std::vector<RegionSeen> regions;
    const MotionTally tally =
        t.labeller.label(traj.waypoints[m], traj.waypoints[m + 1], L, ws, regions);
    const MotionMeasures mm =
        measures(L, tally.segments, tally.violating, tally.exposed_rays, t.labeller.bundleRays());
    length += mm.length;
    violation += mm.violation;
    for (const RegionSeen& r : regions) seen[r.region] += r.segments * (L / tally.segments);
  }
  EXPECT_EQ(l.length, length);
  EXPECT_EQ(l.violation, violation);
  ASSERT_TRUE(l.duration.has_value());
  EXPECT_EQ(*l.duration, 10.0);
  for (std::size_t r = 0; r < seen.size(); ++r) {
    EXPECT_NEAR(l.regions[r].seen_length, seen[r], 1e-12);
    double in_intervals = 0, time = 0;
    double last_to = -1;
    for (const ViewInterval& v : l.regions[r].intervals) {
      EXPECT_LT(last_to, v.from);  // disjoint, in order, and not touching (merged)
      EXPECT_LT(v.from, v.to);
      EXPECT_LE(v.to, 5.0);
      in_intervals += v.length;
      time += *v.to_time - *v.from_time;
      last_to = v.to;
    }
    EXPECT_NEAR(in_intervals, seen[r], 1e-9);
    EXPECT_NEAR(time, l.regions[r].seen_time.value_or(0.0), 1e-9);
  }
}

/// A trajectory file of the arm group.
std::filesystem::path writeTrajectory(const test::TempDir& dir, const std::string& name,
                                      const std::string& body,
                                      const std::string& header = "shoulder,elbow") {
  return dir.write(name, header + "\n" + body);
}

AuditOptions tinyAudit(const test::LabelledTiny& t, std::vector<std::filesystem::path> traj) {
  AuditOptions o;
  o.scene = t.scene;
  o.roadmap = t.roadmap;
  o.labels = t.labels;
  o.trajectories = std::move(traj);
  o.quiet = true;
  return o;
}

TEST(AuditCommand, WritesItsTablesWholeAndTheSameBytesOnAnyThreadCount) {
  const test::LabelledTiny t;
  const auto a = writeTrajectory(t.dir, "paths/a.csv", "0.1,0.2\n0.6,-0.4\n1.0,0.3\n");
  writeTrajectory(t.dir, "paths/b.csv", "-0.4,0.1,0\n0.2,0.5,1.5\n", "elbow,shoulder,time");
  AuditOptions o = tinyAudit(t, {t.dir / "paths"});
  o.output = t.dir / "audit";
  o.settings.threads = 1;
  std::ostringstream out;
  const auto audits = auditCommand(o, out);
  ASSERT_EQ(audits.size(), 2u);
  EXPECT_EQ(audits[0].name, a.string());
  const test::CsvTable csv(test::readAll(o.output / "audit.csv"));
  ASSERT_EQ(csv.rows.size(), 2u);
  for (const char* column : {"verdict", "best_weight", "near_violating_from", "seen_alice",
                             "seen_desk", "excess_violation", "violation_fraction"})
    EXPECT_EQ(std::count(csv.header.begin(), csv.header.end(), column), 1) << column;
  // b's elbow came first in its file: the columns follow the group's joint order.
  EXPECT_EQ(audits[1].labels.duration.value_or(-1), 1.5);
  std::istringstream lines(test::readAll(o.output / "audit.jsonl"));
  std::string line;
  std::size_t n = 0;
  while (std::getline(lines, line)) {
    const json j = json::parse(line);
    EXPECT_TRUE(j.contains("regions") && j["regions"].contains("alice"));
    EXPECT_TRUE(j["roadmap"]["solved"].get<bool>());
    EXPECT_DOUBLE_EQ(j["unseen"].get<double>() + j["violation"].get<double>(),
                     j["length"].get<double>());
    ++n;
  }
  EXPECT_EQ(n, 2u);
  EXPECT_NE(out.str().find("audit: 2 trajectories -> "), std::string::npos);

  AuditOptions two = o;
  two.output = t.dir / "audit2";
  two.settings.threads = 2;
  auditCommand(two, out);
  EXPECT_EQ(test::readAll(two.output / "audit.csv"), test::readAll(o.output / "audit.csv"));
  EXPECT_EQ(test::readAll(two.output / "audit.jsonl"), test::readAll(o.output / "audit.jsonl"));
}

TEST(AuditCommand, ACollidingTrajectoryIsReportedAsSuch) {
  const LoadedTiny t;
  // The first configuration the checker refuses, on a grid of the arm's box.
  auto ws = t.checker.makeWorkspace();
  std::vector<double> bad;
  for (double a = -3.0; a <= 3.0 && bad.empty(); a += 0.05)
    for (double b = -3.0; b <= 3.0 && bad.empty(); b += 0.05)
      if (!t.checker.isValid(std::vector<double>{a, b}, ws)) bad = {a, b};
  ASSERT_FALSE(bad.empty());
  const auto first = t.roadmap.graph.state(0);
  const Trajectory traj{"into the box", {{first.begin(), first.end()}, bad}, {}};
  const auto audits = auditTrajectories(t.labeller, t.roadmap.info.resolution, {traj}, {});
  EXPECT_FALSE(audits[0].validity.valid);
  EXPECT_EQ(audits[0].validity.invalid_waypoint.value_or(99), 1u);
  EXPECT_GT(audits[0].labels.length, 0.0);  // the view is measured anyway
}

TEST(AuditCommand, BadInputIsOneLineAndWritesNothing) {
  const test::LabelledTiny t;
  const auto good = writeTrajectory(t.dir, "good.csv", "0.1,0.2\n0.6,-0.4\n");
  const auto refused = [&](AuditOptions o, std::initializer_list<std::string> fragments) {
    o.output = t.dir / "out";
    std::ostringstream out;
    test::expectInputError([&] { auditCommand(o, out); }, fragments);
    EXPECT_FALSE(std::filesystem::exists(o.output));
  };
  refused(tinyAudit(t, {writeTrajectory(t.dir, "cols.csv", "0.1,0.2\n", "shoulder,knee")}),
          {"cols.csv", "'knee' is not a joint of group 'arm'"});
  refused(tinyAudit(t, {writeTrajectory(t.dir, "nan.csv", "0.1,0.2\nnan,0.3\n")}),
          {"nan.csv:3", "column 'shoulder'", "not a finite number"});
  refused(tinyAudit(t, {writeTrajectory(t.dir, "far.csv", "0.1,0.2\n9,0.3\n")}),
          {"far.csv:3", "column 'shoulder'", "bounds"});
  refused(tinyAudit(t, {t.dir / "missing.csv"}),
          {"missing.csv", "cannot read the trajectory file"});
  refused(tinyAudit(t, {writeTrajectory(t.dir, "one.csv", "0.1,0.2\n")}),
          {"one.csv", "at least 2 waypoints, found 1"});
  refused(tinyAudit(t, {writeTrajectory(t.dir, "back.csv", "0.1,0.2,1\n0.2,0.2,0.5\n",
                                        "shoulder,elbow,time")}),
          {"back.csv:3", "column 'time'", "must not decrease"});
  AuditOptions o = tinyAudit(t, {good});
  o.settings.epsilon = -0.1;
  refused(o, {"--epsilon", "-0.1"});
  o = tinyAudit(t, {good});
  o.roadmap.clear();
  refused(o, {"--labels", "--roadmap"});
  o = tinyAudit(t, {good});
  o.group = "mobile";
  refused(o, {"--group", "'mobile'", "'arm'"});
  o = tinyAudit(t, {good});
  o.roadmap.clear();
  o.labels.clear();
  refused(o, {"--group", "required"});
  o.group = "arm";
  o.cameras = {"nose"};
  refused(o, {"--cameras: unknown camera 'nose'"});
  o = tinyAudit(t, {good});
  o.cameras = {"camera"};
  refused(o, {"--cameras", "with labels their own cameras (camera) are used"});
  // A roadmap of another scene: the box moved.
  std::string text = test::readAll(t.scene);
  text.replace(text.find("[0.0, 0.8, 0.5]"), 15, "[0.0, 0.9, 0.5]");
  o = tinyAudit(t, {good});
  o.scene = t.dir.write("moved_box.yaml", text);
  refused(o, {t.roadmap.string(), "scene hash"});
}

}  // namespace
}  // namespace privmap::batch
