// Label files forged with a valid checksum: every value a writer could not have written is
// refused, naming the file and the first bad record.

#include "privmap/labels/label_file.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <functional>
#include <limits>

#include "../test_support.hpp"
#include "privmap/roadmap/motion_validation.hpp"

namespace privmap::batch {
namespace {

using test::expectInputError;

LabelInfo raysInfo() {
  LabelInfo i;
  i.roadmap_checksum = {1, 2};
  i.visibility_hash = {3, 4};
  i.visibility.model = kernels::VisibilityModel::Rays;
  i.visibility.occlusion = true;
  i.visibility.rays = 1024;
  i.resolution = 0.05;
  i.regions = {"alice", "desk"};
  return i;
}

/// Three edges: the first sees alice, the second nobody, the third desk and alice.
EdgeLabels threeEdges() {
  EdgeLabels l;
  l.segments = {4, 2, 3};
  l.violating = {2, 0, 3};
  l.exposed_rays = {100, 0, 3000};
  l.region_offsets = {0, 1, 1, 3};
  l.region_seen = {{0, 2}, {0, 1}, {1, 3}};
  return l;
}

void refuseWritten(const LabelInfo& info, const EdgeLabels& labels,
                   std::initializer_list<std::string> fragments) {
  const std::string bytes = serializeLabels(info, labels);
  expectInputError([&] { parseLabels(bytes, "t.labels"); }, fragments);
}

/// The written file with one header field overwritten and the checksum recomputed.
template <class T>
std::string forgedHeader(const LabelInfo& info, std::size_t offset, T value) {
  std::string bytes = serializeLabels(info, threeEdges());
  std::memcpy(bytes.data() + offset, &value, sizeof value);
  test::reseal(bytes);
  return bytes;
}

TEST(LabelFileChecks, TheHandMadeLabelsRoundTrip) {
  const LabelFile back = parseLabels(serializeLabels(raysInfo(), threeEdges()), "t.labels");
  EXPECT_EQ(back.labels, threeEdges());
  EXPECT_EQ(back.info.regions, raysInfo().regions);
}

TEST(LabelFileChecks, ExposureBeyondTheBundleIsRefused) {
  EdgeLabels l = threeEdges();
  l.exposed_rays[0] = 2 * 1024 + 1;  // two violating segments see at most 2048 rays
  refuseWritten(raysInfo(), l,
                {"t.labels: exposed rays: edge 0: 2049 exposed rays exceed 1024 per violating "
                 "segment (2)"});
  l.exposed_rays[0] = 2048;
  EXPECT_NO_THROW(parseLabels(serializeLabels(raysInfo(), l), "t.labels"));
  l = threeEdges();
  l.exposed_rays[1] = 1;  // a segment that sees nobody exposes nothing
  refuseWritten(raysInfo(), l, {"t.labels: exposed rays: edge 1:"});
  LabelInfo analytic = raysInfo();
  analytic.visibility.model = kernels::VisibilityModel::Analytic;
  refuseWritten(analytic, threeEdges(), {"t.labels: exposed rays: edge 0: 100 exposed rays"});
}

TEST(LabelFileChecks, RegionNamesAreFineAndDistinct) {
  auto named = [](std::vector<std::string> names) {
    LabelInfo i = raysInfo();
    i.regions = std::move(names);
    return i;
  };
  refuseWritten(named({"alice", "alice"}), threeEdges(),
                {"t.labels: region names: 'alice' appears twice"});
  refuseWritten(named({"", "desk"}), threeEdges(),
                {"t.labels: region names: region 0: the name is empty"});
  refuseWritten(named({"alice", "d\xe9sk"}), threeEdges(),
                {"t.labels: region names: region 1: the name is not valid UTF-8"});
  refuseWritten(named({"alice", "de\tsk"}), threeEdges(),
                {"t.labels: region names: region 1: the name holds the control character"});
}

TEST(LabelFileChecks, ResolutionAndEnumsOutsideTheirRangeAreRefused) {
  LabelInfo i = raysInfo();
  i.resolution = std::numeric_limits<double>::infinity();
  refuseWritten(i, threeEdges(),
                {"t.labels: resolution: must be a finite length greater than 0, found inf"});
  // Header: magic 8, version 4, then u32 model at 12, u32 occlusion at 16, u64 rays at 24.
  expectInputError([&] { parseLabels(forgedHeader(raysInfo(), 16, std::uint32_t{2}), "t"); },
                   {"t: occlusion: flag 2 is not 0 or 1"});
  LabelInfo analytic = raysInfo();
  analytic.visibility.model = kernels::VisibilityModel::Analytic;
  EdgeLabels no_exposure = threeEdges();
  no_exposure.exposed_rays = {0, 0, 0};
  const auto analyticWith = [&](std::size_t offset, auto value) {
    std::string bytes = serializeLabels(analytic, no_exposure);
    std::memcpy(bytes.data() + offset, &value, sizeof value);
    test::reseal(bytes);
    return bytes;
  };
  EXPECT_NO_THROW(parseLabels(serializeLabels(analytic, no_exposure), "t"));
  expectInputError([&] { parseLabels(analyticWith(16, std::uint32_t{1}), "t"); },
                   {"t: occlusion: flag 1 is not 0 or 1 (1 only with the rays model)"});
  expectInputError([&] { parseLabels(analyticWith(24, std::uint64_t{7}), "t"); },
                   {"t: rays: the analytic model has no rays, found 7"});
  expectInputError([&] { parseLabels(forgedHeader(raysInfo(), 12, std::uint32_t{5}), "t"); },
                   {"t: model: unknown model id 5"});
}

TEST(LabelFileChecks, SeenCountsBeyondTheEdgeAreRefused) {
  EdgeLabels l = threeEdges();
  l.violating[1] = 3;  // more than its 2 segments: V > L
  refuseWritten(raysInfo(), l, {"t.labels: violating: edge 1"});
  l = threeEdges();
  l.region_seen[2].segments = 4;  // desk seen longer than edge 2 violates
  refuseWritten(raysInfo(), l, {"t.labels: region entries: edge 2"});
}

TEST(LabelFileChecks, CountsMustFollowTheRoadmapTheyAreCheckedAgainst) {
  // A roadmap of one 1-D edge of length 0.12: 3 segments at the labels' resolution 0.05.
  roadmap::RoadmapInfo info;
  info.group = "g";
  info.joints = {"j"};
  info.lower = {0.0};
  info.upper = {1.0};
  info.resolution = 0.05;
  const auto graph = roadmap::RoadmapGraph::fromEdges(1, {0.0, 0.12}, {{0, 1, 0.12}});
  const roadmap::Roadmap r =
      roadmap::parseRoadmap(roadmap::serializeRoadmap(info, graph), "r.roadmap");
  ASSERT_EQ(roadmap::motionSegments(0.12, 0.05), 3u);
  LabelInfo li = raysInfo();
  li.roadmap_checksum = r.checksum;
  EdgeLabels one;
  one.segments = {3};
  one.violating = {0};
  one.exposed_rays = {0};
  one.region_offsets = {0, 0};
  const LabelFile good = parseLabels(serializeLabels(li, one), "t.labels");
  EXPECT_NO_THROW(requireLabelsForRoadmap(good, "t.labels", r, "r.roadmap"));
  one.segments = {4};
  const LabelFile stale = parseLabels(serializeLabels(li, one), "t.labels");
  expectInputError([&] { requireLabelsForRoadmap(stale, "t.labels", r, "r.roadmap"); },
                   {"t.labels: segments: edge 0", "r.roadmap"});
  const LabelFile three = parseLabels(serializeLabels(li, threeEdges()), "t.labels");
  expectInputError([&] { requireLabelsForRoadmap(three, "t.labels", r, "r.roadmap"); },
                   {"t.labels: edge count: 3 labels for the 1 edges of r.roadmap"});
}

}  // namespace
}  // namespace privmap::batch
