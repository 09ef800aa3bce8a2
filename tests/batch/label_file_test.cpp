// Label files forged with a valid checksum: every value a writer could not have written is
// refused, naming the file and the first bad record.

#include "privmap/labels/label_file.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <functional>
#include <limits>

#include "../test_support.hpp"
#include "privmap/foundation/binary_io.hpp"
#include "privmap/labels/label_focus.hpp"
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
  // One camera: a (region, camera) pair is its region.
  // Edge 2: one segment sees alice and desk, two desk alone.
  l.sighting_offsets = {0, 3, 3, 10};
  l.sighting_words = {2, 1, 0, 1, 2, 0, 1, 2, 1, 1};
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
  one.sighting_offsets = {0, 0};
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

/// threeEdges() seen by two cameras, wrist (0) and head (1): edge 0's two alice segments are
/// one wrist's and one both cameras'; edge 2's are the head's alone.
EdgeLabels threeEdgesTwoCameras() {
  EdgeLabels l = threeEdges();
  l.cameras = 2;
  l.camera_exposed_rays = {60, 40, 0, 0, 0, 3000};  // edge-major: [e * 2 + camera]
  // Pairs region * 2 + camera: alice by wrist 0, alice by head 1, desk by head 3.
  l.sighting_offsets = {0, 7, 7, 14};
  l.sighting_words = {1, 1, 0, 1, 2, 0, 1, 1, 2, 1, 3, 2, 1, 3};
  return l;
}

LabelInfo twoCameraInfo() {
  LabelInfo i = raysInfo();
  i.cameras = {"wrist", "head"};
  return i;
}

/// The bytes of format 1 for labels of one camera (what privmap wrote before several
/// cameras): the 112-byte header, region names only, no camera or sighting sections.
std::string formatOne(const LabelInfo& info, const EdgeLabels& labels) {
  const std::string two = serializeLabels(info, labels);
  std::uint64_t meta = 0, total = 0;
  std::memcpy(&meta, two.data() + 64, 8);
  BinaryWriter names;
  for (const std::string& r : info.regions) names.putString(r);
  names.pad8();
  const std::size_t edges = labels.edgeCount();
  const std::size_t arrays = edges * 16 + (edges + 1) * 8 + labels.region_seen.size() * 8;
  std::string one = two.substr(0, 112) + names.bytes() + two.substr(128 + meta, arrays);
  const std::uint32_t version = 1;
  std::memcpy(one.data() + 8, &version, 4);
  const std::uint64_t meta_one = names.bytes().size();
  std::memcpy(one.data() + 64, &meta_one, 8);
  total = one.size() + 16;
  std::memcpy(one.data() + 104, &total, 8);
  one.append(16, '\0');
  test::reseal(one);
  return one;
}

TEST(LabelFileCameras, SeveralCamerasRoundTripWithTheirNames) {
  const LabelFile back =
      parseLabels(serializeLabels(twoCameraInfo(), threeEdgesTwoCameras()), "t.labels");
  EXPECT_EQ(back.labels, threeEdgesTwoCameras());
  EXPECT_EQ(back.info.cameras, (std::vector<std::string>{"wrist", "head"}));
}

TEST(LabelFileCameras, SightingsThatDoNotAddUpAreRefused) {
  EdgeLabels l = threeEdgesTwoCameras();
  l.sighting_words[0] = 2;  // edge 0's runs now count three violating segments, not two
  refuseWritten(twoCameraInfo(), l, {"t.labels: sighting words: edge 0: the runs do not add up"});
  l = threeEdgesTwoCameras();
  l.sighting_words[10] = 0;  // edge 2: pairs out of order
  refuseWritten(twoCameraInfo(), l, {"t.labels: sighting words: edge 2"});
  l = threeEdgesTwoCameras();
  l.camera_exposed_rays[1] = 41;
  refuseWritten(twoCameraInfo(), l,
                {"t.labels: camera exposed rays: edge 0: the cameras' rays do not add up"});
  LabelInfo twice = twoCameraInfo();
  twice.cameras = {"head", "head"};
  refuseWritten(twice, threeEdgesTwoCameras(), {"t.labels: camera names: 'head' appears twice"});
}

TEST(LabelFileCameras, FormatOneFilesAreReadButCannotBeFocused) {
  const LabelFile old = parseLabels(formatOne(raysInfo(), threeEdges()), "old.labels");
  EXPECT_EQ(old.labels.segments, threeEdges().segments);
  EXPECT_EQ(old.labels.violating, threeEdges().violating);
  EXPECT_EQ(old.labels.region_seen, threeEdges().region_seen);
  EXPECT_FALSE(old.labels.sightings_known);
  EXPECT_EQ(old.info.cameras, std::vector<std::string>{"camera"});
  // The whole focus is the labels themselves; any other needs the sightings format 1 lacks.
  EXPECT_EQ(focusLabelFile(old, "old.labels", {}).labels, old.labels);
  expectInputError([&] { requireSightings(old, "old.labels", "targets"); },
                   {"old.labels: sightings: label format 1 keeps no per-camera sightings, which "
                    "targets needs; relabel with privmap label"});
  LabelFocus alice;
  alice.regions = {1, 0};
  expectInputError([&] { focusLabelFile(old, "old.labels", alice); },
                   {"old.labels: focus:", "relabel"});
  std::string future = formatOne(raysInfo(), threeEdges());
  const std::uint32_t three = 3;
  std::memcpy(future.data() + 8, &three, 4);
  test::reseal(future);
  expectInputError([&] { parseLabels(future, "new.labels"); },
                   {"new.labels: version: this privmap reads label formats 1 and 2, the file has "
                    "format 3"});
}

TEST(LabelFileCameras, FocusOnOneCameraOrOnePersonCountsWhatItSaw) {
  const EdgeLabels both = threeEdgesTwoCameras();
  LabelFocus head;
  head.cameras = {1};
  const EdgeLabels h = focusLabels(both, 2, head);
  EXPECT_EQ(h.cameras, 1u);
  EXPECT_EQ(h.violating, (std::vector<std::uint32_t>{1, 0, 3}));
  EXPECT_EQ(h.exposed_rays, (std::vector<std::uint64_t>{40, 0, 3000}));
  EXPECT_EQ(h.region_seen, (std::vector<RegionSeen>{{0, 1}, {0, 1}, {1, 3}}));
  EXPECT_EQ(h.sighting_words, (std::vector<std::uint32_t>{1, 1, 0, 1, 2, 0, 1, 2, 1, 1}));
  LabelFocus desk;
  desk.regions = {0, 1};
  const EdgeLabels d = focusLabels(both, 2, desk);
  EXPECT_EQ(d.violating, (std::vector<std::uint32_t>{0, 0, 3}));
  EXPECT_EQ(d.exposed_rays, (std::vector<std::uint64_t>{0, 0, 0}));  // rays are not per region
  EXPECT_EQ(d.region_seen, (std::vector<RegionSeen>{{1, 3}}));
  // Focused labels are labels: they write and read back.
  LabelInfo one = raysInfo();
  EXPECT_EQ(parseLabels(serializeLabels(one, h), "h.labels").labels, h);
  LabelFocus none;
  none.cameras = {2};
  EXPECT_THROW(focusLabels(both, 2, none), std::invalid_argument);
}

}  // namespace
}  // namespace privmap::batch
