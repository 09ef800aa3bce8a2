// The CSR roadmap graph and its file: exact round trips, refusal of anything damaged.

#include "privmap/roadmap/roadmap_file.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "../test_support.hpp"
#include "privmap/foundation/content_hash.hpp"
#include "privmap/roadmap/roadmap_graph.hpp"

namespace privmap::roadmap {
namespace {

std::vector<double> squareStates() { return {0, 0, 1, 0, 1, 1, 0, 1, 1.2, 2.5}; }

RoadmapGraph square(std::vector<double> states = squareStates(), double edge_12 = 1.0) {
  // 0 - 1
  // |   |     plus a lone vertex 4
  // 3 - 2
  return RoadmapGraph::fromEdges(2, std::move(states),
                                 {{1, 0, 1.0}, {1, 2, edge_12}, {3, 2, 1.0}, {0, 3, 1.0}});
}

RoadmapInfo info() {
  RoadmapInfo i;
  i.group = "arm";
  i.joints = {"shoulder", "elbow"};
  i.lower = {-1.5, -3.14};
  i.upper = {1.5, 3.14};
  i.scene_hash = {0x1111, 0x2222};
  i.builder = BuilderKind::Parallel;
  i.seed = 42;
  i.requested_vertices = 5;
  i.resolution = 0.05;
  return i;
}

TEST(RoadmapGraph, BuildsSortedSymmetricCsrWithCanonicalEdgeIds) {
  const RoadmapGraph g = square();
  EXPECT_EQ(g.vertexCount(), 5u);
  EXPECT_EQ(g.edgeCount(), 4u);
  EXPECT_EQ(g.arcCount(), 8u);
  EXPECT_EQ(std::vector<std::uint32_t>(g.neighbors(0).begin(), g.neighbors(0).end()),
            (std::vector<std::uint32_t>{1, 3}));
  EXPECT_EQ(std::vector<std::uint32_t>(g.neighbors(2).begin(), g.neighbors(2).end()),
            (std::vector<std::uint32_t>{1, 3}));
  EXPECT_EQ(g.degree(4), 0u);
  // Edges sorted by (source, target), source < target.
  const std::vector<std::pair<std::uint32_t, std::uint32_t>> expected = {
      {0, 1}, {0, 3}, {1, 2}, {2, 3}};
  for (std::size_t e = 0; e < 4; ++e) {
    EXPECT_EQ(g.source(e), expected[e].first);
    EXPECT_EQ(g.target(e), expected[e].second);
  }
  // Both arcs of an edge carry its id.
  for (std::size_t v = 0; v < g.vertexCount(); ++v)
    for (std::size_t i = 0; i < g.degree(v); ++i) {
      const std::uint32_t e = g.neighborEdges(v)[i];
      const std::uint32_t w = g.neighbors(v)[i];
      EXPECT_EQ(std::min<std::size_t>(v, w), g.source(e));
      EXPECT_EQ(std::max<std::size_t>(v, w), g.target(e));
    }
  const Components c = connectedComponents(g);
  EXPECT_EQ(c.count, 2u);
  EXPECT_EQ(c.largest, 4u);
  EXPECT_EQ(c.label[4], 1u);
}

TEST(RoadmapGraph, RejectsMalformedInput) {
  EXPECT_THROW(RoadmapGraph::fromEdges(2, {0, 0, 1, 1}, {{0, 0, 1.0}}), std::invalid_argument);
  EXPECT_THROW(RoadmapGraph::fromEdges(2, {0, 0, 1, 1}, {{0, 1, 1.0}, {1, 0, 1.0}}),
               std::invalid_argument);
  EXPECT_THROW(RoadmapGraph::fromEdges(2, {0, 0, 1, 1}, {{0, 2, 1.0}}), std::invalid_argument);
  // An arc without its reverse.
  EXPECT_THROW(RoadmapGraph::fromCsr(1, {0, 1}, {0, 1, 1}, {1}, {1.0}), std::invalid_argument);
  // Arcs whose lengths differ.
  EXPECT_THROW(RoadmapGraph::fromCsr(1, {0, 1}, {0, 1, 2}, {1, 0}, {1.0, 2.0}),
               std::invalid_argument);
  EXPECT_NO_THROW(RoadmapGraph::fromCsr(1, {0, 1}, {0, 1, 2}, {1, 0}, {1.0, 1.0}));
}

TEST(RoadmapFile, RoundTripIsExact) {
  const RoadmapGraph g = square();
  const std::string bytes = serializeRoadmap(info(), g);
  const Roadmap r = parseRoadmap(bytes, "square.roadmap");
  EXPECT_EQ(r.info, info());
  EXPECT_EQ(r.graph, g);
  EXPECT_EQ(r.checksum, hashBytes(std::string_view(bytes).substr(0, bytes.size() - 16)));
  EXPECT_EQ(serializeRoadmap(r.info, r.graph), bytes);
  EXPECT_EQ(bytes.size() % 8, 0u);
  EXPECT_EQ(bytes.substr(0, 8), "PRIVMAPR");
}

TEST(RoadmapFile, RefusesDamagedFiles) {
  const std::string good = serializeRoadmap(info(), square());
  auto refuse = [](const std::string& bytes, std::initializer_list<std::string> fragments) {
    test::expectInputError([&] { parseRoadmap(bytes, "r.roadmap"); }, fragments);
  };
  refuse("", {"r.roadmap", "magic", "not a privmap roadmap"});
  refuse("hello world, this is not a roadmap", {"r.roadmap", "magic"});
  refuse(good.substr(0, 50), {"r.roadmap", "header", "truncated"});
  refuse(good.substr(0, good.size() - 1), {"r.roadmap", "size", "truncated"});
  refuse(good.substr(0, 200), {"size", "truncated"});
  refuse(good + "x", {"size", "trailing"});

  std::string version = good;
  version[8] = 2;
  refuse(version, {"r.roadmap", "version", "format 1", "format 2"});

  // Every single flipped byte past the header's version is caught.
  for (std::size_t i = 12; i < good.size(); ++i) {
    std::string bad = good;
    bad[i] = static_cast<char>(bad[i] ^ 0x20);
    try {
      parseRoadmap(bad, "r.roadmap");
      ADD_FAILURE() << "byte " << i << " flipped went unnoticed";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("r.roadmap"), std::string::npos);
    }
  }
  std::string body = good;
  body[200] = static_cast<char>(body[200] ^ 1);
  refuse(body, {"checksum", "corrupt"});
}

/// A file the writer wrote for a forged roadmap, its checksum valid.
void refuseForged(const RoadmapInfo& i, const RoadmapGraph& g,
                  std::initializer_list<std::string> fragments) {
  const std::string bytes = serializeRoadmap(i, g);
  test::expectInputError([&] { parseRoadmap(bytes, "r.roadmap"); }, fragments);
}

TEST(RoadmapFile, ForgedButChecksummedStatesAndLengthsAreRefusedNamingTheRecord) {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  auto states = [](std::size_t k, double v) {
    std::vector<double> s = squareStates();
    s[k] = v;
    return s;
  };
  refuseForged(info(), square(states(8, kNaN)),
               {"r.roadmap: vertex 4: joint 'shoulder' = nan is not finite"});
  refuseForged(
      info(), square(states(9, 5.0)),
      {"r.roadmap: vertex 4: joint 'elbow' = 5 is outside the file's bounds [-3.14, 3.14]"});
  refuseForged(info(), square(squareStates(), 0.5),
               {"r.roadmap: edge 2 (1-2): length 0.5 does not match its endpoints' distance 1"});
  refuseForged(info(), square(squareStates(), 0.0),
               {"r.roadmap: edge 2 (1-2): length 0 is not positive"});
  // A state moved under its edges leaves their lengths stale.
  refuseForged(info(), square(states(2, 1.1)),
               {"r.roadmap: edge 0 (0-1): length 1 does not match its endpoints' distance 1.1"});
  // Rounding of another machine is forgiven.
  EXPECT_NO_THROW(
      parseRoadmap(serializeRoadmap(info(), square(squareStates(), 1.0 + 1e-13)), "r.roadmap"));
}

TEST(RoadmapFile, ForgedButChecksummedHeaderAndNamesAreRefused) {
  auto with = [](auto change) {
    RoadmapInfo i = info();
    change(i);
    return i;
  };
  refuseForged(with([](RoadmapInfo& i) { i.lower[1] = 4.0; }), square(),
               {"r.roadmap: bounds: joint 'elbow': [4, 3.14] are not finite bounds"});
  refuseForged(with([](RoadmapInfo& i) { i.upper[0] = std::numeric_limits<double>::infinity(); }),
               square(), {"r.roadmap: bounds: joint 'shoulder': [-1.5, inf]"});
  refuseForged(with([](RoadmapInfo& i) { i.resolution = std::nan(""); }), square(),
               {"r.roadmap: resolution: must be a finite length greater than 0, found nan"});
  refuseForged(with([](RoadmapInfo& i) { i.resolution = 0.0; }), square(),
               {"r.roadmap: resolution:"});
  refuseForged(with([](RoadmapInfo& i) { i.group = "ar\xffm"; }), square(),
               {"r.roadmap: group: the group name is not valid UTF-8"});
  refuseForged(with([](RoadmapInfo& i) { i.group = ""; }), square(),
               {"r.roadmap: group: the group name is empty"});
  refuseForged(with([](RoadmapInfo& i) { i.joints[1] = "el\nbow"; }), square(),
               {"r.roadmap: joint names: joint 1: the name holds the control character U+000A"});
  refuseForged(with([](RoadmapInfo& i) { i.joints[1] = "shoulder"; }), square(),
               {"r.roadmap: joint names: 'shoulder' appears twice"});
}

TEST(RoadmapFile, ForgedButChecksummedAdjacencyIsRefused) {
  // Bytes the writer cannot produce: a neighbour out of range, the checksum recomputed.
  std::string bytes = serializeRoadmap(info(), square());
  std::uint64_t meta = 0;
  std::memcpy(&meta, bytes.data() + 32, 8);
  const std::size_t targets = 96 + meta + 5 * 2 * 8 + 6 * 8;
  const std::uint32_t far = 9;
  std::memcpy(bytes.data() + targets, &far, 4);
  test::reseal(bytes);
  test::expectInputError([&] { parseRoadmap(bytes, "r.roadmap"); },
                         {"r.roadmap: adjacency: targets: vertex index out of range at vertex 0"});
}

TEST(RoadmapFile, MismatchedSceneOrGroupIsRefused) {
  Roadmap r{info(), square(), {}};
  EXPECT_NO_THROW(requireRoadmapMatches(r, "r.roadmap", {0x1111, 0x2222}, "scene.yaml", "arm"));
  test::expectInputError(
      [&] {
        requireRoadmapMatches(r, "r.roadmap", {0x1111, 0x2223}, "scene.yaml", "arm");
      },
      {"r.roadmap", "scene.yaml", "scene hash", "rebuild"});
  test::expectInputError(
      [&] {
        requireRoadmapMatches(r, "r.roadmap", {0x1111, 0x2222}, "scene.yaml", "mobile");
      },
      {"r.roadmap", "scene.yaml", "group", "'arm'", "'mobile'"});
}

TEST(ContentHash, FramesEveryUpdate) {
  Hasher a, b, c;
  a.string("ab").string("c");
  b.string("a").string("bc");
  c.string("ab").string("c");
  EXPECT_NE(a.digest(), b.digest());
  EXPECT_EQ(a.digest(), c.digest());
  EXPECT_EQ(a.digest().hex().size(), 32u);
  const auto bytes = a.digest().bytes();
  EXPECT_EQ(ContentHash::fromBytes(bytes), a.digest());
}

}  // namespace
}  // namespace privmap::roadmap
