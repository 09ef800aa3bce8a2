// The workflow library (batch/workflow): the plan of an experiment's stages and shards, stages
// run one at a time into a run folder, crowd studies in shards merged into the bytes of the
// whole study, and the refusals: a bad experiment at plan time, a stage whose inputs are not in
// the cache, a shard of another experiment. Snakemake and Slurm themselves are tested by
// snakemake_test.sh.

#include <gtest/gtest.h>

#include <filesystem>
#include <set>
#include <sstream>
#include <string>

#include "../batch/command_runner.hpp"
#include "../test_support.hpp"
#include "privmap/experiment/run_command.hpp"
#include "privmap/experiment/run_stage.hpp"
#include "privmap/foundation/input_error.hpp"
#include "privmap/scenes/data_dir.hpp"
#include "privmap/workflow/workflow_plan.hpp"
#include "privmap/workflow/workflow_stage.hpp"

namespace privmap::workflow {
namespace {

namespace fs = std::filesystem;

/// A crowd study on the work floor; `extra` adds fields to the study.
std::string crowdStudy(const std::string& seeds, const std::string& weights = "[1, 10]") {
  return "  - name: floor\n"
         "    scene: " +
         (scenes::dataDirectory() / "workfloor.yaml").string() +
         "\n"
         "    group: base_head\n"
         "    weights: " +
         weights +
         "\n"
         "    queries: 3\n"
         "    roadmap: {vertices: 80}\n"
         "    crowd: {sizes: [1, 3], seeds: " +
         seeds + ", region: {x: [-3, 3], y: [-2, 2]}}\n";
}

/// Two weight studies on the tiny scene (one roadmap between them) and a crowd study.
fs::path writeMini(const test::TempDir& dir, const std::string& rays_weights = "[1, 5, -5]") {
  dir.write("tiny.yaml", test::readAll(test::testData() / "tiny_scene.yaml"));
  for (const char* f : {"two_link.yaml", "two_link.urdf"})
    if (!fs::exists(dir / f)) fs::copy(test::testData() / f, dir / f);
  return dir.write("mini.yaml",
                   "name: mini\n"
                   "defaults: {queries: 10, roadmap: {vertices: 150}}\n"
                   "studies:\n"
                   "  - {name: arm_cone, scene: tiny.yaml, group: arm, labels: {model: analytic}}\n"
                   "  - {name: arm_rays, scene: tiny.yaml, group: arm, weights: " +
                       rays_weights + "}\n" + crowdStudy("3"));
}

std::set<std::string> ids(const batch::RunPlan& plan) {
  std::set<std::string> s;
  for (const batch::RunStage& stage : plan.stages) s.insert(stage.id);
  return s;
}

/// Runs every stage of the plan in its order, in this process.
void runAllStages(const WorkflowPlan& plan) {
  for (const WorkflowStage& stage : plan.stages) {
    batch::RunOptions options;
    options.plots = false;
    options.command = "privmap stage " + stage.id;
    std::ostringstream out, log;
    runWorkflowStage(plan, stage.id, options, out, log);
  }
}

/// A stage refused as privmap refuses: status 1, nothing on stdout, and after the lines of the
/// stages it read, one "privmap: error: " line holding `fragment`.
void expectStageRefused(const test::CommandRun& run, const std::string& fragment) {
  EXPECT_EQ(run.status, 1) << run.err;
  EXPECT_TRUE(run.out.empty()) << run.out;
  const std::size_t last = run.err.rfind('\n', run.err.size() - 2);
  const std::string line = run.err.substr(last == std::string::npos ? 0 : last + 1);
  EXPECT_EQ(line.rfind("privmap: error: ", 0), 0u) << run.err;
  EXPECT_NE(line.find(fragment), std::string::npos) << run.err;
}

WorkflowPlan prepare(const fs::path& experiment, const fs::path& output, std::size_t shards,
                     std::size_t sweep_shards = 1) {
  batch::RunOptions options;
  options.experiment = experiment;
  options.output = output;
  const fs::path root = batch::prepareRunFolder(options);
  return makeWorkflowPlan(batch::planRun(experiment), experiment, root, {shards, sweep_shards});
}

TEST(ShardSeeds, ContiguousBalancedAndCoveringEverySeedOnce) {
  const std::vector<std::uint64_t> seeds{1, 2, 3, 4, 5, 6, 7};
  for (std::size_t shards = 1; shards <= seeds.size(); ++shards) {
    std::vector<std::uint64_t> all;
    for (std::size_t j = 0; j < shards; ++j) {
      const auto part = shardSeeds(seeds, j, shards);
      EXPECT_GE(part.size(), seeds.size() / shards);
      EXPECT_LE(part.size(), seeds.size() / shards + 1);
      all.insert(all.end(), part.begin(), part.end());
    }
    EXPECT_EQ(all, seeds) << shards << " shards";
  }
}

TEST(WorkflowPlan, StagesSharedBetweenStudiesShardedAndInOrder) {
  test::TempDir dir;
  const fs::path experiment = writeMini(dir);
  const batch::RunPlan run = batch::planRun(experiment);
  // One roadmap for both tiny studies, one for the floor; a labelling per tiny study.
  std::map<batch::RunStageKind, int> kinds;
  for (const batch::RunStage& s : run.stages) ++kinds[s.kind];
  EXPECT_EQ(kinds[batch::RunStageKind::roadmap], 2);
  EXPECT_EQ(kinds[batch::RunStageKind::labels], 2);
  EXPECT_EQ(kinds[batch::RunStageKind::sweep], 2);
  EXPECT_EQ(kinds[batch::RunStageKind::crowd], 1);

  const WorkflowPlan plan = makeWorkflowPlan(run, experiment, dir / "out", {2});
  ASSERT_EQ(plan.stages.size(), 10u);  // 7 run stages, a second shard, the report
  EXPECT_EQ(plan.stages.back().id, kReportStage);
  EXPECT_EQ(plan.stages.back().needs.size(), 7u);  // every stage but the shards
  std::set<std::string> before;
  std::vector<std::uint64_t> sharded;
  for (const WorkflowStage& s : plan.stages) {
    for (const std::string& need : s.needs) EXPECT_TRUE(before.count(need)) << s.id << " " << need;
    EXPECT_TRUE(before.insert(s.id).second) << "repeated id " << s.id;
    if (s.rule == "crowd_shard") sharded.insert(sharded.end(), s.seeds.begin(), s.seeds.end());
  }
  EXPECT_EQ(sharded, (std::vector<std::uint64_t>{1, 2, 3}));

  // plan.json reads back as written.
  const fs::path file = dir / "plan.json";
  dir.write("plan.json", planJson(plan).dump(1));
  const WorkflowPlan back = readPlan(file);
  EXPECT_EQ(planJson(back), planJson(plan));
  EXPECT_TRUE(back.experiment.is_absolute());
  // More shards than seeds: one per seed; weight studies in query ranges.
  EXPECT_EQ(makeWorkflowPlan(run, experiment, dir / "out", {50}).stages.size(), 11u);
  const WorkflowPlan by_query = makeWorkflowPlan(run, experiment, dir / "out", {2, 4});
  EXPECT_EQ(by_query.stages.size(), 18u);  // each sweep: 4 shards and a merge
  std::size_t next = 0;
  for (const WorkflowStage& s : by_query.stages)
    if (s.rule == "sweep_shard") {
      EXPECT_EQ(s.first_query, next % 10) << s.id;
      EXPECT_EQ(s.queries, s.shard < 2 ? 3u : 2u) << s.id;  // 10 queries: 3, 3, 2, 2
      next = (next + s.queries) % 10;
    }
  EXPECT_EQ(planJson(readPlan(dir.write("q.json", planJson(by_query).dump()))), planJson(by_query));
}

TEST(WorkflowPlan, AnIdChangesExactlyWhenItsStageMayCompute) {
  test::TempDir a, b;
  const std::set<std::string> first = ids(batch::planRun(writeMini(a)));
  const std::set<std::string> second = ids(batch::planRun(writeMini(b, "[1, 5, -10]")));
  std::vector<std::string> only_first, only_second;
  std::set_difference(first.begin(), first.end(), second.begin(), second.end(),
                      std::back_inserter(only_first));
  std::set_difference(second.begin(), second.end(), first.begin(), first.end(),
                      std::back_inserter(only_second));
  // A weight changed: roadmaps and labels keep their ids; the studies of the changed file
  // are replanned (their stages find unchanged results cached).
  for (const auto* changed : {&only_first, &only_second}) {
    EXPECT_EQ(changed->size(), 3u);
    for (const std::string& id : *changed)
      EXPECT_TRUE(id.starts_with("sweep-") || id.starts_with("crowd-")) << id;
  }
}

TEST(WorkflowStages, OneAtATimeGiveTheBytesOfPrivmapRunShardsMergedAndAllCachedAgain) {
  test::TempDir dir;
  const fs::path experiment = writeMini(dir);
  batch::RunOptions whole;
  whole.experiment = experiment;
  whole.output = dir / "whole";
  whole.plots = false;
  std::ostringstream out, log;
  batch::runExperiment(whole, out, log);

  // The crowd study in 2 shards by seed, each weight study in 3 by query.
  const WorkflowPlan plan = prepare(experiment, dir / "staged", 2, 3);
  ASSERT_EQ(plan.stages.size(), 16u);
  runAllStages(plan);
  for (const char* study : {"arm_cone", "arm_rays", "floor"})
    for (const char* file : {"runs.csv", "summary.json"})
      EXPECT_EQ(test::readAll(dir / "staged/studies" / study / file),
                test::readAll(dir / "whole/studies" / study / file))
          << study << "/" << file;
  for (const auto& entry : fs::directory_iterator(dir / "whole/studies/floor/labels"))
    EXPECT_EQ(test::readAll(dir / "staged/studies/floor/labels" / entry.path().filename()),
              test::readAll(entry.path()))
        << entry.path().filename();
  // The report found every stage cached; so does every stage run again.
  const std::string receipt =
      test::readAll(dir / "staged/workflow" / receiptPath(plan.stages.back()));
  EXPECT_NE(receipt.find("\"cached\": true"), std::string::npos) << receipt;
  for (const WorkflowStage& s : plan.stages) {
    if (s.rule == "report") continue;
    std::ostringstream again_out, again_log;
    runWorkflowStage(plan, s.id, {}, again_out, again_log);
    EXPECT_NE(again_log.str().find("cached"), std::string::npos) << s.id << again_log.str();
  }
}

TEST(WorkflowRefusals, ABadExperimentFailsAtPlanTimeWithOneLineAndNoFolder) {
  test::TempDir dir;
  dir.write("bad.yaml", "name: bad\nstudies:\n  - {name: x, scene: nowhere.yaml, group: arm}\n");
  const auto run =
      test::privmap("plan " + (dir / "bad.yaml").string() + " -o " + (dir / "out").string());
  test::expectCleanFailure(run, "bad.yaml:3: studies[0].scene", 1);
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST(WorkflowRefusals, AStageWhoseInputsAreNotInTheCacheIsRefused) {
  test::TempDir dir;
  const WorkflowPlan plan = prepare(writeMini(dir), dir / "out", 2);
  const WorkflowStage* sweep = nullptr;
  for (const WorkflowStage& s : plan.stages)
    if (s.rule == "sweep") sweep = &s;
  ASSERT_NE(sweep, nullptr);
  dir.write("out/workflow/plan.json", planJson(plan).dump());
  const auto run =
      test::privmap("stage " + (dir / "out/workflow/plan.json").string() + " " + sweep->id);
  test::expectCleanFailure(run, "which is not in the cache", 1);
  EXPECT_FALSE(fs::exists(dir / "out/workflow/stages/sweep"));
  test::expectCleanFailure(
      test::privmap("stage " + (dir / "out/workflow/plan.json").string() + " no-such-stage"),
      "'no-such-stage' is not a stage", 1);
}

TEST(WorkflowRefusals, TheMergeRefusesAShardOfAnotherExperiment) {
  test::TempDir dir;
  const auto write = [&](const std::string& name, const std::string& weights) {
    return dir.write(name + ".yaml", "name: " + name + "\nstudies:\n" + crowdStudy("2", weights));
  };
  const WorkflowPlan ours = prepare(write("ours", "[1, 10]"), dir / "ours", 2);
  const WorkflowPlan theirs = prepare(write("theirs", "[1, -10]"), dir / "theirs", 2);
  runAllStages(theirs);
  // Our shards, the second one swapped for theirs.
  for (const WorkflowStage& s : ours.stages)
    if (s.rule == "roadmap" || s.rule == "crowd_shard") {
      std::ostringstream out, log;
      runWorkflowStage(ours, s.id, {}, out, log);
    }
  const auto shardFolder = [](const fs::path& root) {
    for (const auto& study : fs::directory_iterator(root / "cache/crowd-shards"))
      return study.path() / "shard-2-of-2";
    return fs::path();
  };
  fs::remove_all(shardFolder(dir / "ours"));
  fs::copy(shardFolder(dir / "theirs"), shardFolder(dir / "ours"), fs::copy_options::recursive);
  dir.write("ours/workflow/plan.json", planJson(ours).dump());
  const WorkflowStage* merge = nullptr;
  for (const WorkflowStage& s : ours.stages)
    if (s.rule == "crowd_merge") merge = &s;
  ASSERT_NE(merge, nullptr);
  const auto run =
      test::privmap("stage " + (dir / "ours/workflow/plan.json").string() + " " + merge->id);
  expectStageRefused(run,
                     "shard-2-of-2/manifest.json: study_inputs_hash: a shard of study "
                     "'floor' of other inputs");
  EXPECT_TRUE(fs::is_empty(dir / "ours/cache/crowds"));
  EXPECT_FALSE(fs::exists(dir / "ours/workflow/stages/crowd_merge"));
}

}  // namespace
}  // namespace privmap::workflow
