#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <random>

#include "../test_support.hpp"
#include "privmap/kernels/embree_device.hpp"
#include "privmap/kernels/kinematic_tree.hpp"
#include "privmap/scenes/occluders.hpp"
#include "privmap/scenes/scene.hpp"

namespace privmap::scenes {
namespace {

using kernels::PoseVisibility;
using kernels::VisibilityKernel;
using kernels::VisibilityModel;
using kernels::VisibilitySettings;

// The camera at eye height at the origin, looking along +x.
const Eigen::Vector3d kApex(0, 0, 1.64);

Eigen::Matrix3d lookAlongX() {
  Eigen::Matrix3d f;
  f.col(0) = Eigen::Vector3d(0, -1, 0);
  f.col(1) = Eigen::Vector3d(0, 0, -1);
  f.col(2) = Eigen::Vector3d(1, 0, 0);  // viewing axis
  return f;
}

struct Fixture {
  test::TempDir dir;
  std::shared_ptr<const kernels::EmbreeDevice> device =
      std::make_shared<const kernels::EmbreeDevice>();

  Scene scene(const std::string& body) {
    const auto path =
        dir.write("s.yaml", "robot: " + (test::testData() / "two_link.yaml").string() +
                                "\ngroups: [arm]\n" + body);
    return loadScene(path);
  }
  PoseVisibility look(const Scene& s, VisibilitySettings settings = {}) {
    const VisibilityKernel k = visibilityKernel(s, device, settings);
    auto ws = k.makeWorkspace();
    auto out = k.makeResult();
    k.evaluate(kApex, lookAlongX(), ws, out);
    return out;
  }
};

std::string human(const std::string& name, double x, double y, double privacy) {
  return "  - {name: " + name + ", pose: {xyz: [" + std::to_string(x) + ", " + std::to_string(y) +
         ", 0], yaw: 3.14159265}, privacy_radius: " + std::to_string(privacy) + "}\n";
}

TEST(VisibilityScenes, PersonDirectlyBehindAnotherIsHidden) {
  Fixture f;
  const Scene alone = f.scene("humans:\n" + human("far", 1.8, 0, 0.15));
  const auto seen_alone = f.look(alone);
  ASSERT_EQ(seen_alone.seen, (std::vector<std::uint32_t>{0})) << "the far person alone is seen";

  const Scene both = f.scene("humans:\n" + human("near", 0.7, 0, 0.4) + human("far", 1.8, 0, 0.15));
  const auto out = f.look(both);
  EXPECT_EQ(out.seen, (std::vector<std::uint32_t>{0})) << "only the near person is seen";
  // Without occlusion both are.
  VisibilitySettings off;
  off.occlusion = false;
  EXPECT_EQ(f.look(both, off).seen, (std::vector<std::uint32_t>{0, 1}));
}

TEST(VisibilityScenes, WallBetweenCameraAndPersonHidesThem) {
  Fixture f;
  const std::string person = "humans:\n" + human("p", 1.5, 0, 0.4);
  ASSERT_EQ(f.look(f.scene(person)).seen, (std::vector<std::uint32_t>{0}));
  const Scene walled = f.scene(person +
                               "obstacles:\n  - {name: wall, type: box, size: [0.05, 4, 3], "
                               "pose: {xyz: [0.7, 0, 1.5]}}\n");
  const auto out = f.look(walled);
  EXPECT_TRUE(out.seen.empty());
  EXPECT_EQ(out.exposure, 0.0);
  VisibilitySettings analytic;
  analytic.model = VisibilityModel::Analytic;
  EXPECT_EQ(f.look(walled, analytic).seen, (std::vector<std::uint32_t>{0})) << "no occlusion there";
}

TEST(VisibilityScenes, PersonHalfHiddenBehindAPillarIsSeenWithLowerExposure) {
  Fixture f;
  const std::string person = "humans:\n" + human("p", 1.6, 0, 0.4);
  const auto open = f.look(f.scene(person));
  ASSERT_EQ(open.seen, (std::vector<std::uint32_t>{0}));
  const auto hidden =
      f.look(f.scene(person + "obstacles:\n  - {name: pillar, type: cylinder, radius: 0.12, "
                              "length: 3.0, pose: {xyz: [0.8, 0.1, 1.5]}}\n"));
  ASSERT_EQ(hidden.seen, (std::vector<std::uint32_t>{0}));
  EXPECT_GT(hidden.exposure, 0.1 * open.exposure);
  EXPECT_LT(hidden.exposure, 0.8 * open.exposure);
  EXPECT_LT(hidden.rays_seen[0], open.rays_seen[0]);
}

TEST(VisibilityScenes, PersonBeyondTheRangeIsUnseen) {
  Fixture f;
  // Head 2.6 m away, privacy sphere 0.4: its near side at 2.2 m, beyond the 2 m range.
  const Scene far = f.scene("humans:\n" + human("p", 2.6, 0, 0.4));
  EXPECT_TRUE(f.look(far).seen.empty());
  VisibilitySettings analytic;
  analytic.model = VisibilityModel::Analytic;
  EXPECT_TRUE(f.look(far, analytic).seen.empty());
  // 0.3 m closer, the sphere reaches into the range.
  EXPECT_EQ(f.look(f.scene("humans:\n" + human("p", 2.3, 0, 0.4))).seen,
            (std::vector<std::uint32_t>{0}));
}

// Random group configurations within the bounds, through FK, to camera poses.
std::vector<std::pair<Eigen::Vector3d, Eigen::Matrix3d>> randomCameraPoses(const Scene& scene,
                                                                           const std::string& group,
                                                                           std::size_t n) {
  const roadmap::PlanningGroup g = scene.group(group);
  const roadmap::RobotModel& robot = *scene.robot;
  std::mt19937_64 rng(99);
  Eigen::VectorXd full = scene.fixed_configuration;
  std::vector<Eigen::Isometry3d> links(robot.tree().linkCount());
  std::vector<std::pair<Eigen::Vector3d, Eigen::Matrix3d>> out;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < g.dimension(); ++j)
      full[g.variables[j]] = std::uniform_real_distribution<double>(g.lower[j], g.upper[j])(rng);
    kernels::forwardKinematics(robot.tree(), full.data(), links.data());
    const roadmap::CameraPose cam = roadmap::cameraPose(g.camera, links.data());
    out.emplace_back(cam.position, cam.frame);
  }
  return out;
}

TEST(VisibilityScenes, RaysAgreeWithTheAnalyticModelOnTheShippedScenes) {
  auto device = std::make_shared<const kernels::EmbreeDevice>();
  for (const auto& [file, group] : {std::pair{"navigation_9.yaml", "base_head"},
                                    std::pair{"manipulation_3.yaml", "arm_torso"}}) {
    const Scene scene = loadScene(test::shippedScene(file));
    VisibilitySettings rays_s;
    rays_s.occlusion = false;
    VisibilitySettings analytic_s;
    analytic_s.model = VisibilityModel::Analytic;
    const VisibilityKernel rays = visibilityKernel(scene, device, rays_s);
    const VisibilityKernel analytic = visibilityKernel(scene, device, analytic_s);
    auto ws = rays.makeWorkspace();
    auto a = rays.makeResult(), b = analytic.makeResult();
    const auto poses = randomCameraPoses(scene, group, 5000);
    std::size_t agree = 0, seen = 0;
    for (const auto& [apex, frame] : poses) {
      rays.evaluate(apex, frame, ws, a);
      analytic.evaluate(apex, frame, ws, b);
      agree += a.seen == b.seen;
      seen += !b.seen.empty();
      EXPECT_TRUE(std::includes(b.seen.begin(), b.seen.end(), a.seen.begin(), a.seen.end()));
    }
    EXPECT_GT(seen, 300u) << file;
    EXPECT_GE(static_cast<double>(agree) / poses.size(), 0.995) << file;
  }
}

TEST(VisibilityScenes, OccludersCoverEveryObstacleAndHuman) {
  const Scene scene = loadScene(test::shippedScene("navigation_9.yaml"));
  const auto occ = buildOccluders(scene, std::make_shared<const kernels::EmbreeDevice>());
  // Two benches as 12 triangles each, nine human meshes, the pillar as a cylinder, the floor.
  std::size_t human_triangles = 0;
  EXPECT_EQ(occ->cylinderCount(), 1u);
  EXPECT_EQ(occ->ballCount(), 0u);
  EXPECT_EQ(occ->floorHeight(), 0.0);
  human_triangles = occ->triangleCount() - 24;
  EXPECT_EQ(human_triangles % 9, 0u);
  EXPECT_GT(human_triangles, 9u * 500u);
  const auto spheres = regionSpheres(scene);
  ASSERT_EQ(spheres.size(), scene.regions.size());
  EXPECT_EQ(spheres.center(3), scene.regions[3].center);
  EXPECT_EQ(spheres.r[3], scene.regions[3].radius);
}

TEST(VisibilityScenes, ZeroRaysIsAnInputError) {
  const Scene scene = loadScene(test::shippedScene("manipulation_1.yaml"));
  VisibilitySettings s;
  s.rays = 0;
  test::expectInputError(
      [&] { visibilityKernel(scene, std::make_shared<const kernels::EmbreeDevice>(), s); },
      {"rays"});
}

}  // namespace
}  // namespace privmap::scenes
