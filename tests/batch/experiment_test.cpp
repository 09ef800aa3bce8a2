// The experiment file of `privmap run`: the shipped paper.yaml and crowds.yaml, defaults and
// per-field merging, crowd studies, and a one-line error naming file, line and field for every
// bad input.

#include "privmap/experiment/experiment.hpp"

#include <gtest/gtest.h>

#include <initializer_list>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "../test_support.hpp"
#include "privmap/scenes/crowd.hpp"
#include "privmap/scenes/data_dir.hpp"
#include "privmap/scenes/scene.hpp"

namespace privmap::batch {
namespace {

using kernels::VisibilityModel;
using test::TempDir;

const std::vector<double> kPaperWeights{1, 2, 5, 10, -2, -5, -10};

std::string scene1() { return test::shippedScene("manipulation_1.yaml").string(); }

/// An experiment "t" with one study "a" on manipulation_1 / arm_torso, `extra` lines appended
/// to the study (each indented by 4 spaces). The study starts on line 3.
std::string oneStudy(const std::string& extra = "") {
  return "name: t\nstudies:\n  - name: a\n    scene: " + scene1() + "\n    group: arm_torso\n" +
         extra;
}

/// An experiment "t" with one crowd study "a" on the work floor / base_head: `crowd` is the
/// crowd block's body (fields indented by 6 spaces), `extra` more study lines. The study starts
/// on line 3, `crowd:` is on line 6, its first field on line 7.
std::string crowdStudy(const std::string& crowd, const std::string& extra = "") {
  return "name: t\nstudies:\n  - name: a\n    scene: " +
         test::shippedScene("workfloor.yaml").string() + "\n    group: base_head\n    crowd:\n" +
         crowd + extra;
}

const std::string kRegion = "      region: {x: [-3, 3], y: [-2, 2]}\n";

/// Loads `text` from a fresh file and expects one InputError line that starts with
/// "<file>:<line>: " and contains every fragment.
void expectError(const TempDir& dir, const std::string& text, int line,
                 std::initializer_list<std::string> fragments) {
  static int count = 0;
  const auto file = dir.write("bad_" + std::to_string(++count) + ".yaml", text);
  SCOPED_TRACE(text);
  test::expectInputError([&] { loadExperiment(file); },
                         {file.string() + ":" + std::to_string(line) + ": "});
  test::expectInputError([&] { loadExperiment(file); }, fragments);
}

TEST(Experiment, PaperFileHasTheSixCaseStudies) {
  const auto file = test::sourceDir() / "experiments" / "paper.yaml";
  const Experiment e = loadExperiment(file);
  EXPECT_EQ(e.file, file);
  EXPECT_EQ(e.name, "paper");
  ASSERT_EQ(e.studies.size(), 6u);
  const char* names[] = {"manipulation_1_cone", "manipulation_1_rays", "manipulation_3_cone",
                         "manipulation_3_rays", "navigation_9_cone",   "navigation_9_rays"};
  const char* scenes[] = {"manipulation_1.yaml", "manipulation_3.yaml", "navigation_9.yaml"};
  const char* groups[] = {"arm_torso", "arm_torso", "base_head"};
  std::size_t previous_line = 0;
  for (std::size_t i = 0; i < 6; ++i) {
    const Study& s = e.studies[i];
    SCOPED_TRACE(s.name);
    const bool cone = i % 2 == 0;
    EXPECT_EQ(s.name, names[i]);
    EXPECT_FALSE(s.title.empty());
    EXPECT_EQ(s.scene, (test::sourceDir() / "scenes" / scenes[i / 2]).lexically_normal());
    EXPECT_EQ(s.group, groups[i / 2]);
    EXPECT_EQ(s.weights, kPaperWeights);
    EXPECT_EQ(s.queries, 100u);
    EXPECT_EQ(s.seed, 1u);
    EXPECT_FALSE(s.roadmap.vertices.has_value());  // the group's default
    EXPECT_EQ(s.roadmap.seed, 1u);
    EXPECT_EQ(s.labels.visibility.model, cone ? VisibilityModel::Analytic : VisibilityModel::Rays);
    EXPECT_TRUE(s.labels.visibility.occlusion);
    EXPECT_EQ(s.labels.visibility.rays, 1024u);
    EXPECT_FALSE(s.labels.resolution.has_value());
    EXPECT_EQ(s.replicates.roadmaps, 5u);
    EXPECT_EQ(s.replicates.queries, 3u);
    EXPECT_GT(s.line, previous_line);
    previous_line = s.line;
  }
  EXPECT_EQ(
      describeStudy(e.studies[0]),
      "manipulation_1_cone: manipulation_1.yaml arm_torso, analytic, 7 weights x 100 queries x 5 "
      "roadmaps x 3 query seeds");
  EXPECT_EQ(describeStudy(e.studies[5]),
            "navigation_9_rays: navigation_9.yaml base_head, rays 1024, occlusion on, 7 weights x "
            "100 queries x 5 roadmaps x 3 query seeds");
}

TEST(Experiment, WithoutDefaultsAStudyGetsThePapersSettings) {
  TempDir dir;
  const Experiment e = loadExperiment(dir.write("e.yaml", oneStudy()));
  ASSERT_EQ(e.studies.size(), 1u);
  const Study& s = e.studies[0];
  EXPECT_EQ(s.name, "a");
  EXPECT_EQ(s.title, "");
  EXPECT_EQ(s.line, 3u);
  EXPECT_EQ(s.weights, kPaperWeights);
  EXPECT_EQ(s.queries, 100u);
  EXPECT_EQ(s.seed, 1u);
  EXPECT_FALSE(s.roadmap.vertices.has_value());
  EXPECT_EQ(s.roadmap.seed, 1u);
  EXPECT_EQ(s.labels.visibility.model, VisibilityModel::Rays);
  EXPECT_TRUE(s.labels.visibility.occlusion);
  EXPECT_EQ(s.labels.visibility.rays, kernels::kDefaultRayCount);
  EXPECT_FALSE(s.labels.resolution.has_value());
  EXPECT_EQ(describeStudy(s),
            "a: manipulation_1.yaml arm_torso, rays 1024, occlusion on, 7 weights x 100 queries");
}

TEST(Experiment, StudiesMergeFieldByFieldOverDefaults) {
  TempDir dir;
  const std::string s1 = scene1();
  const Experiment e = loadExperiment(dir.write("e.yaml", R"(name: merge
defaults:
  weights: [1, 3]
  queries: 20
  seed: 5
  roadmap: {vertices: 500, seed: 9}
  labels: {model: rays, occlusion: off, rays: 2048, resolution: 0.1}
studies:
  - name: inherits
    scene: )" + s1 + R"(
    group: arm_torso
  - name: overrides
    title: "every field, \"quoted\""
    scene: )" + s1 + R"(
    group: arm_torso
    weights: [-4]
    queries: 1
    seed: 0
    roadmap: {seed: 2}
    labels: {model: analytic}
  - name: Mixed-Case_2
    scene: )" + s1 + R"(
    group: arm_torso
    roadmap: {vertices: 2}
    labels: {occlusion: true, rays: 1, resolution: 0.01}
)"));
  ASSERT_EQ(e.studies.size(), 3u);
  const Study& a = e.studies[0];
  EXPECT_EQ(a.line, 9u);
  EXPECT_EQ(a.weights, (std::vector<double>{1, 3}));
  EXPECT_EQ(a.queries, 20u);
  EXPECT_EQ(a.seed, 5u);
  EXPECT_EQ(a.roadmap.vertices, std::optional<std::size_t>(500));
  EXPECT_EQ(a.roadmap.seed, 9u);
  EXPECT_EQ(a.labels.visibility.model, VisibilityModel::Rays);
  EXPECT_FALSE(a.labels.visibility.occlusion);
  EXPECT_EQ(a.labels.visibility.rays, 2048u);
  EXPECT_EQ(a.labels.resolution, std::optional<double>(0.1));

  const Study& b = e.studies[1];
  EXPECT_EQ(b.line, 12u);
  EXPECT_EQ(b.title, "every field, \"quoted\"");
  EXPECT_EQ(b.weights, (std::vector<double>{-4}));  // a list replaces, it does not merge
  EXPECT_EQ(b.queries, 1u);
  EXPECT_EQ(b.seed, 0u);
  EXPECT_EQ(b.roadmap.vertices, std::optional<std::size_t>(500));  // kept
  EXPECT_EQ(b.roadmap.seed, 2u);
  EXPECT_EQ(b.labels.visibility.model, VisibilityModel::Analytic);
  EXPECT_FALSE(b.labels.visibility.occlusion);                 // kept
  EXPECT_EQ(b.labels.visibility.rays, 2048u);                  // kept (irrelevant to analytic)
  EXPECT_EQ(b.labels.resolution, std::optional<double>(0.1));  // kept
  EXPECT_EQ(describeStudy(b),
            "overrides: manipulation_1.yaml arm_torso, analytic, 1 weight x 1 query");

  const Study& c = e.studies[2];
  EXPECT_EQ(c.name, "Mixed-Case_2");
  EXPECT_EQ(c.roadmap.vertices, std::optional<std::size_t>(2));
  EXPECT_EQ(c.roadmap.seed, 9u);
  EXPECT_EQ(c.labels.visibility.model, VisibilityModel::Rays);
  EXPECT_TRUE(c.labels.visibility.occlusion);
  EXPECT_EQ(c.labels.visibility.rays, 1u);
  EXPECT_EQ(c.labels.resolution, std::optional<double>(0.01));
  EXPECT_EQ(describeStudy(c),
            "Mixed-Case_2: manipulation_1.yaml arm_torso, rays 1, occlusion on, 2 weights x 20 "
            "queries");
}

TEST(Experiment, OcclusionTakesTrueFalseAndOnOff) {
  TempDir dir;
  const std::pair<const char*, bool> cases[] = {{"true", true}, {"false", false}, {"on", true},
                                                {"off", false}, {"On", true},     {"OFF", false},
                                                {"'on'", true}};
  for (const auto& [word, expected] : cases) {
    SCOPED_TRACE(word);
    const auto file =
        dir.write("e.yaml", oneStudy(std::string("    labels: {occlusion: ") + word + "}\n"));
    EXPECT_EQ(loadExperiment(file).studies[0].labels.visibility.occlusion, expected);
  }
}

TEST(Experiment, SceneIsRelativeToTheExperimentFile) {
  TempDir dir;
  dir.write("scenes/room.yaml", "groups: [arm_torso, base_head]\n");
  const auto file = dir.write("experiments/e.yaml", R"(name: rel
studies:
  - {name: a, scene: ../scenes/room.yaml, group: base_head}
)");
  const Experiment e = loadExperiment(file);
  EXPECT_EQ(e.studies[0].scene, (dir.path() / "scenes" / "room.yaml").lexically_normal());
  EXPECT_EQ(e.studies[0].group, "base_head");
}

TEST(Experiment, BadStructureNamesFileLineAndField) {
  TempDir dir;
  test::expectInputError([&] { loadExperiment(dir / "none.yaml"); }, {"none.yaml", "cannot read"});
  expectError(dir, "name: t\nstudies: [\n", 3, {"malformed YAML"});
  expectError(dir, "- a\n- b\n", 1, {"(top level): expected a map"});
  expectError(
      dir, oneStudy() + "study: []\n", 6,
      {"study: unknown field", "expected one of: name, allow_large, intervals, defaults, studies"});
  expectError(dir, "name: t\ndefaults:\n  querries: 5\n" + oneStudy().substr(8), 3,
              {"defaults.querries: unknown field", "weights, queries, seed, roadmap, labels"});
  expectError(dir, oneStudy("    sceen: x.yaml\n"), 6,
              {"studies[0].sceen: unknown field", "name, title, scene, group"});
  expectError(dir, oneStudy("    labels: {model: rays, ray: 5}\n"), 6,
              {"studies[0].labels.ray: unknown field", "model, occlusion, rays, resolution"});
  expectError(dir, oneStudy("    roadmap: {vertex: 5}\n"), 6,
              {"studies[0].roadmap.vertex: unknown field", "vertices, seed"});
  expectError(dir, "name: t\ndefaults:\n  labels: {occlusions: on}\n" + oneStudy().substr(8), 3,
              {"defaults.labels.occlusions: unknown field"});
  expectError(dir, oneStudy("    labels: analytic\n"), 6, {"studies[0].labels: expected a map"});

  expectError(dir, "studies: []\n", 1, {"(top level): missing required field 'name'"});
  expectError(dir, "name: t\n", 1, {"missing required field 'studies'"});
  expectError(dir, "name: t\nstudies: []\n", 2, {"studies: list at least one study"});
  expectError(dir, "name: t\nstudies: {name: a}\n", 2, {"studies: expected a list"});
  expectError(dir, "name: t\nstudies:\n  - {scene: " + scene1() + ", group: arm_torso}\n", 3,
              {"studies[0]: missing required field 'name'"});
  expectError(dir, "name: t\nstudies:\n  - {name: a, group: arm_torso}\n", 3,
              {"studies[0]: missing required field 'scene'"});
  expectError(dir, "name: t\nstudies:\n  - {name: a, scene: " + scene1() + "}\n", 3,
              {"studies[0]: missing required field 'group'"});
}

TEST(Experiment, BadNamesAreRefused) {
  TempDir dir;
  expectError(dir, "name: my paper\n" + oneStudy().substr(8), 1,
              {"name: 'my paper' is not a valid name", "letters, digits, '_' and '-'"});
  expectError(
      dir, "name: t\nstudies:\n  - name: a/b\n    scene: " + scene1() + "\n    group: arm_torso\n",
      3, {"studies[0].name: 'a/b' is not a valid name"});
  expectError(dir, "name: t\nstudies:\n  - {name: '', scene: " + scene1() + ", group: arm_torso}\n",
              3, {"studies[0].name: '' is not a valid name"});
  expectError(dir,
              oneStudy("  - name: b\n    scene: " + scene1() +
                       "\n    group: arm_torso\n  - name: a\n    scene: " + scene1() +
                       "\n    group: arm_torso\n"),
              9, {"studies[2].name: the name 'a' is already used by studies[0] (line 3)"});
}

TEST(Experiment, BadValuesAreRefused) {
  TempDir dir;
  expectError(dir, oneStudy("    weights: []\n"), 6,
              {"studies[0].weights: list at least one privacy weight"});
  expectError(dir, oneStudy("    weights: 5\n"), 6, {"studies[0].weights: expected a list"});
  expectError(
      dir, oneStudy("    weights: [1, 0.5]\n"), 6,
      {"studies[0].weights[1]: privacy weight 0.5 is not allowed", "|w| must be at least 1"});
  expectError(dir, oneStudy("    weights: [1, -0.99]\n"), 6,
              {"studies[0].weights[1]: privacy weight -0.99 is not allowed"});
  expectError(dir, oneStudy("    weights: [1, 2, 2.0]\n"), 6,
              {"studies[0].weights[2]: privacy weight 2 is listed twice"});
  expectError(dir, oneStudy("    weights: [1, two]\n"), 6,
              {"studies[0].weights[1]: expected a number"});
  expectError(dir, "name: t\ndefaults:\n  weights: [1, .inf]\n" + oneStudy().substr(8), 3,
              {"defaults.weights[1]: expected a finite number"});
  expectError(dir, oneStudy("    queries: 0\n"), 6,
              {"studies[0].queries: must be at least 1, found 0"});
  expectError(dir, oneStudy("    queries: 2.5\n"), 6,
              {"studies[0].queries: expected a whole number"});
  expectError(dir, oneStudy("    seed: -1\n"), 6, {"studies[0].seed: must not be negative"});
  expectError(dir, oneStudy("    roadmap: {vertices: 1}\n"), 6,
              {"studies[0].roadmap.vertices: must be at least 2, found 1"});
  expectError(dir, oneStudy("    roadmap: {seed: -3}\n"), 6,
              {"studies[0].roadmap.seed: must not be negative"});
  expectError(dir, oneStudy("    labels: {rays: 0}\n"), 6,
              {"studies[0].labels.rays: must be at least 1, found 0"});
  expectError(dir, oneStudy("    labels: {resolution: -1}\n"), 6,
              {"studies[0].labels.resolution: must be a finite number greater than 0, found -1"});
  expectError(dir, oneStudy("    labels: {resolution: 0}\n"), 6,
              {"studies[0].labels.resolution: must be a finite number greater than 0"});
  expectError(dir, oneStudy("    labels: {model: cone}\n"), 6,
              {"studies[0].labels.model: unknown model 'cone' (expected rays or analytic)"});
  expectError(dir, oneStudy("    labels: {occlusion: maybe}\n"), 6,
              {"studies[0].labels.occlusion: expected true or false (or on/off), found 'maybe'"});
  expectError(dir, oneStudy("    labels: {occlusion: [on]}\n"), 6,
              {"studies[0].labels.occlusion: expected true or false (or on/off)"});
  expectError(dir, "name: t\ndefaults:\n  labels:\n    rays: 0\n" + oneStudy().substr(8), 4,
              {"defaults.labels.rays: must be at least 1"});
}

TEST(Experiment, WorkSizesOverTheLimitsAreRefusedWithTheirFileLineAndField) {
  TempDir dir;
  const std::string lift = "add 'allow_large: true' at the top of the experiment file";
  expectError(dir, oneStudy("    roadmap: {vertices: 1e12}\n"), 6,
              {"studies[0].roadmap.vertices: 1000000000000 vertices is more than privmap can "
               "hold (at most 4294967295)"});
  expectError(dir, oneStudy("    roadmap: {vertices: 1000000}\n"), 6,
              {"studies[0].roadmap.vertices: 1000000 vertices is more than the default limit "
               "of 200000",
               lift});
  expectError(dir, oneStudy("    queries: 1e11\n"), 6,
              {"studies[0].queries: 100000000000 queries is more than privmap can hold"});
  expectError(dir, oneStudy("    labels: {rays: 100000000}\n"), 6,
              {"studies[0].labels.rays: 100000000 rays is more than privmap can hold"});
  expectError(dir, oneStudy("    labels: {rays: 20000}\n"), 6, {"default limit of 16384", lift});
  // allow_large lifts the default limits, not the hard ones.
  const auto lifted =
      dir.write("lifted.yaml", "allow_large: true\n" + oneStudy("    labels: {rays: 20000}\n"));
  EXPECT_EQ(loadExperiment(lifted).studies[0].labels.visibility.rays, 20000u);
  EXPECT_TRUE(loadExperiment(lifted).allow_large);
  expectError(dir, "allow_large: true\n" + oneStudy("    queries: 1e11\n"), 7,
              {"more than privmap can hold"});
}

TEST(Experiment, ScenesMustExistAndSetUpTheGroup) {
  TempDir dir;
  expectError(dir,
              "name: t\nstudies:\n  - name: lost\n    scene: gone/missing.yaml\n"
              "    group: arm_torso\n",
              4, {"studies[0].scene: study 'lost': cannot read the scene file", "missing.yaml"});
  dir.write("folder.yaml/keep", "");
  expectError(dir, "name: t\nstudies:\n  - {name: dir, scene: folder.yaml, group: arm_torso}\n", 3,
              {"studies[0].scene: study 'dir'", "folder.yaml"});
  expectError(dir, oneStudy().replace(oneStudy().find("arm_torso"), 9, "base_head"), 5,
              {"studies[0].group: study 'a': the scene manipulation_1.yaml does not set up group "
               "'base_head' (it has: arm_torso)"});
}

TEST(Experiment, CrowdsFileHasOneCrowdStudyOnTheEmptyWorkFloor) {
  const auto file = test::sourceDir() / "experiments" / "crowds.yaml";
  const Experiment e = loadExperiment(file);
  EXPECT_EQ(e.name, "crowds");
  ASSERT_EQ(e.studies.size(), 1u);
  const Study& s = e.studies[0];
  EXPECT_EQ(s.name, "workfloor_crowds");
  EXPECT_FALSE(s.title.empty());
  EXPECT_EQ(s.scene, (test::sourceDir() / "scenes" / "workfloor.yaml").lexically_normal());
  EXPECT_EQ(s.group, "base_head");
  EXPECT_EQ(s.weights, (std::vector<double>{1, 10, -10}));
  EXPECT_EQ(s.queries, 30u);
  EXPECT_EQ(s.seed, 1u);
  EXPECT_FALSE(s.roadmap.vertices.has_value());
  EXPECT_EQ(s.labels.visibility.model, VisibilityModel::Rays);
  EXPECT_TRUE(s.labels.visibility.occlusion);
  EXPECT_EQ(s.labels.visibility.rays, 1024u);
  ASSERT_TRUE(s.crowd.has_value());
  const StudyCrowd& c = *s.crowd;
  EXPECT_EQ(c.sizes, (std::vector<std::size_t>{1, 2, 4, 8, 16, 32}));
  EXPECT_EQ(c.seeds, (std::vector<std::uint64_t>{1, 2, 3}));
  EXPECT_DOUBLE_EQ(c.spec.region.x_min, -3.6);
  EXPECT_DOUBLE_EQ(c.spec.region.x_max, 3.6);
  EXPECT_DOUBLE_EQ(c.spec.region.y_min, -2.6);
  EXPECT_DOUBLE_EQ(c.spec.region.y_max, 2.6);
  EXPECT_DOUBLE_EQ(c.spec.min_spacing, 0.9);
  EXPECT_DOUBLE_EQ(c.spec.height_min, 1.6);
  EXPECT_DOUBLE_EQ(c.spec.height_max, 1.9);
  EXPECT_FALSE(c.spec.face_point.has_value());
  EXPECT_DOUBLE_EQ(c.spec.privacy_radius, 0.4);
  EXPECT_EQ(c.spec.mesh, scenes::shippedHumanMesh());
  EXPECT_EQ(describeStudy(s),
            "workfloor_crowds: workfloor.yaml base_head, crowd of 1-32 people (6 sizes) x 3 seeds, "
            "rays 1024, occlusion on and off, 3 weights x 30 queries");

  // The environment: the work floor of navigation_9 with nobody on it.
  const scenes::Scene scene = scenes::loadScene(s.scene);
  EXPECT_TRUE(scene.humans.empty());
  EXPECT_TRUE(scene.regions.empty());
  EXPECT_FALSE(scene.crowd.has_value());
  EXPECT_EQ(scene.obstacles.size(), 3u);
  EXPECT_EQ(scene.groups, (std::vector<std::string>{"base_head"}));
  ASSERT_TRUE(scene.workspace.has_value());
  EXPECT_DOUBLE_EQ(scene.workspace->x_min, -4.0);
  EXPECT_DOUBLE_EQ(scene.workspace->y_max, 3.0);
  const scenes::Scene nine = scenes::loadScene(test::shippedScene("navigation_9.yaml"));
  EXPECT_EQ(scene.fixed_configuration, nine.fixed_configuration);
  EXPECT_EQ(scene.camera.fov_deg, nine.camera.fov_deg);
  EXPECT_EQ(scene.camera.range, nine.camera.range);
  ASSERT_EQ(nine.obstacles.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(scene.obstacles[i].name, nine.obstacles[i].name);
    EXPECT_EQ(scene.obstacles[i].pose.matrix(), nine.obstacles[i].pose.matrix());
  }

  // Every crowd of the study fits its region, inside the workspace, with its spacing.
  for (const std::size_t n : c.sizes)
    for (const std::uint64_t seed : c.seeds) {
      scenes::CrowdSpec spec = c.spec;
      spec.count = n;
      spec.seed = seed;
      const auto crowd = scenes::generateCrowd(spec, {}, "test");
      ASSERT_EQ(crowd.size(), n);
      for (const auto& h : crowd) {  // 0.4 m from the walls: room for the robot to pass
        const Eigen::Vector3d p = h.pose.translation();
        EXPECT_GE(p.x(), scene.workspace->x_min + 0.4);
        EXPECT_LE(p.x(), scene.workspace->x_max - 0.4);
        EXPECT_GE(p.y(), scene.workspace->y_min + 0.4);
        EXPECT_LE(p.y(), scene.workspace->y_max - 0.4);
      }
    }
}

TEST(Experiment, CrowdBlockTakesTheScenesDefaults) {
  TempDir dir;
  const Experiment e =
      loadExperiment(dir.write("e.yaml", crowdStudy("      sizes: [8, 1, 4]\n" + kRegion)));
  const Study& s = e.studies[0];
  ASSERT_TRUE(s.crowd.has_value());
  const StudyCrowd& c = *s.crowd;
  EXPECT_EQ(c.sizes, (std::vector<std::size_t>{1, 4, 8}));  // sorted
  EXPECT_EQ(c.seeds, (std::vector<std::uint64_t>{1}));
  const scenes::CrowdSpec defaults;
  EXPECT_EQ(c.spec.count, 0u);  // unused: the sizes say
  EXPECT_EQ(c.spec.seed, 1u);   // unused: the seeds say
  EXPECT_DOUBLE_EQ(c.spec.region.x_min, -3.0);
  EXPECT_DOUBLE_EQ(c.spec.region.y_max, 2.0);
  EXPECT_DOUBLE_EQ(c.spec.min_spacing, defaults.min_spacing);
  EXPECT_DOUBLE_EQ(c.spec.height_min, scenes::kShippedHumanHeight);
  EXPECT_DOUBLE_EQ(c.spec.height_max, scenes::kShippedHumanHeight);
  EXPECT_FALSE(c.spec.face_point.has_value());
  EXPECT_DOUBLE_EQ(c.spec.privacy_radius, 0.4);
  EXPECT_EQ(c.spec.mesh, scenes::shippedHumanMesh());
  EXPECT_EQ(s.labels.visibility.model, VisibilityModel::Rays);
  EXPECT_TRUE(s.labels.visibility.occlusion);
  EXPECT_EQ(describeStudy(s),
            "a: workfloor.yaml base_head, crowd of 1-8 people (3 sizes) x 1 seed, rays 1024, "
            "occlusion on and off, 7 weights x 100 queries");

  // A study without a crowd block has none.
  EXPECT_FALSE(loadExperiment(dir.write("plain.yaml", oneStudy())).studies[0].crowd.has_value());
}

TEST(Experiment, CrowdBlockOverridesEveryField) {
  TempDir dir;
  dir.write("people/person.obj", "# any mesh; the scene stage reads it\n");
  const std::string floor = test::shippedScene("workfloor.yaml").string();
  const Experiment e = loadExperiment(dir.write("e.yaml", R"(name: t
defaults:
  labels: {occlusion: off, rays: 256}
studies:
  - name: a
    scene: )" + floor + R"(
    group: base_head
    weights: [2]
    queries: 5
    crowd:
      sizes: [3]
      seeds: [7, 0, 4]
      region: {x: [-3.5, 3.0], y: [-2.0, 2.5]}
      min_spacing: 1.1
      height: 1.8
      facing: [0.5, -1]
      privacy_radius: 0.3
      mesh: people/person.obj
)"));
  const Study& s = e.studies[0];
  ASSERT_TRUE(s.crowd.has_value());
  const StudyCrowd& c = *s.crowd;
  EXPECT_EQ(c.sizes, (std::vector<std::size_t>{3}));
  EXPECT_EQ(c.seeds, (std::vector<std::uint64_t>{7, 0, 4}));  // in file order
  EXPECT_DOUBLE_EQ(c.spec.region.x_min, -3.5);
  EXPECT_DOUBLE_EQ(c.spec.region.x_max, 3.0);
  EXPECT_DOUBLE_EQ(c.spec.region.y_min, -2.0);
  EXPECT_DOUBLE_EQ(c.spec.region.y_max, 2.5);
  EXPECT_DOUBLE_EQ(c.spec.min_spacing, 1.1);
  EXPECT_DOUBLE_EQ(c.spec.height_min, 1.8);
  EXPECT_DOUBLE_EQ(c.spec.height_max, 1.8);
  ASSERT_TRUE(c.spec.face_point.has_value());
  EXPECT_EQ(*c.spec.face_point, Eigen::Vector2d(0.5, -1.0));
  EXPECT_DOUBLE_EQ(c.spec.privacy_radius, 0.3);
  EXPECT_EQ(c.spec.mesh, (dir.path() / "people" / "person.obj").lexically_normal());
  // The defaults' occlusion does not apply: a crowd study labels with occlusion on and off.
  EXPECT_TRUE(s.labels.visibility.occlusion);
  EXPECT_EQ(s.labels.visibility.rays, 256u);
  EXPECT_EQ(describeStudy(s),
            "a: workfloor.yaml base_head, crowd of 3 people x 3 seeds, rays 256, occlusion on and "
            "off, 1 weight x 5 queries");
}

TEST(Experiment, CrowdSeedsAreACountOrAList) {
  TempDir dir;
  const std::pair<const char*, std::vector<std::uint64_t>> cases[] = {
      {"1", {1}}, {"3", {1, 2, 3}}, {"[4, 7]", {4, 7}}, {"[0]", {0}}, {"[9, 2, 5]", {9, 2, 5}}};
  for (const auto& [seeds, expected] : cases) {
    SCOPED_TRACE(seeds);
    const auto file = dir.write(
        "e.yaml",
        crowdStudy("      sizes: [1, 2]\n      seeds: " + std::string(seeds) + "\n" + kRegion));
    EXPECT_EQ(loadExperiment(file).studies[0].crowd->seeds, expected);
  }
  const Study one =
      loadExperiment(dir.write("one.yaml", crowdStudy("      sizes: [1]\n" + kRegion))).studies[0];
  EXPECT_EQ(describeStudy(one),
            "a: workfloor.yaml base_head, crowd of 1 person x 1 seed, rays 1024, occlusion on and "
            "off, 7 weights x 100 queries");
}

TEST(Experiment, BadCrowdBlocksNameFileLineAndField) {
  TempDir dir;
  const std::string sizes = "      sizes: [1, 2]\n";
  expectError(dir, crowdStudy(kRegion), 7, {"studies[0].crowd: missing required field 'sizes'"});
  expectError(dir, crowdStudy(sizes), 7, {"studies[0].crowd: missing required field 'region'"});
  expectError(dir, crowdStudy("      sizes: []\n" + kRegion), 7,
              {"studies[0].crowd.sizes: list at least one crowd size"});
  expectError(dir, crowdStudy("      sizes: 4\n" + kRegion), 7,
              {"studies[0].crowd.sizes: expected a list"});
  expectError(dir, crowdStudy("      sizes: [1, 0]\n" + kRegion), 7,
              {"studies[0].crowd.sizes[1]: must be at least 1, found 0"});
  expectError(dir, crowdStudy("      sizes: [1, -4]\n" + kRegion), 7,
              {"studies[0].crowd.sizes[1]: must be at least 1, found -4"});
  expectError(dir, crowdStudy("      sizes: [1, 2.5]\n" + kRegion), 7,
              {"studies[0].crowd.sizes[1]: expected a whole number"});
  expectError(dir, crowdStudy("      sizes:\n        - 4\n        - 2\n        - 4\n" + kRegion),
              10, {"studies[0].crowd.sizes[2]: crowd size 4 is listed twice"});
  expectError(dir, crowdStudy(sizes + "      seeds: [3, 5, 3]\n" + kRegion), 8,
              {"studies[0].crowd.seeds[2]: seed 3 is listed twice"});
  expectError(dir, crowdStudy(sizes + "      seeds: 0\n" + kRegion), 8,
              {"studies[0].crowd.seeds: must be at least 1, found 0", "seeds 1..n"});
  expectError(dir, crowdStudy(sizes + "      seeds: -2\n" + kRegion), 8,
              {"studies[0].crowd.seeds: must be at least 1, found -2"});
  expectError(dir, crowdStudy(sizes + "      seeds: []\n" + kRegion), 8,
              {"studies[0].crowd.seeds: list at least one seed"});
  expectError(dir, crowdStudy(sizes + "      seeds: [1, -1]\n" + kRegion), 8,
              {"studies[0].crowd.seeds[1]: must not be negative"});
  expectError(dir, crowdStudy(sizes + "      seeds: three\n" + kRegion), 8,
              {"studies[0].crowd.seeds: expected a whole number"});
  expectError(dir, crowdStudy(sizes + kRegion + "      sizez: [4]\n"), 9,
              {"studies[0].crowd.sizez: unknown field (expected one of: region, min_spacing, "
               "height, facing, privacy_radius, mesh, sizes, seeds)"});
  // count and seed are a scene crowd's; a crowd study has sizes and seeds instead.
  expectError(dir, crowdStudy(sizes + kRegion + "      count: 4\n"), 9,
              {"studies[0].crowd.count: unknown field"});
  expectError(dir, crowdStudy(sizes + kRegion + "      seed: 2\n"), 9,
              {"studies[0].crowd.seed: unknown field"});
  expectError(dir,
              "name: t\nstudies:\n  - name: a\n    scene: " +
                  test::shippedScene("workfloor.yaml").string() +
                  "\n    group: base_head\n    crowd: 8\n",
              6, {"studies[0].crowd: expected a map"});
  // The scene's crowd fields, with the scene loader's wording.
  expectError(dir, crowdStudy(sizes + "      region: {x: [3, -3], y: [-2, 2]}\n"), 8,
              {"studies[0].crowd.region.x: expected min < max"});
  expectError(dir, crowdStudy(sizes + "      region: {x: [-3, 3]}\n"), 8,
              {"studies[0].crowd.region: missing required field 'y'"});
  expectError(dir, crowdStudy(sizes + kRegion + "      min_spacing: 0\n"), 9,
              {"studies[0].crowd.min_spacing: must be within [0.1, 100] m, found 0"});
  expectError(dir, crowdStudy(sizes + kRegion + "      height: [1.9, 1.6]\n"), 9,
              {"studies[0].crowd.height: expected min < max"});
  expectError(dir, crowdStudy(sizes + kRegion + "      facing: north\n"), 9,
              {"studies[0].crowd.facing: expected 'random' or a point [x, y] to face"});
  expectError(dir, crowdStudy(sizes + kRegion + "      privacy_radius: -1\n"), 9,
              {"studies[0].crowd.privacy_radius: must be greater than 0"});
  expectError(dir, crowdStudy(sizes + kRegion + "      mesh: gone.obj\n"), 9,
              {"studies[0].crowd.mesh: cannot read mesh file", "gone.obj"});
  // A crowd the region cannot hold fails at its size, naming the seed.
  expectError(dir,
              crowdStudy("      sizes: [2, 50]\n      seeds: 2\n" +
                         std::string("      region: {x: [0, 2], y: [0, 2]}\n")),
              7, {"studies[0].crowd.sizes[1]: seed 1: cannot place 50 people", "at most 13 fit"});
  // Crowds are not defaults.
  expectError(dir, "name: t\ndefaults:\n  crowd: {sizes: [1]}\n" + oneStudy().substr(8), 3,
              {"defaults.crowd: unknown field"});
}

TEST(Experiment, CrowdStudiesLabelWithRaysAndBothOcclusions) {
  TempDir dir;
  const std::string crowd = "      sizes: [1, 2]\n" + kRegion;
  expectError(dir, crowdStudy(crowd, "    labels: {model: analytic}\n"), 9,
              {"studies[0].labels.model: a crowd study labels with occlusion on and off",
               "rays model, not analytic"});
  // The analytic model from the defaults: named at the study's crowd.
  std::string from_defaults = crowdStudy(crowd);
  from_defaults.insert(from_defaults.find("studies:"), "defaults:\n  labels: {model: analytic}\n");
  expectError(dir, from_defaults, 9,
              {"studies[0].crowd: a crowd study labels with occlusion on and off, so with the "
               "rays model, not the analytic of defaults.labels.model"});
  // ... which the study may override.
  EXPECT_EQ(loadExperiment(dir.write("ok.yaml", from_defaults + "    labels: {model: rays}\n"))
                .studies[0]
                .labels.visibility.model,
            VisibilityModel::Rays);
  for (const char* occlusion : {"on", "off", "true"}) {
    SCOPED_TRACE(occlusion);
    expectError(
        dir,
        crowdStudy(crowd, "    labels: {rays: 64, occlusion: " + std::string(occlusion) + "}\n"), 9,
        {"studies[0].labels.occlusion: a crowd study labels with occlusion on and off"});
  }
}

TEST(Experiment, CrowdStudysSceneHasNoCrowdOfItsOwn) {
  TempDir dir;
  dir.write("scenes/busy.yaml",
            "groups: [base_head]\ncrowd: {count: 3, region: {x: [-1, 1], y: [-1, 1]}}\n");
  expectError(dir, R"(name: t
studies:
  - name: a
    scene: scenes/busy.yaml
    group: base_head
    crowd: {sizes: [1], region: {x: [-1, 1], y: [-1, 1]}}
)",
              6, {"studies[0].crowd: study 'a': the scene busy.yaml has a crowd of its own"});
  // Without a crowd study the same scene is fine.
  EXPECT_NO_THROW(loadExperiment(dir.write("plain.yaml", R"(name: t
studies:
  - {name: a, scene: scenes/busy.yaml, group: base_head}
)")));
}

}  // namespace
}  // namespace privmap::batch

namespace privmap::batch {
namespace {

TEST(Experiment, ReplicatesMergeOverDefaultsAndNameTheirSeeds) {
  TempDir dir;
  const auto file = dir.write("r.yaml",
                              "name: t\nintervals: {resamples: 500, confidence: 0.9, seed: 7}\n"
                              "defaults:\n  replicates: {roadmaps: 5, queries: 3}\nstudies:\n"
                              "  - name: a\n    scene: " +
                                  scene1() +
                                  "\n    group: arm_torso\n"
                                  "  - name: b\n    scene: " +
                                  scene1() +
                                  "\n    group: arm_torso\n"
                                  "    replicates: {queries: 1}\n");
  const Experiment e = loadExperiment(file);
  EXPECT_EQ(e.intervals.resamples, 500u);
  EXPECT_DOUBLE_EQ(e.intervals.confidence, 0.9);
  EXPECT_EQ(e.intervals.seed, 7u);
  EXPECT_EQ(e.studies[0].replicates.roadmaps, 5u);
  EXPECT_EQ(e.studies[0].replicates.queries, 3u);
  EXPECT_EQ(e.studies[1].replicates.roadmaps, 5u);  // merged field by field
  EXPECT_EQ(e.studies[1].replicates.queries, 1u);
  EXPECT_EQ(describeStudy(e.studies[0]),
            "a: manipulation_1.yaml arm_torso, rays 1024, occlusion on, 7 weights x 100 queries "
            "x 5 roadmaps x 3 query seeds");
  // Without replicates: one of each, and the description is as before.
  const Experiment plain = loadExperiment(dir.write("p.yaml", oneStudy()));
  EXPECT_EQ(plain.studies[0].replicates.count(), 1u);
  EXPECT_EQ(plain.intervals.resamples, 2000u);
  EXPECT_EQ(describeStudy(plain.studies[0]).find("roadmaps"), std::string::npos);
}

TEST(Experiment, BadReplicatesAndIntervalsNameFileLineAndField) {
  TempDir dir;
  expectError(dir, oneStudy("    replicates: {roadmaps: 0}\n"), 6,
              {"studies[0].replicates.roadmaps: must be at least 1, found 0"});
  expectError(dir, oneStudy("    replicates: {queries: 101}\n"), 6,
              {"studies[0].replicates.queries: must be at most 100, found 101"});
  expectError(dir, oneStudy("    replicates: {seeds: 2}\n"), 6, {"studies[0].replicates", "seeds"});
  expectError(dir, "name: t\ndefaults:\n  replicates: {roadmaps: -1}\nstudies:\n  - name: a\n", 3,
              {"defaults.replicates.roadmaps: must be at least 1"});
  expectError(dir, "name: t\nintervals: {confidence: 1.5}\n" + oneStudy().substr(8), 2,
              {"intervals.confidence: must be in [0.5, 1), found 1.5"});
  expectError(dir, "name: t\nintervals: {resamples: 10}\n" + oneStudy().substr(8), 2,
              {"intervals.resamples: must be at least 100, found 10"});
  expectError(dir, crowdStudy("      sizes: [1]\n" + kRegion, "    replicates: {roadmaps: 2}\n"), 9,
              {"studies[0].replicates: a crowd study's replicates are its crowd seeds"});
}

}  // namespace
}  // namespace privmap::batch
