// `privmap front` and `privmap sweep --from-front`: the folder's files and their consistency,
// the same bytes on any thread count, the sweep reproduced from the hulls, and every refusal.

#include "privmap/cli/front_command.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <sstream>

#include "../test_support.hpp"
#include "labelled_tiny.hpp"
#include "privmap/cli/sweep_command.hpp"
#include "privmap/fronts/front_outputs.hpp"
#include "privmap/fronts/length_budgets.hpp"

namespace privmap::batch {
namespace {

using nlohmann::json;

using Table = test::CsvTable;

FrontOptions frontOptions(const test::LabelledTiny& t, const std::string& out) {
  FrontOptions o;
  o.scene = t.scene;
  o.roadmap = t.roadmap;
  o.labels = t.labels;
  o.output = t.dir / out;
  o.queries = 30;
  o.seed = 4;
  o.full = true;
  o.command = "privmap front (test)";
  return o;
}

FrontRun front(const FrontOptions& o) {
  std::ostringstream ignored;
  return frontCommand(o, ignored);
}

SweepOptions sweepOptions(const test::LabelledTiny& t, const std::string& out) {
  SweepOptions o;
  o.scene = t.scene;
  o.roadmap = t.roadmap;
  o.labels = t.labels;
  o.output = t.dir / out;
  o.queries = 30;
  o.seed = 4;
  o.weights = {1, 1.5, 2, 5, 10, 50, -1.5, -2, -5, -10, -50};
  o.command = "privmap sweep (test)";
  return o;
}

TEST(FrontCommand, FolderFilesAgreeAndAreTheSameBytesOnOneAndTwoThreads) {
  const test::LabelledTiny t({}, 80);
  FrontOptions one = frontOptions(t, "one"), two = frontOptions(t, "two");
  one.threads = 1;
  two.threads = 2;
  one.save_paths = two.save_paths = true;
  std::ostringstream out;
  const FrontRun run = frontCommand(one, out);
  front(two);
  EXPECT_NE(out.str().find("front: 30 queries"), std::string::npos) << out.str();
  for (const char* file : {"fronts.csv", "budgets.csv", "curves.csv", "summary.json",
                           "hull_paths.jsonl", "paths.jsonl"})
    EXPECT_EQ(test::readAll(one.output / file), test::readAll(two.output / file)) << file;
  EXPECT_TRUE(std::filesystem::exists(one.output / "timings.csv"));

  // Per query: points by V ascending; each hull vertex has an interval of w, the others none;
  // the first is the careful end (optimal as w → +inf), the last hull vertex the agent's.
  const Table fronts(test::readAll(one.output / "fronts.csv"));
  std::map<std::string, std::vector<const std::map<std::string, std::string>*>> by_query;
  for (const auto& row : fronts.rows) by_query[row.at("query")].push_back(&row);
  EXPECT_EQ(by_query.size(), 30u);
  std::size_t unsupported = 0;
  for (const auto& [query, rows] : by_query) {
    if (rows.front()->at("solved") == "0") continue;
    EXPECT_EQ(rows.front()->at("preserving_w_high"), "inf") << "query " << query;
    for (std::size_t k = 1; k < rows.size(); ++k)
      EXPECT_LE(Table::number(rows[k - 1]->at("violation")),
                Table::number(rows[k]->at("violation")));
    for (const auto* row : rows) {
      const bool supported = row->at("supported") == "1";
      unsupported += !supported;
      EXPECT_EQ(supported,
                !row->at("preserving_w_high").empty() || !row->at("violating_w_low").empty());
    }
  }
  EXPECT_GT(unsupported, 0u) << "the full front adds paths no weight finds";

  // Within every budget both planners stay within the limit; the careful one sees no more,
  // and the agent no less, than what the weights alone reach.
  const Table budgets(test::readAll(one.output / "budgets.csv"));
  EXPECT_EQ(budgets.rows.size(), 30u * defaultLengthBudgets().size());
  for (const auto& row : budgets.rows) {
    if (row.at("solved") == "0") continue;
    const double b = Table::number(row.at("budget"));
    EXPECT_LE(Table::number(row.at("careful_length_ratio")), b * (1 + 1e-12));
    EXPECT_LE(Table::number(row.at("agent_length_ratio")), b * (1 + 1e-12));
  }
  std::size_t beyond_weights = 0;
  for (const QueryTradeOff& q : run.result.queries)
    for (const double b : defaultLengthBudgets()) {
      if (!q.hull.solved) continue;
      const BudgetAnswer a = answerBudget(q, b);
      EXPECT_LE(a.careful.violation, a.careful_by_weight.violation);
      EXPECT_GE(a.agent.violation, a.agent_by_weight.violation);
      EXPECT_LE(a.careful.violation, a.agent.violation);
      beyond_weights += !a.careful.supported || !a.agent.supported;
    }
  EXPECT_GT(beyond_weights, 0u) << "some budget answers are paths no weight finds";
  const json summary = json::parse(test::readAll(one.output / "summary.json"));
  EXPECT_EQ(summary["format"], "privmap-fronts-summary");
  EXPECT_EQ(summary["budgets"].size(), defaultLengthBudgets().size());
  EXPECT_GE(summary["front_points"]["median"].get<double>(),
            summary["hull_vertices"]["median"].get<double>());
  const json manifest = json::parse(test::readAll(one.output / "manifest.json"));
  EXPECT_EQ(manifest["format"], "privmap-fronts");
  EXPECT_EQ(manifest["settings"]["full"], true);
  EXPECT_EQ(manifest["inputs"]["labels"]["checksum"], loadLabels(t.labels).checksum.hex());
}

TEST(FrontCommand, SweepFromFrontReproducesTheSweepsRuns) {
  const test::LabelledTiny t({}, 80);
  const FrontOptions f = frontOptions(t, "front");
  const FrontRun run = front(f);
  const SweepOptions searched = sweepOptions(t, "searched");
  std::ostringstream ignored;
  sweepCommand(searched, ignored);
  SweepOptions looked_up = sweepOptions(t, "looked_up");
  looked_up.queries = 100;  // not given on the command line: the front's count is taken
  std::ostringstream out;
  const std::size_t at_breakpoints = sweepFromFrontCommand(looked_up, f.output, {}, out);
  EXPECT_NE(out.str().find("from the hulls of"), std::string::npos) << out.str();
  EXPECT_EQ(at_breakpoints, 0u);
  EXPECT_EQ(test::readAll(looked_up.output / "runs.csv"),
            test::readAll(searched.output / "runs.csv"));
  EXPECT_EQ(test::readAll(looked_up.output / "summary.json"),
            test::readAll(searched.output / "summary.json"));
  // The front's own summary has the same lookups at its weights, in the sweep's format.
  EXPECT_EQ(json::parse(test::readAll(f.output / "summary.json"))["weights"].size(),
            paperWeights().size());
  EXPECT_EQ(run.at_weights.result.records.size(), 30u * paperWeights().size());
}

TEST(FrontCommand, EveryBadInputIsRefusedAndNothingIsWritten) {
  const test::LabelledTiny t;
  const FrontOptions good = frontOptions(t, "out");
  const auto refused = [&](const FrontOptions& o, std::initializer_list<std::string> fragments) {
    test::expectInputError([&] { front(o); }, fragments);
    EXPECT_FALSE(std::filesystem::exists(o.output)) << o.output;
  };
  FrontOptions o = good;
  o.budgets = {1.1, 1.0};
  refused(o, {"--budgets", "length budget 1", "greater than 1"});
  o = good;
  o.weights = {1, -0.5};
  refused(o, {"--weights", "-0.5"});
  o = good;
  o.queries = 0;
  refused(o, {"--queries"});
  test::expectInputError([] { parseLengthBudgets("1.1,0.9", "--budgets"); },
                         {"--budgets", "'0.9'", "greater than 1"});
  test::expectInputError([] { parseLengthBudgets("1.1,1.1", "--budgets"); },
                         {"--budgets", "'1.1' is repeated"});

  // Labels of another roadmap of the same scene.
  const std::filesystem::path other = t.otherRoadmap("other.roadmap");
  o = good;
  o.roadmap = other;
  refused(o, {t.labels.string(), "roadmap checksum", other.string()});

  // A folder of other results is never replaced.
  front(good);
  o = good;
  o.seed = 5;
  test::expectInputError([&] { front(o); },
                         {good.output.string(), "holds results of other inputs"});
}

TEST(FrontCommand, SweepFromFrontRefusesAnotherRoadmapAndOtherQueries) {
  const test::LabelledTiny t;
  const FrontOptions f = frontOptions(t, "front");
  front(f);
  std::ostringstream ignored;
  SweepOptions o = sweepOptions(t, "sweep");
  o.seed = 9;
  test::expectInputError(
      [&] {
        sweepFromFrontCommand(o, f.output, {false, true, false}, ignored);
      },
      {"--seed", "9", "differs from the front folder's 4"});
  EXPECT_FALSE(std::filesystem::exists(o.output));

  // Labels and roadmap of another build of the same scene: not the front's inputs.
  const test::LabelledTiny other({}, 60);
  SweepOptions p = sweepOptions(other, "sweep");
  test::expectInputError([&] { sweepFromFrontCommand(p, f.output, {}, ignored); },
                         {other.roadmap.string(), "roadmap checksum", f.output.string()});
  test::expectInputError([&] { sweepFromFrontCommand(p, t.dir / "nowhere", {}, ignored); },
                         {"manifest.json", "cannot read"});
  // A sweep folder is no front folder.
  sweepCommand(sweepOptions(t, "a_sweep"), ignored);
  test::expectInputError([&] { sweepFromFrontCommand(p, t.dir / "a_sweep", {}, ignored); },
                         {"manifest.json", "format", "privmap-fronts"});
}

TEST(FrontCommand, AQueryWithNoPathIsReportedUnsolved) {
  const test::LabelledTiny t;
  const roadmap::Roadmap r = roadmap::loadRoadmap(t.roadmap);
  const LabelFile l = loadLabels(t.labels);
  const EdgeMeasures edges(r.graph, l.labels, l.info.bundleRays());
  std::vector<SweepQuery> queries(2);
  queries[0].start.connections.push_back({0, {}, {}, 1, {}, {}});
  queries[0].goal.connections.push_back({1, {}, {}, 1, {}, {}});
  queries[1].start.connections.push_back({0, {}, {}, 1, {}, {}});  // its goal has no connection
  queries[1].goal.in_view = true;
  const TradeOffResult result = computeTradeOffs(r.graph, edges, 2, queries, {true, 1});
  const Table fronts(frontsCsv(result, true));
  ASSERT_FALSE(fronts.rows.empty());
  const auto& last = fronts.rows.back();
  EXPECT_EQ(last.at("query"), "1");
  EXPECT_EQ(last.at("solved"), "0");
  EXPECT_EQ(last.at("length"), "");
  EXPECT_EQ(last.at("ends_in_view"), "1");
  const std::vector<double> budgets{1.1};
  const Table rows(budgetsCsv(result, budgets));
  ASSERT_EQ(rows.rows.size(), 2u);
  EXPECT_EQ(rows.rows[1].at("solved"), "0");
  EXPECT_EQ(rows.rows[1].at("careful_violation_fraction"), "");
}

}  // namespace
}  // namespace privmap::batch
