// Planner studies (batch/planners): OMPL's planners through ompl::tools::Benchmark on the tiny
// scene's queries, their logs read back in OMPL's format, their paths checked against the
// collision checker and labelled again motion by motion, and the settings' one-line errors.

#include <gtest/gtest.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <cmath>
#include <limits>
#include <map>
#include <sstream>

#include "labelled_tiny.hpp"
#include "privmap/experiment/python_scripts.hpp"
#include "privmap/foundation/stopwatch.hpp"
#include "privmap/fronts/query_hull.hpp"
#include "privmap/labels/label_file.hpp"
#include "privmap/labels/label_stage.hpp"
#include "privmap/planners/benchmark_log.hpp"
#include "privmap/planners/front_gap.hpp"
#include "privmap/planners/planner_outputs.hpp"
#include "privmap/planners/planner_registry.hpp"
#include "privmap/planners/planner_stage.hpp"
#include "privmap/roadmap/motion_validation.hpp"
#include "privmap/roadmap/roadmap_builder.hpp"
#include "privmap/roadmap/roadmap_file.hpp"
#include "privmap/roadmap/state_space.hpp"
#include "privmap/scenes/occluders.hpp"
#include "privmap/scenes/scene_hash.hpp"
#include "shipped_assets.hpp"

// Whether AddressSanitizer instruments this build (gcc says so by a macro, clang by a feature).
#if defined(__SANITIZE_ADDRESS__)
#define PRIVMAP_PLANNERS_TEST_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define PRIVMAP_PLANNERS_TEST_ASAN 1
#endif
#endif

namespace privmap::batch {
namespace {

using test::expectInputError;
using test::readAll;
using test::splitCsvLine;

/// The quick study: 2 queries, 2 agnostic planners and 1 privacy planner at w = 5 and −5,
/// 0.05 s a solve.
PlannerStudySettings quickSettings() {
  PlannerStudySettings s;
  s.agnostic_planners = {"RRTConnect", "RRTstar"};
  s.privacy_planners = {"RRTstar"};
  s.weights = {5, -5};
  s.time_budget = 0.05;
  s.queries = 2;
  return s;
}

/// The tiny scene's labelled roadmap and one quick study on it, written to a folder: run once
/// for every test of this file.
struct QuickStudy {
  test::LabelledTiny tiny;
  scenes::LoadedScene scene;
  roadmap::Roadmap roadmap;
  LabelFile labels;
  std::filesystem::path folder;
  PlannerStudyResult result;
  double seconds = 0.0;

  QuickStudy()
      : scene(scenes::LoadedScene::load(tiny.scene)),
        roadmap(roadmap::loadRoadmap(tiny.roadmap)),
        labels(loadLabels(tiny.labels)),
        folder(tiny.dir / "planners") {
    const auto start = Clock::now();
    result = runPlannerStage(scene, roadmap, labels, quickSettings(),
                             {folder, hashBytes("quick planner study")});
    seconds = secondsSince(start);
  }
};

const QuickStudy& quick() {
  static const QuickStudy study;
  return study;
}

std::vector<std::vector<std::string>> csvRows(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) rows.push_back(splitCsvLine(line));
  return rows;
}

TEST(PlannerStudy, QuickStudyRunsWithinItsBudget) {
  const QuickStudy& s = quick();
  // 8 solves of at most 0.05 s each, plus labelling and set-up.
  EXPECT_LT(s.seconds, 10.0);
  EXPECT_EQ(s.result.runs.size(), 8u);
  EXPECT_EQ(s.result.logs.size(), 6u);  // (length, w = 5, w = −5) × 2 queries
  RecordProperty("study_seconds", std::to_string(s.seconds));
  std::cout << "quick planner study: " << s.seconds << " s\n";
}

TEST(PlannerStudy, RunsCsvHasOneRowPerRunInTheOrderTheyRan) {
  const QuickStudy& s = quick();
  const auto rows = csvRows(readAll(s.folder / "runs.csv"));
  std::vector<std::string> header{"planner",
                                  "objective",
                                  "weight",
                                  "query",
                                  "run",
                                  "solved",
                                  "time",
                                  "length",
                                  "length_ratio",
                                  "violation_fraction",
                                  "violation_fraction_cone",
                                  "exposure",
                                  "front_gap"};
  for (const std::string& r : s.labels.info.regions) header.push_back("seen_" + r);
  ASSERT_FALSE(rows.empty());
  EXPECT_EQ(rows[0], header);
  ASSERT_EQ(rows.size(), 9u);
  const std::vector<std::vector<std::string>> expected{
      {"RRTConnect", "length", "1", "0"}, {"RRTstar", "length", "1", "0"},
      {"RRTConnect", "length", "1", "1"}, {"RRTstar", "length", "1", "1"},
      {"RRTstar", "privacy", "5", "0"},   {"RRTstar", "privacy", "5", "1"},
      {"RRTstar", "privacy", "-5", "0"},  {"RRTstar", "privacy", "-5", "1"}};
  for (std::size_t i = 0; i < expected.size(); ++i) {
    const auto& row = rows[i + 1];
    ASSERT_EQ(row.size(), header.size()) << "row " << i;
    EXPECT_EQ(std::vector<std::string>(row.begin(), row.begin() + 4), expected[i]) << "row " << i;
    EXPECT_EQ(row[4], "0");
    const bool solved = row[5] == "1";
    EXPECT_EQ(solved, s.result.runs[i].solved);
    for (std::size_t c = 7; c < header.size(); ++c)
      if (!solved) {
        EXPECT_EQ(row[c], "") << header[c];
      }
  }
  // RRTConnect returns at its first solution, far within its budget on the tiny scene (even
  // under the sanitizers): it solves every query the roadmap solves. The time-budgeted
  // planners may find nothing in 0.05 s on a slow build.
  for (const PlannerRun& run : s.result.runs)
    if (run.planner == "RRTConnect" && s.result.hulls[run.query].solved) {
      EXPECT_TRUE(run.solved) << "query " << run.query;
    }
  EXPECT_TRUE(std::filesystem::exists(s.folder / "summary.json"));
  EXPECT_TRUE(std::filesystem::exists(s.folder / "manifest.json"));
}

TEST(PlannerStudy, LogsParseInOmplsFormatWithThePrivacyPropertiesOfRunsCsv) {
  const QuickStudy& s = quick();
  const auto rows = csvRows(readAll(s.folder / "runs.csv"));
  const auto& header = rows[0];
  const auto column = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin());
  };
  const std::map<std::string, std::string> privacy_columns{
      {"privacy length REAL", "length"},
      {"privacy length ratio REAL", "length_ratio"},
      {"privacy violation fraction REAL", "violation_fraction"},
      {"privacy violation fraction cone REAL", "violation_fraction_cone"},
      {"privacy exposure REAL", "exposure"},
      {"privacy front gap REAL", "front_gap"},
      {"privacy seen length alice REAL", "seen_alice"},
      {"privacy seen length desk REAL", "seen_desk"}};
  std::size_t row = 1;
  for (const PlannerObjective& objective : s.result.objectives) {
    const auto& planners = s.result.plannersOf(objective);
    for (std::size_t q = 0; q < 2; ++q) {
      const std::string file = objective.name() + "_q" + std::to_string(q) + ".log";
      const BenchmarkLog log = parseBenchmarkLog(readAll(s.folder / "logs" / file), file);
      EXPECT_EQ(log.experiment, "privmap_" + objective.name() + "_q" + std::to_string(q));
      EXPECT_EQ(log.version.substr(0, 4), "OMPL");  // Debian's 1.5.2 writes no version number
      EXPECT_EQ(log.time_limit, 0.05);
      EXPECT_EQ(log.run_count, 1);
      EXPECT_EQ(log.experiment_properties.at("query INTEGER"), std::to_string(q));
      EXPECT_EQ(log.experiment_properties.at("seed INTEGER"), "1");
      ASSERT_EQ(log.planners.size(), planners.size()) << file;
      for (std::size_t p = 0; p < planners.size(); ++p, ++row) {
        const BenchmarkLogPlanner& planner = log.planners[p];
        EXPECT_EQ(planner.name, "geometric_" + planners[p]);
        ASSERT_EQ(planner.runs.size(), 1u);
        const auto& csv = rows[row];
        EXPECT_EQ(csv[0], planners[p]);
        EXPECT_EQ(planner.value(0, "solved BOOLEAN"), csv[5]);
        EXPECT_EQ(std::stod(planner.value(0, "time REAL")), std::stod(csv[6]));
        const bool solved = csv[5] == "1";
        for (const auto& [property, name] : privacy_columns) {
          const auto& names = planner.properties;
          EXPECT_EQ(std::find(names.begin(), names.end(), property) != names.end(), solved)
              << file << ": " << property;
          EXPECT_EQ(planner.value(0, property), csv[column(name)]) << file << ": " << property;
        }
        // OMPL's own length of the simplified path (6 significant digits) is the one privmap
        // labelled.
        if (!solved) continue;
        const double length = std::stod(csv[column("length")]);
        EXPECT_NEAR(std::stod(planner.value(0, "simplified solution length REAL")), length,
                    1e-5 * length);
      }
    }
  }
  EXPECT_EQ(row, rows.size());
}

TEST(PlannerStudy, SolvedPathsAreValidAndLabelledAsTheirMotions) {
  const QuickStudy& s = quick();
  const roadmap::ConfigurationChecker checker = s.scene.checker(s.roadmap.info.group);
  const kernels::VisibilityKernel kernel =
      scenes::visibilityKernel(s.scene.scene, s.scene.device, s.labels.info.visibility);
  const EdgeLabeller labeller(checker, kernel, s.labels.info.resolution);
  auto ws = checker.makeWorkspace();
  roadmap::MotionWorkspace motion_ws(checker);
  auto label_ws = labeller.makeWorkspace();
  // The ends are the sweep's: drawn as runSweepStage draws them.
  const std::vector<SweepQuery> queries = [&] {
    SweepSettings q;
    q.queries = 2;
    q.seed = 1;
    return drawStageQueries(s.scene, s.roadmap, s.labels, q).queries;
  }();
  for (const PlannerRun& run : s.result.runs) {
    if (!run.solved) continue;
    const auto& path = run.path;
    ASSERT_GE(path.size(), 2u);
    const SweepQuery& query = queries[run.query];
    EXPECT_EQ(path.front(), query.start.q);
    EXPECT_LT(roadmap::euclideanDistance(path.back(), query.goal.q), 1e-6);
    double length = 0.0, violation = 0.0;
    for (std::size_t i = 0; i < path.size(); ++i) {
      EXPECT_TRUE(checker.isValid(path[i], ws)) << run.planner << " state " << i;
      if (i == 0) continue;
      EXPECT_TRUE(
          roadmap::motionValid(checker, motion_ws, path[i - 1], path[i], s.roadmap.info.resolution))
          << run.planner << " motion " << i;
      const double l = roadmap::euclideanDistance(path[i - 1], path[i]);
      std::vector<RegionSeen> seen;
      const MotionTally t = labeller.label(path[i - 1], path[i], l, label_ws, seen);
      length += l;
      violation +=
          measures(l, t.segments, t.violating, t.exposed_rays, labeller.bundleRays()).violation;
    }
    EXPECT_EQ(run.privacy.length, length);
    EXPECT_EQ(run.privacy.violation, violation);
    EXPECT_GE(run.privacy.length, roadmap::euclideanDistance(query.start.q, query.goal.q) - 1e-12);
    for (const double f : {run.privacy.violationFraction(), run.cone.violationFraction()}) {
      EXPECT_GE(f, 0.0);
      EXPECT_LE(f, 1.0);
    }
    EXPECT_EQ(run.cone.length, run.privacy.length);
    EXPECT_EQ(run.length_ratio, run.privacy.length / s.result.agnosticLength(run.query));
  }
}

TEST(PlannerStudy, EveryDefaultPlannerRunsUnderItsObjectives) {
  // The default lists (6 agnostic planners, 3 privacy planners at w = 5 and −5) on one query:
  // each runs through Benchmark, has one run in its experiment's log, and is measured when
  // it solved the query (all do in a Release build; RRTConnect always does).
  const QuickStudy& q = quick();
  PlannerStudySettings s;
  s.time_budget = 0.05;
  s.queries = 1;
#ifdef PRIVMAP_PLANNERS_TEST_ASAN
  // OMPL 1.5.2's LazyPRM::solve loses states it clones, and the uninstrumented libompl gives
  // LeakSanitizer too short a stack to suppress that leak alone: LazyPRMstar runs in the
  // plain build only.
  std::erase(s.agnostic_planners, "LazyPRMstar");
#endif
  const PlannerStudyResult r = runPlannerStage(q.scene, q.roadmap, q.labels, s);
  ASSERT_EQ(r.runs.size(), s.agnostic_planners.size() + 6);
  ASSERT_TRUE(r.hulls[0].solved);
  for (const PlannerRun& run : r.runs) {
    const std::string what = run.planner + " " + r.objectives[run.objective].name();
    EXPECT_GT(run.time, 0.0) << what;
    if (run.planner == "RRTConnect") {
      EXPECT_TRUE(run.solved) << what;
    }
    EXPECT_EQ(run.privacy.length > 0.0, run.solved) << what;
    EXPECT_EQ(run.path.empty(), !run.solved) << what;
    EXPECT_EQ(std::isfinite(run.length_ratio), run.solved) << what;
  }
  ASSERT_EQ(r.objectives.size(), 3u);
  ASSERT_EQ(r.logs.size(), 3u);
  for (std::size_t o = 0; o < 3; ++o) {
    const BenchmarkLog log = parseBenchmarkLog(r.logs[o].text, r.logs[o].file);
    const auto& planners = r.plannersOf(r.objectives[o]);
    ASSERT_EQ(log.planners.size(), planners.size());
    for (std::size_t p = 0; p < planners.size(); ++p) {
      // OMPL's name after set-up: BIT* with k nearest neighbours calls itself kBITstar.
      const std::string& name = log.planners[p].name;
      EXPECT_TRUE(name.starts_with("geometric_") && name.ends_with(planners[p])) << name;
      EXPECT_EQ(log.planners[p].runs.size(), 1u);
      EXPECT_NE(log.planners[p].value(0, "status ENUM"), "");
    }
  }
}

TEST(PlannerStudy, AQuickPlannersPathsRepeatWithTheirSeed) {
  // RRTConnect stops at its first solution, well within its budget here, so its raw paths
  // depend only on the study's reseeding of OMPL (planner_study.hpp): the same in a second
  // study with the same planner seed, and other paths with another seed.
  const QuickStudy& q = quick();
  PlannerStudySettings s = quickSettings();
  s.agnostic_planners = {"RRTConnect"};
  s.privacy_planners.clear();
  s.simplify = false;
  s.runs = 3;
  const auto paths = [&](std::uint64_t seed) {
    s.planner_seed = seed;
    std::vector<std::vector<std::vector<double>>> out;
    for (const PlannerRun& run : runPlannerStage(q.scene, q.roadmap, q.labels, s).runs)
      out.push_back(run.path);
    return out;
  };
  const auto first = paths(7);
  ASSERT_EQ(first.size(), 6u);
  EXPECT_EQ(paths(7), first);
  EXPECT_NE(paths(8), first);
  EXPECT_NE(first[0], first[1]);  // the runs of one query differ from each other
}

/// A hull of three paths: (V, U) = (0, 10), (2, 5), (6, 2); lengths 10, 7 (the agnostic
/// vertex, the shortest) and 8.
QueryHull threeVertexHull() {
  std::vector<FrontPoint> points;
  for (const auto& [v, u] : std::vector<std::pair<double, double>>{{0, 10}, {2, 5}, {6, 2}}) {
    FrontPoint p;
    p.path.solved = true;
    p.path.violation = v;
    p.path.length = v + u;
    p.unseen = u;
    points.push_back(p);
  }
  QueryHull hull;
  setHullVertices(hull, points);
  return hull;
}

TEST(PlannerStudy, FrontGapReadsTheHullAtNoGreaterLength) {
  const QueryHull hull = threeVertexHull();
  ASSERT_EQ(hull.agnostic, 1u);
  EXPECT_EQ(leastHullViolation(hull, 12.0), 0.0);  // the careful end fits
  EXPECT_EQ(leastHullViolation(hull, 10.0), 0.0);
  EXPECT_EQ(leastHullViolation(hull, 8.5), 1.0);  // half-way along the edge 10 → 7
  EXPECT_EQ(leastHullViolation(hull, 7.0), 2.0);
  EXPECT_EQ(leastHullViolation(hull, 6.0), 2.0);  // shorter than any roadmap path
  EXPECT_EQ(frontGap(hull, 8.5, 3.0), 2.0);
  EXPECT_EQ(frontGap(hull, 11.0, 0.5), 0.5);
  EXPECT_EQ(frontGap(hull, 6.5, 1.0), -1.0);  // a planner beating the roadmap's front
  EXPECT_TRUE(std::isnan(frontGap(QueryHull{}, 8.0, 1.0)));
}

TEST(PlannerStudy, EveryKnownPlannerAllocatesUnderItsOwnName) {
  auto space = std::make_shared<ompl::base::RealVectorStateSpace>(2);
  space->setBounds(-1.0, 1.0);
  auto si = std::make_shared<ompl::base::SpaceInformation>(space);
  for (const std::string& name : knownPlannerNames()) {
    const ompl::base::PlannerPtr planner = plannerAllocator(name, "planners")(si);
    ASSERT_TRUE(planner) << name;
    EXPECT_EQ(planner->getName(), name);
  }
  for (const char* name : {"RRTConnect", "RRTstar", "BITstar", "PRM", "LazyPRMstar", "KPIECE1",
                           "AITstar", "InformedRRTstar"})
    EXPECT_TRUE(isKnownPlanner(name)) << name;
}

TEST(PlannerStudy, BadSettingsAreOneLineErrorsNamingTheField) {
  const auto refuse = [](auto edit, std::initializer_list<std::string> fragments) {
    PlannerStudySettings s = quickSettings();
    edit(s);
    expectInputError([&] { requireValidPlannerStudySettings(s); }, fragments);
  };
  refuse(
      [](auto& s) {
        s.agnostic_planners = {"RRTConnect", "RRTsharp"};
      },
      {"agnostic_planners", "unknown planner 'RRTsharp'", "known: RRTConnect, RRTstar", "AITstar"});
  refuse([](auto& s) { s.privacy_planners = {"rrtstar"}; }, {"privacy_planners", "'rrtstar'"});
  refuse(
      [](auto& s) {
        s.privacy_planners = {"BITstar", "BITstar"};
      },
      {"privacy_planners", "twice"});
  refuse([](auto& s) { s.time_budget = 0.0; }, {"time_budget", "greater than 0", "found 0"});
  refuse([](auto& s) { s.time_budget = -1.0; }, {"time_budget", "found -1"});
  refuse([](auto& s) { s.time_budget = std::numeric_limits<double>::quiet_NaN(); },
         {"time_budget", "finite"});
  refuse([](auto& s) { s.time_budget = std::numeric_limits<double>::infinity(); }, {"time_budget"});
  refuse(
      [](auto& s) {
        s.agnostic_planners.clear();
        s.privacy_planners.clear();
      },
      {"agnostic_planners", "no planner"});
  refuse([](auto& s) { s.weights = {5, 0.5}; }, {"weights", "0.5"});
  refuse([](auto& s) { s.weights = {}; }, {"weights", "at least one"});
  refuse([](auto& s) { s.weights = {5, 5}; }, {"weights", "twice"});
  refuse([](auto& s) { s.queries = 0; }, {"queries", "at least 1"});
  refuse([](auto& s) { s.runs = 0; }, {"runs", "at least 1"});
  expectInputError([] { plannerAllocator("RRT*", "planner"); }, {"planner: unknown planner"});

  // The stage refuses before any work or any file.
  const QuickStudy& q = quick();
  PlannerStudySettings s = quickSettings();
  s.time_budget = -0.5;
  const auto folder = q.tiny.dir / "refused";
  expectInputError(
      [&] {
        runPlannerStage(q.scene, q.roadmap, q.labels, s, {folder, hashBytes("x")});
      },
      {"time_budget"});
  EXPECT_FALSE(std::filesystem::exists(folder));
}

TEST(PlannerStudy, CancellationStopsBetweenSolvesAndWritesNothing) {
  const QuickStudy& q = quick();
  std::size_t solves = 0;
  Progress progress;
  progress.advance = [&](std::uint64_t n) { solves += n; };
  progress.cancelled = [&] { return solves >= 1; };
  const auto folder = q.tiny.dir / "cancelled";
  EXPECT_THROW(runPlannerStage(q.scene, q.roadmap, q.labels, quickSettings(),
                               {folder, hashBytes("cancelled")}, progress),
               Cancelled);
  EXPECT_EQ(solves, 1u);
  EXPECT_FALSE(std::filesystem::exists(folder));
}

TEST(PlannerStudy, BenchmarkLogReaderNamesTheLineThatLeavesTheFormat) {
  const std::string text = readAll(quick().folder / "logs" / "length_q0.log");
  ASSERT_FALSE(text.empty());
  EXPECT_NO_THROW(parseBenchmarkLog(text, "a.log"));
  expectInputError([&] { parseBenchmarkLog(text.substr(0, text.size() / 2), "a.log"); },
                   {"a.log: line "});
  expectInputError([] { parseBenchmarkLog("Experiment x\nRunning on h\n", "b.log"); },
                   {"b.log: line 3: expected", "Starting at"});
}

TEST(PlannerStudy, PlotScriptDrawsTheViolinsOfAStudy) {
  if (!plottingAvailable()) GTEST_SKIP() << "no matplotlib and pandas for /usr/bin/python3";
  const QuickStudy& q = quick();
  const auto prefix = q.tiny.dir / "figure" / "planners";
  std::filesystem::create_directories(prefix.parent_path());
  EXPECT_EQ(runPythonScript("plot_planners.py", {q.folder.string(), "-o", prefix.string()}, true),
            0);
  EXPECT_GT(std::filesystem::file_size(prefix.string() + ".png"), 0u);
  EXPECT_GT(std::filesystem::file_size(prefix.string() + ".pdf"), 0u);
}

/// A planner study on a small roadmap of a shipped scene, labelled with the analytic cone: the
/// Fetch's 8 arm and torso joints or its 5 base and head variables (OMPL's random linear
/// projection, not the tiny scene's 2-D).
class ShippedPlanners : public ::testing::TestWithParam<std::pair<const char*, const char*>> {};

TEST_P(ShippedPlanners, PathsOfEachObjectiveAreValidAndMeasured) {
  if (!test::fetchAssetsPresent())
    GTEST_SKIP() << "Fetch URDF, allowed collisions or human mesh not generated yet";
  const auto [file, group] = GetParam();
  const scenes::LoadedScene scene = scenes::LoadedScene::load(scenes::dataDirectory() / file);
  roadmap::RoadmapSettings rs;
  rs.vertices = 60;
  rs.threads = 2;
  const auto built =
      roadmap::buildRoadmap(scene.checker(group), rs, scenes::validityHash(scene.scene, group));
  const roadmap::Roadmap r =
      roadmap::parseRoadmap(roadmap::serializeRoadmap(built.info, built.graph), "r");
  // The analytic cone keeps the test short under the sanitizers (the tiny scene's tests
  // trace rays).
  LabelSettings ls;
  ls.visibility.model = kernels::VisibilityModel::Analytic;
  ls.visibility.occlusion = false;
  const LabelResult labelled = computeLabels(scene, r, ls);
  const LabelFile labels = parseLabels(serializeLabels(labelled.info, labelled.labels), "l");

  PlannerStudySettings s;
  s.agnostic_planners = {"RRTConnect", "KPIECE1"};
  s.privacy_planners = {"RRTstar"};
  s.weights = {5};
  s.time_budget = 0.2;
  s.queries = 1;
  const PlannerStudyResult result = runPlannerStage(scene, r, labels, s);
  ASSERT_EQ(result.runs.size(), 3u);
  const roadmap::ConfigurationChecker checker = scene.checker(group);
  auto ws = checker.makeWorkspace();
  roadmap::MotionWorkspace motion_ws(checker);
  std::size_t solved = 0;
  for (const PlannerRun& run : result.runs) {
    if (!run.solved) continue;
    ++solved;
    for (std::size_t i = 0; i < run.path.size(); ++i) {
      EXPECT_TRUE(checker.isValid(run.path[i], ws)) << run.planner;
      if (i == 0) continue;
      EXPECT_TRUE(
          roadmap::motionValid(checker, motion_ws, run.path[i - 1], run.path[i], r.info.resolution))
          << run.planner;
    }
    EXPECT_GE(run.privacy.violationFraction(), 0.0);
    EXPECT_LE(run.privacy.violationFraction(), 1.0);
    EXPECT_EQ(run.cone.length, run.privacy.length);
  }
  EXPECT_GE(solved, 1u);  // RRTConnect's, at least
  const BenchmarkLog log = parseBenchmarkLog(result.logs[0].text, result.logs[0].file);
  EXPECT_EQ(log.planners.size(), 2u);
}

INSTANTIATE_TEST_SUITE_P(Scenes, ShippedPlanners,
                         ::testing::Values(std::make_pair("manipulation_3.yaml", "arm_torso"),
                                           std::make_pair("navigation_9.yaml", "base_head")),
                         [](const auto& info) { return std::string(info.param.second); });

}  // namespace
}  // namespace privmap::batch
