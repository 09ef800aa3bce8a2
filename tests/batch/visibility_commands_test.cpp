#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <sstream>

#include "../test_support.hpp"
#include "privmap/bench/bench_visibility.hpp"
#include "privmap/cli/inspect_visibility.hpp"

namespace privmap::batch {
namespace {

using nlohmann::json;

std::vector<json> parseLines(const std::string& text) {
  std::vector<json> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(json::parse(line));
  return lines;
}

TEST(InspectVisibility, OneLinePerRowWithSeenExposureAndRayCounts) {
  test::TempDir dir;
  // The arm swept upwards: somewhere along the sweep the tool camera looks at alice's head.
  std::string csv = "shoulder,elbow\n";
  for (int i = 0; i <= 12; ++i) csv += "0," + std::to_string(-0.1 * i) + "\n";
  dir.write("c.csv", csv);
  std::ostringstream out;
  inspectVisibility(test::testData() / "tiny_scene.yaml", "arm", dir / "c.csv",
                    kernels::VisibilitySettings{}, out);
  const auto lines = parseLines(out.str());
  ASSERT_EQ(lines.size(), 13u);
  bool saw_alice = false;
  for (std::size_t r = 0; r < lines.size(); ++r) {
    const json& l = lines[r];
    EXPECT_EQ(l["row"], r);
    EXPECT_EQ(l["model"], "rays");
    EXPECT_EQ(l["occlusion"], true);
    EXPECT_EQ(l["rays"], kernels::kDefaultRayCount);
    EXPECT_EQ(l["camera"]["xyz"].size(), 3u);
    ASSERT_EQ(l["rays_seen"].size(), 2u);  // alice's head and the desk
    const double exposure = l["exposure"];
    EXPECT_GE(exposure, 0.0);
    EXPECT_LE(exposure, 1.0);
    for (const auto& s : l["seen"]) {
      EXPECT_GT(l["rays_seen"][s.get<std::size_t>()].get<int>(), 0);
      saw_alice = saw_alice || s == 0;
    }
    EXPECT_EQ(l["seen"].empty(), exposure == 0.0);
  }
  EXPECT_TRUE(saw_alice);

  kernels::VisibilitySettings analytic;
  analytic.model = kernels::VisibilityModel::Analytic;
  std::ostringstream a;
  inspectVisibility(test::testData() / "tiny_scene.yaml", "arm", dir / "c.csv", analytic, a);
  const auto alines = parseLines(a.str());
  ASSERT_EQ(alines.size(), 13u);
  EXPECT_TRUE(alines[0]["exposure"].is_null());
  EXPECT_TRUE(alines[0]["rays_seen"].is_null());
  // The analytic model ignores occlusion, so it sees at least what the rays see.
  for (std::size_t r = 0; r < lines.size(); ++r)
    for (const auto& s : lines[r]["seen"])
      EXPECT_NE(std::find(alines[r]["seen"].begin(), alines[r]["seen"].end(), s),
                alines[r]["seen"].end());
}

TEST(InspectVisibility, BadInputPrintsNothing) {
  test::TempDir dir;
  dir.write("bad.csv", "shoulder,knee\n0,0\n");
  std::ostringstream out;
  test::expectInputError(
      [&] {
        inspectVisibility(test::testData() / "tiny_scene.yaml", "arm", dir / "bad.csv",
                          kernels::VisibilitySettings{}, out);
      },
      {"bad.csv", "knee"});
  dir.write("good.csv", "shoulder,elbow\n0,0\n");
  kernels::VisibilitySettings zero;
  zero.rays = 0;
  test::expectInputError(
      [&] {
        inspectVisibility(test::testData() / "tiny_scene.yaml", "arm", dir / "good.csv", zero, out);
      },
      {"rays"});
  EXPECT_TRUE(out.str().empty());
}

TEST(BenchVisibility, QuickReportHasTheCurveAndTheRatios) {
  const json r = benchVisibility(true);
  for (const char* group : {"base_head", "arm_torso"}) {
    const json& g = r.at(group);
    ASSERT_EQ(g.at("agreement").size(), 9u);  // 16 ... 4096
    double previous_depth = 1e9;
    for (const json& point : g["agreement"]) {
      EXPECT_EQ(point["rays_saw_more"], 0) << "rays saw a region the analytic model did not";
      EXPECT_GE(point["agreement"].get<double>(), 0.9);
      previous_depth = std::min(previous_depth, point["max_missed_depth_m"].get<double>());
    }
    EXPECT_LT(previous_depth, 0.02);
    const json& s = g.at("speed");
    EXPECT_EQ(s["answers_equal_exhaustive_reference"], 1.0);
    EXPECT_EQ(s["answers_equal_single_rays"], 1.0);
    EXPECT_EQ(s["answers_equal_packet8"], 1.0);
    for (const char* key :
         {"a_kernel_vs_raw_embree_rays_per_second", "b_kernel_vs_all_rays_bound_poses_per_second",
          "c_analytic_poses_per_second"})
      EXPECT_GT(s.at(key).get<double>(), 0.0) << key;
  }
}

}  // namespace
}  // namespace privmap::batch
