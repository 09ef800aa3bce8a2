// `privmap run` with replicates: every roadmap seed x query seed an ordinary cached sweep, the
// pooled folder (runs.csv with the replicate seeds as columns, summary.json with two-level
// intervals), replicates added reusing what exists, the same bytes on 1 and 2 threads, and the
// report's intervals, verdicts and paired comparisons.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "../test_support.hpp"
#include "privmap/experiment/run_command.hpp"

namespace privmap::batch {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

/// The tiny scene and two studies over its arm (cone and rays), with `replicates` in defaults
/// (empty: none).
struct ReplicatedExperiment {
  test::TempDir dir;
  fs::path experiment;

  explicit ReplicatedExperiment(const std::string& replicates) {
    dir.write("tiny.yaml", test::readAll(test::testData() / "tiny_scene.yaml"));
    fs::copy(test::testData() / "two_link.yaml", dir / "two_link.yaml");
    fs::copy(test::testData() / "two_link.urdf", dir / "two_link.urdf");
    write(replicates);
  }
  void write(const std::string& replicates) {
    experiment = dir.write("mini.yaml",
                           "name: mini\nintervals: {resamples: 400}\ndefaults:\n  queries: 6\n"
                           "  weights: [1, 2, -2, -5]\n  roadmap: {vertices: 60}\n" +
                               (replicates.empty() ? "" : "  replicates: " + replicates + "\n") +
                               "studies:\n"
                               "  - name: arm_cone\n    scene: tiny.yaml\n    group: arm\n"
                               "    labels: {model: analytic}\n"
                               "  - name: arm_rays\n    scene: tiny.yaml\n    group: arm\n");
  }
  RunSummary run(const fs::path& output, std::size_t threads = 0,
                 std::string* log_text = nullptr) const {
    RunOptions o;
    o.experiment = experiment;
    o.output = output;
    o.threads = threads;
    o.plots = false;
    o.pictures = false;
    o.command = "privmap run mini.yaml";
    std::ostringstream out, log;
    const RunSummary s = runExperiment(o, out, log);
    if (log_text) *log_text = log.str();
    return s;
  }
};

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

TEST(RunReplicates, EveryReplicateIsACachedSweepPooledWithItsSeeds) {
  ReplicatedExperiment m("{roadmaps: 3, queries: 2}");
  const fs::path out = m.dir / "out";
  std::string log;
  const RunSummary first = m.run(out, 0, &log);
  // 3 roadmaps, 6 label files (2 models each), 12 sweeps, 2 pools.
  EXPECT_EQ(first.stages_run, 23u) << log;
  EXPECT_NE(log.find("[replicates] arm_rays: 6 sweeps (3 roadmaps x 2 query seeds), 36 queries"),
            std::string::npos)
      << log;

  const fs::path pool = out / "studies/arm_rays";
  const std::vector<std::string> runs = lines(test::readAll(pool / "runs.csv"));
  ASSERT_EQ(runs.size(), 1u + 6u * 6u * 4u);
  EXPECT_EQ(runs[0].rfind("roadmap_seed,query_seed,query,weight,solved,", 0), 0u) << runs[0];
  std::set<std::string> seeds;
  for (std::size_t i = 1; i < runs.size(); ++i) seeds.insert(runs[i].substr(0, 4));
  EXPECT_EQ(seeds, (std::set<std::string>{"1,1,", "1,2,", "2,1,", "2,2,", "3,1,", "3,2,"}));

  const json summary = json::parse(test::readAll(pool / "summary.json"));
  EXPECT_EQ(summary["roadmap_seeds"], json::array({1, 2, 3}));
  EXPECT_EQ(summary["intervals"]["roadmaps"], 3);
  EXPECT_EQ(summary["intervals"]["resamples"], 400);
  EXPECT_NE(summary["intervals"]["method"].get<std::string>().find("two-level"), std::string::npos);
  for (const json& w : summary["weights"]) {
    EXPECT_EQ(w["queries"], 36);
    const json& ci = w["violation_fraction"]["mean_ci95"];
    ASSERT_TRUE(ci.is_array()) << w.dump();
    EXPECT_LE(ci[0].get<double>(), w["violation_fraction"]["mean"].get<double>());
    EXPECT_GE(ci[1].get<double>(), w["violation_fraction"]["mean"].get<double>());
    EXPECT_EQ(w["per_roadmap_mean"]["violation_fraction"].size(), 3u);
    EXPECT_TRUE(w["variance_split"]["violation_fraction"].contains("roadmap_share"));
  }
  EXPECT_EQ(summary["violating_steps"].size(), 1u);  // -2 -> -5

  // Replicate (0, 0) is the study's own sweep: the same runs.csv as a run without replicates.
  ReplicatedExperiment plain("");
  plain.run(m.dir / "plain");
  const json record = json::parse(test::readAll(out / "run.json"));
  const json& rays = record["studies"][1];
  ASSERT_EQ(rays["replicates"]["sweeps"].size(), 6u);
  const fs::path base = out / rays["replicates"]["sweeps"][0]["file"].get<std::string>();
  EXPECT_EQ(test::readAll(base / "runs.csv"),
            test::readAll(m.dir / "plain/studies/arm_rays/runs.csv"));
  EXPECT_EQ(rays["sweep"]["file"], rays["replicates"]["sweeps"][0]["file"]);

  // Unchanged: everything cached. One more roadmap: only its roadmap, labels, sweeps and the
  // pools run.
  EXPECT_EQ(m.run(out).stages_run, 0u);
  m.write("{roadmaps: 4, queries: 2}");
  const RunSummary more = m.run(out, 0, &log);
  EXPECT_EQ(more.stages_run, 1u + 2u + 4u + 2u) << log;
  EXPECT_EQ(lines(test::readAll(pool / "runs.csv")).size(), 1u + 8u * 6u * 4u);
}

TEST(RunReplicates, SameBytesOnOneAndTwoThreads) {
  ReplicatedExperiment m("{roadmaps: 2, queries: 2}");
  m.run(m.dir / "one", 1);
  m.run(m.dir / "two", 2);
  for (const char* file : {"studies/arm_cone/summary.json", "studies/arm_rays/summary.json",
                           "studies/arm_rays/runs.csv", "comparisons.json"})
    EXPECT_EQ(test::readAll(m.dir / "one" / file), test::readAll(m.dir / "two" / file)) << file;
  // The report, but for its first lines (times, dates).
  const auto body = [](const std::string& report) { return report.substr(report.find("## ")); };
  EXPECT_EQ(body(test::readAll(m.dir / "one/report.md")),
            body(test::readAll(m.dir / "two/report.md")));
}

TEST(RunReplicates, ReportShowsIntervalsVerdictsSpreadAndPairedComparisons) {
  ReplicatedExperiment m("{roadmaps: 2, queries: 1}");
  m.run(m.dir / "out");
  const std::string report = test::readAll(m.dir / "out/report.md");
  for (const char* f :
       {"mean violation fraction | mean length | mean length ratio | violation fraction − "
        "agnostic (paired) | roadmap share of the spread | solved |",
        "two-level percentile bootstrap", "400 resamples",
        "### Roadmap or queries: where the spread comes from",
        "## Paired comparisons on the same queries", "**arm_rays − arm_cone**",
        "(each verdict on the 95% interval"})
    EXPECT_NE(report.find(f), std::string::npos) << f << "\n" << report;
  const bool verdicts = report.find("✅ holds (") != std::string::npos ||
                        report.find("❌ does not hold (") != std::string::npos ||
                        report.find("❔ inconclusive (") != std::string::npos;
  EXPECT_TRUE(verdicts) << report;

  const json comparisons = json::parse(test::readAll(m.dir / "out/comparisons.json"));
  ASSERT_EQ(comparisons.size(), 1u);
  EXPECT_EQ(comparisons[0]["first"], "arm_cone");
  EXPECT_EQ(comparisons[0]["second"], "arm_rays");
  ASSERT_EQ(comparisons[0]["weights"].size(), 4u);
  for (const json& w : comparisons[0]["weights"]) {
    EXPECT_GT(w["violation_fraction"]["pairs"].get<std::size_t>(), 0u);
    EXPECT_LE(w["violation_fraction"]["pairs"].get<std::size_t>(), 12u);  // 2 roadmaps x 6
    EXPECT_TRUE(w["violation_fraction"]["wilcoxon"].contains("p_value"));
  }
}

}  // namespace
}  // namespace privmap::batch
