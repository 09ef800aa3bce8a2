// The in-memory stage API: the calls the command line and the runner share give what the
// commands write, stop when their Progress asks, and limit threads for the call alone.

#include <gtest/gtest.h>
#include <tbb/global_control.h>
#include <tbb/info.h>
#include <tbb/task_arena.h>

#include <atomic>
#include <sstream>

#include "labelled_tiny.hpp"
#include "privmap/cli/sweep_command.hpp"
#include "privmap/labels/label_stage.hpp"
#include "privmap/sweep/sweep_outputs.hpp"
#include "privmap/sweep/sweep_stage.hpp"

namespace privmap::batch {
namespace {

TEST(StageApi, ComputeLabelsGivesTheBytesPrivmapLabelWrites) {
  const test::LabelledTiny t;
  const scenes::LoadedScene scene = scenes::LoadedScene::load(t.scene);
  const roadmap::Roadmap r = roadmap::loadRoadmap(t.roadmap);
  const LabelResult result = computeLabels(scene, r, LabelSettings{});
  EXPECT_EQ(serializeLabels(result.info, result.labels), test::readAll(t.labels));
  EXPECT_EQ(result.stats.edges, r.graph.edgeCount());
}

TEST(StageApi, RunSweepStageGivesTheRunsPrivmapSweepWrites) {
  const test::LabelledTiny t;
  SweepOptions o;
  o.scene = t.scene;
  o.roadmap = t.roadmap;
  o.labels = t.labels;
  o.output = t.dir / "sweep";
  o.queries = 12;
  o.weights = {1, 5, -5};
  std::ostringstream ignored;
  sweepCommand(o, ignored);

  const SweepRun run = runSweepStage(scenes::LoadedScene::load(t.scene),
                                     roadmap::loadRoadmap(t.roadmap), loadLabels(t.labels), o);
  const LabelFile labels = loadLabels(t.labels);
  EXPECT_EQ(runsCsv(run.result, labels.info.regions, labels.info.bundleRays() > 0),
            test::readAll(o.output / "runs.csv"));
  EXPECT_EQ(run.queries.size(), 12u);
}

TEST(StageApi, AStageAskedToStopThrowsCancelledAndReportsNoMoreWork) {
  const test::LabelledTiny t;
  const scenes::LoadedScene scene = scenes::LoadedScene::load(t.scene);
  const roadmap::Roadmap r = roadmap::loadRoadmap(t.roadmap);
  std::atomic<std::uint64_t> advanced{0};
  Progress stop;
  stop.advance = [&](std::uint64_t n) { advanced += n; };
  stop.cancelled = [] { return true; };
  EXPECT_THROW(computeLabels(scene, r, LabelSettings{}, stop), Cancelled);
  EXPECT_LT(advanced.load(), r.graph.edgeCount()) << "stopped after the first chunk";
  EXPECT_THROW(runSweepStage(scene, r, loadLabels(t.labels), SweepSettings{}, stop), Cancelled);
}

TEST(StageApi, ThreadLimitsHoldForTheCallNotTheProcess) {
  const test::LabelledTiny t;
  const scenes::LoadedScene scene = scenes::LoadedScene::load(t.scene);
  const roadmap::Roadmap r = roadmap::loadRoadmap(t.roadmap);
  const auto before =
      tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism);
  LabelSettings one;
  one.threads = 1;
  std::atomic<int> inside{0};
  Progress probe;
  probe.advance = [&](std::uint64_t) { inside = tbb::this_task_arena::max_concurrency(); };
  const LabelResult result = computeLabels(scene, r, one, probe);
  EXPECT_EQ(result.stats.threads, 1u);
  EXPECT_EQ(inside.load(), 1) << "the stage ran in an arena of one thread";
  EXPECT_EQ(tbb::this_task_arena::max_concurrency(), tbb::info::default_concurrency())
      << "the caller's arena is untouched";
  EXPECT_EQ(tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism), before)
      << "no process-wide limit";
}

}  // namespace
}  // namespace privmap::batch
