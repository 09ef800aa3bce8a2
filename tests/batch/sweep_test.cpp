// `privmap sweep`: plain shortest paths at w = 1, the paper's monotonicity, determinism, the
// folder's files, and every refusal.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "../test_support.hpp"
#include "labelled_tiny.hpp"
#include "privmap/cli/sweep_command.hpp"
#include "privmap/labels/label_file.hpp"
#include "privmap/labels/privacy_cost.hpp"
#include "privmap/scenes/loaded_scene.hpp"
#include "privmap/sweep/sweep_outputs.hpp"

namespace privmap::batch {
namespace {

using nlohmann::json;

/// runs.csv as rows of named fields.
struct Runs : test::CsvTable {
  using CsvTable::CsvTable;
  /// (query, weight) → field value.
  double at(std::size_t query, double weight, const std::string& field) const {
    for (const auto& r : rows)
      if (std::stoul(r.at("query")) == query && std::stod(r.at("weight")) == weight)
        return number(r.at(field));
    ADD_FAILURE() << "no row for query " << query << " weight " << weight;
    return 0.0;
  }
};

SweepOptions sweepOptions(const test::LabelledTiny& t, const std::string& out) {
  SweepOptions o;
  o.scene = t.scene;
  o.roadmap = t.roadmap;
  o.labels = t.labels;
  o.output = t.dir / out;
  o.queries = 30;
  o.seed = 4;
  o.command = "privmap sweep (test)";
  return o;
}

SweepSummaryLine sweep(const SweepOptions& o) {
  std::ostringstream out;
  return sweepCommand(o, out);
}

TEST(Sweep, QueryVerticesAtWeightOneGivePlainShortestPaths) {
  const test::LabelledTiny t({}, 80);
  SweepOptions o = sweepOptions(t, "vertices");
  o.query_vertices = true;
  o.weights = {1, 2, -2};
  sweep(o);
  const Runs runs(test::readAll(o.output / "runs.csv"));
  ASSERT_EQ(runs.rows.size(), 30u * 3u);

  // Floyd–Warshall on the roadmap's lengths: an independent shortest-path answer.
  const roadmap::Roadmap r = roadmap::loadRoadmap(t.roadmap);
  const auto& g = r.graph;
  const std::size_t n = g.vertexCount();
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> d(n * n, inf);
  for (std::size_t v = 0; v < n; ++v) d[v * n + v] = 0.0;
  for (std::size_t e = 0; e < g.edgeCount(); ++e) {
    d[g.source(e) * n + g.target(e)] = g.length(e);
    d[g.target(e) * n + g.source(e)] = g.length(e);
  }
  for (std::size_t k = 0; k < n; ++k)
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < n; ++j)
        d[i * n + j] = std::min(d[i * n + j], d[i * n + k] + d[k * n + j]);

  // The vertex pairs, read back from paths.jsonl of the same sweep with --save-paths.
  SweepOptions p = o;
  p.output = t.dir / "vertices_paths";
  p.save_paths = true;
  sweep(p);
  std::istringstream paths(test::readAll(p.output / "paths.jsonl"));
  std::size_t checked = 0;
  for (std::string line; std::getline(paths, line);) {
    const json j = json::parse(line);
    if (j["weight"].get<double>() != 1.0) continue;
    const auto vertices = j["vertices"].get<std::vector<std::uint32_t>>();
    const std::size_t q = j["query"];
    const double expected = d[vertices.front() * n + vertices.back()];
    EXPECT_NEAR(runs.at(q, 1, "length"), expected, 1e-9 * std::max(1.0, expected)) << "query " << q;
    EXPECT_EQ(runs.at(q, 1, "cost"), runs.at(q, 1, "length"));
    ++checked;
  }
  EXPECT_GT(checked, 20u);
}

TEST(Sweep, PreservingWeightsNeverViolateMoreThanTheAgnosticPathAndViolatingNeverLess) {
  // For the optimum P_w of w > 1 and the shortest path P_1: c_w(P_w) <= c_w(P_1) and
  // L(P_1) <= L(P_w) give (w − 1/w)(V_w − V_1) <= (L_1 − L_w)/w <= 0, so V_w <= V_1; the
  // violating costs give V_w >= V_1 the same way. Paths are longer for every |w| > 1.
  const test::LabelledTiny t({}, 80);
  SweepOptions o = sweepOptions(t, "monotone");
  o.weights = {1, 2, 10, -2, -10};
  sweep(o);
  const Runs runs(test::readAll(o.output / "runs.csv"));
  double agnostic_total = 0.0, preserving_total = 0.0, violating_total = 0.0;
  for (std::size_t q = 0; q < o.queries; ++q) {
    if (runs.at(q, 1, "solved") == 0.0) continue;
    const double v1 = runs.at(q, 1, "violation"), l1 = runs.at(q, 1, "length");
    for (const double w : {2.0, 10.0}) {
      EXPECT_LE(runs.at(q, w, "violation"), v1 + 1e-9) << "query " << q << " w " << w;
      EXPECT_GE(runs.at(q, w, "length"), l1 - 1e-9) << "query " << q << " w " << w;
    }
    for (const double w : {-2.0, -10.0}) {
      EXPECT_GE(runs.at(q, w, "violation"), v1 - 1e-9) << "query " << q << " w " << w;
      EXPECT_GE(runs.at(q, w, "length"), l1 - 1e-9) << "query " << q << " w " << w;
      EXPECT_GE(runs.at(q, w, "length_ratio"), 1.0 - 1e-12);
    }
    agnostic_total += v1;
    preserving_total += runs.at(q, 10, "violation");
    violating_total += runs.at(q, -10, "violation");
  }
  EXPECT_LT(preserving_total, agnostic_total);
  EXPECT_GT(violating_total, agnostic_total);

  const json summary = json::parse(test::readAll(o.output / "summary.json"));
  ASSERT_EQ(summary["weights"].size(), 5u);
  EXPECT_EQ(summary["weights"][0]["kind"], "agnostic");
  EXPECT_EQ(summary["weights"][1]["kind"], "preserving");
  EXPECT_EQ(summary["weights"][3]["kind"], "violating");
  EXPECT_EQ(summary["weights"][0]["length_ratio_mean"].get<double>(), 1.0);
  for (const auto& w : summary["weights"]) {
    EXPECT_EQ(w["queries"], o.queries);
    const auto& f = w["violation_fraction"];
    EXPECT_LE(f["q1"].get<double>(), f["median"].get<double>());
    EXPECT_LE(f["median"].get<double>(), f["q3"].get<double>());
  }
}

TEST(Sweep, SameBytesForOneAndTwoThreadsAndTheFolderHasEveryFile) {
  const test::LabelledTiny t({}, 80);
  SweepOptions one = sweepOptions(t, "one");
  one.threads = 1;
  one.save_paths = true;
  SweepOptions two = sweepOptions(t, "two");
  two.threads = 2;
  two.save_paths = true;
  std::ostringstream out;
  const SweepSummaryLine line = sweepCommand(one, out);
  sweep(two);
  for (const char* file : {"runs.csv", "summary.json", "paths.jsonl"})
    EXPECT_EQ(test::readAll(one.output / file), test::readAll(two.output / file)) << file;
  EXPECT_TRUE(std::filesystem::exists(one.output / "timings.csv"));

  EXPECT_NE(out.str().find("sweep: 30 queries x 7 weights"), std::string::npos) << out.str();
  EXPECT_EQ(line.run.queries.size(), 30u);
  const Runs runs(test::readAll(one.output / "runs.csv"));
  EXPECT_EQ(runs.header,
            (std::vector<std::string>{"query", "weight", "solved", "violation_fraction", "length",
                                      "violation", "exposure", "length_ratio", "path_vertices",
                                      "cost", "ends_in_view", "seen:alice", "seen:desk"}));
  EXPECT_EQ(runs.rows.size(), 30u * 7u);

  const json manifest = json::parse(test::readAll(one.output / "manifest.json"));
  EXPECT_EQ(manifest["command"], "privmap sweep (test)");
  EXPECT_EQ(manifest["inputs"]["roadmap"]["checksum"],
            roadmap::loadRoadmap(t.roadmap).checksum.hex());
  EXPECT_EQ(manifest["inputs"]["labels"]["checksum"], loadLabels(t.labels).checksum.hex());
  EXPECT_EQ(manifest["inputs"]["labels"]["model"], "rays");
  EXPECT_EQ(manifest["settings"]["seed"], 4);
  EXPECT_EQ(manifest["inputs_hash"].get<std::string>().size(), 32u);
  EXPECT_FALSE(manifest["build"]["git_revision"].get<std::string>().empty());
  EXPECT_TRUE(manifest["build"]["libraries"].contains("embree"));
  EXPECT_GT(manifest["machine"]["logical_cores"].get<int>(), 0);

  // Each saved path runs start → roadmap vertices → goal along roadmap edges.
  const roadmap::Roadmap r = roadmap::loadRoadmap(t.roadmap);
  std::istringstream paths(test::readAll(one.output / "paths.jsonl"));
  std::size_t lines = 0;
  for (std::string text; std::getline(paths, text); ++lines) {
    const json j = json::parse(text);
    const auto v = j["vertices"].get<std::vector<std::uint32_t>>();
    EXPECT_EQ(j["configurations"].size(), v.size() + 2);
    for (std::size_t i = 1; i < v.size(); ++i) {
      const auto nb = r.graph.neighbors(v[i - 1]);
      EXPECT_TRUE(std::binary_search(nb.begin(), nb.end(), v[i]));
    }
  }
  std::size_t solved = 0;
  for (const auto& row : runs.rows) solved += row.at("solved") == "1";
  EXPECT_EQ(lines, solved);
}

TEST(Sweep, AQueryThatCannotConnectIsReportedUnsolved) {
  const test::LabelledTiny t;
  const roadmap::Roadmap r = roadmap::loadRoadmap(t.roadmap);
  const LabelFile l = loadLabels(t.labels);
  const EdgeMeasures edges(r.graph, l.labels, l.info.bundleRays());
  std::vector<SweepQuery> queries(2);
  queries[0].start.connections.push_back({0, {}, {}, 1, {}, {}});
  queries[0].goal.connections.push_back({1, {}, {}, 1, {}, {}});
  queries[1].start.connections.push_back({0, {}, {}, 1, {}, {}});  // its goal has no connection
  queries[1].start.in_view = true;
  const std::vector<double> weights{1, 5};
  const SweepResult result = runSweep(r.graph, edges, 2, queries, weights, 2);
  ASSERT_EQ(result.records.size(), 4u);
  EXPECT_FALSE(result.at(1, 0).solved);
  EXPECT_FALSE(result.at(1, 1).solved);
  const Runs runs(runsCsv(result, {"alice", "desk"}, true));
  ASSERT_EQ(runs.rows.size(), 4u);
  EXPECT_EQ(runs.rows[2].at("solved"), "0");
  EXPECT_EQ(runs.rows[2].at("length"), "");
  EXPECT_EQ(runs.rows[2].at("length_ratio"), "");
  EXPECT_EQ(runs.rows[2].at("ends_in_view"), "1");
  EXPECT_EQ(runs.rows[0].at("ends_in_view"), "0");
  const json summary = sweepSummary(result, {"alice", "desk"}, true);
  EXPECT_EQ(summary["weights"][0]["queries"], 2);
}

TEST(Sweep, BlockedEdgesAreNeverTaken) {
  const test::LabelledTiny t({}, 80);
  const roadmap::Roadmap r = roadmap::loadRoadmap(t.roadmap);
  const LabelFile l = loadLabels(t.labels);
  const EdgeMeasures edges(r.graph, l.labels, l.info.bundleRays());
  std::vector<SweepQuery> queries;
  for (std::uint32_t q = 0; q < 20; ++q) {
    SweepQuery s;
    s.start.connections.push_back({q, {}, {}, 1, {}, {}});
    s.goal.connections.push_back({static_cast<std::uint32_t>(79 - q), {}, {}, 1, {}, {}});
    queries.push_back(std::move(s));
  }
  std::vector<std::uint8_t> blocked(r.graph.edgeCount(), 0);
  for (std::size_t e = 0; e < blocked.size(); e += 3) blocked[e] = 1;
  const std::vector<double> weights{1, 10};
  const SweepResult open = runSweep(r.graph, edges, 2, queries, weights, 2);
  const SweepResult masked = runSweep(r.graph, edges, 2, queries, weights, 2, blocked);
  std::size_t changed = 0, solved = 0;
  for (std::size_t i = 0; i < masked.records.size(); ++i) {
    const PathRecord& p = masked.records[i];
    if (!p.solved) continue;
    ++solved;
    for (const std::uint32_t e : p.edges) EXPECT_EQ(blocked[e], 0) << "edge " << e;
    EXPECT_GE(p.cost, open.records[i].cost - 1e-12);
    changed += p.vertices != open.records[i].vertices;
  }
  EXPECT_GT(solved, 0u);
  EXPECT_GT(changed, 0u) << "some shortest path should have used a blocked edge";
}

/// Runs the sweep expecting an InputError with the fragments, and checks nothing was written.
void expectRefused(const SweepOptions& o, std::initializer_list<std::string> fragments) {
  const bool existed = std::filesystem::exists(o.output);
  test::expectInputError([&] { sweep(o); }, fragments);
  if (!existed) {
    EXPECT_FALSE(std::filesystem::exists(o.output)) << o.output;
  }
  for (const auto& entry : std::filesystem::directory_iterator(o.output.parent_path()))
    EXPECT_EQ(entry.path().filename().string().find(".partial-"), std::string::npos)
        << entry.path();
}

TEST(Sweep, EveryInputMismatchIsRefusedAndNothingIsWritten) {
  const test::LabelledTiny t;
  const SweepOptions good = sweepOptions(t, "out");

  SweepOptions o = good;
  o.weights = {1, 0.5};
  expectRefused(o, {"--weights", "0.5"});
  o = good;
  o.queries = 0;
  expectRefused(o, {"--queries"});

  // Labels of another roadmap of the same scene.
  const std::filesystem::path other = t.otherRoadmap("other.roadmap");
  o = good;
  o.roadmap = other;
  expectRefused(o, {t.labels.string(), "roadmap checksum", other.string()});

  // A scene whose box moved: the roadmap's validity no longer holds.
  std::string text = test::readAll(t.scene);
  text.replace(text.find("[0.0, 0.8, 0.5]"), 15, "[0.0, 0.9, 0.5]");
  o = good;
  o.scene = t.dir.write("moved_box.yaml", text);
  expectRefused(o, {t.roadmap.string(), "scene hash"});

  // A scene with another privacy region: the labels no longer hold.
  o = good;
  o.scene = t.dir.write(
      "more_regions.yaml",
      test::readAll(t.scene) + "  - {name: extra, center: [0.0, 1.5, 1.0], radius: 0.3}\n");
  expectRefused(o, {t.labels.string(), "visibility hash"});

  // A folder of other results is never replaced; the same sweep may be redone in place.
  sweep(good);
  const std::string runs = test::readAll(good.output / "runs.csv");
  o = good;
  o.weights = {1, 2};
  expectRefused(o, {good.output.string(), "holds results of other inputs"});
  EXPECT_EQ(test::readAll(good.output / "runs.csv"), runs);
  sweep(good);
  EXPECT_EQ(test::readAll(good.output / "runs.csv"), runs);

  o = good;
  o.output = t.dir / "stranger";
  std::filesystem::create_directories(o.output);
  t.dir.write("stranger/notes.txt", "mine");
  expectRefused(o, {"stranger", "not a privmap output folder"});
  EXPECT_EQ(test::readAll(o.output / "notes.txt"), "mine");
}

}  // namespace
}  // namespace privmap::batch
