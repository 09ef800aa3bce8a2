// The experiment file of `privmap run`: the shipped paper.yaml, defaults and per-field merging,
// and a one-line error naming file, line and field for every bad input.

#include "privmap/batch/experiment.hpp"

#include <gtest/gtest.h>

#include <initializer_list>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "../test_support.hpp"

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
    EXPECT_GT(s.line, previous_line);
    previous_line = s.line;
  }
  EXPECT_EQ(
      describeStudy(e.studies[0]),
      "manipulation_1_cone: manipulation_1.yaml arm_torso, analytic, 7 weights x 100 queries");
  EXPECT_EQ(describeStudy(e.studies[5]),
            "navigation_9_rays: navigation_9.yaml base_head, rays 1024, occlusion on, 7 weights x "
            "100 queries");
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
  expectError(dir, oneStudy() + "study: []\n", 6,
              {"study: unknown field", "expected one of: name, defaults, studies"});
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
              {"studies[0].labels.resolution: must be greater than 0, found -1"});
  expectError(dir, oneStudy("    labels: {resolution: 0}\n"), 6,
              {"studies[0].labels.resolution: must be greater than 0"});
  expectError(dir, oneStudy("    labels: {model: cone}\n"), 6,
              {"studies[0].labels.model: unknown model 'cone' (expected rays or analytic)"});
  expectError(dir, oneStudy("    labels: {occlusion: maybe}\n"), 6,
              {"studies[0].labels.occlusion: expected true or false (or on/off), found 'maybe'"});
  expectError(dir, oneStudy("    labels: {occlusion: [on]}\n"), 6,
              {"studies[0].labels.occlusion: expected true or false (or on/off)"});
  expectError(dir, "name: t\ndefaults:\n  labels:\n    rays: 0\n" + oneStudy().substr(8), 4,
              {"defaults.labels.rays: must be at least 1"});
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

}  // namespace
}  // namespace privmap::batch
