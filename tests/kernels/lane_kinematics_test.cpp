// The lanes' forward kinematics against the scalar forwardKinematics: the same bits, on random
// trees with every joint kind, coordinate and oblique axes, on both instruction sets.
#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <vector>

#include "privmap/kernels/kinematic_tree.hpp"
#include "privmap/kernels/lane_collision.hpp"

namespace privmap::kernels {
namespace {

using Eigen::Isometry3d;
using Eigen::Vector3d;

/// A random tree of `links` links: random parents, origins, joint kinds and axes (half of
/// them ±e_k, the others oblique).
KinematicTree randomTree(std::mt19937_64& rng, int links) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  KinematicTree tree;
  tree.addLink(-1, Isometry3d::Identity(), JointKind::Fixed, Vector3d::Zero(), -1);
  std::int32_t variable = 0;
  for (int i = 1; i < links; ++i) {
    Isometry3d origin = Isometry3d::Identity();
    origin.linear() = Eigen::AngleAxisd(3.0 * u(rng), Vector3d(u(rng), u(rng), u(rng)).normalized())
                          .toRotationMatrix();
    origin.translation() = Vector3d(u(rng), u(rng), u(rng));
    const int kind = static_cast<int>(rng() % 3);
    Vector3d axis = Vector3d(u(rng), u(rng), u(rng)).normalized();
    if (rng() % 2) axis = (rng() % 2 ? 1.0 : -1.0) * Vector3d::Unit(static_cast<int>(rng() % 3));
    const auto parent = static_cast<std::int32_t>(rng() % static_cast<std::uint64_t>(i));
    if (kind == 0) {
      tree.addLink(parent, origin, JointKind::Fixed, Vector3d::Zero(), -1);
    } else {
      tree.addLink(parent, origin, kind == 1 ? JointKind::Revolute : JointKind::Prismatic, axis,
                   variable++);
    }
  }
  return tree;
}

bool sameBits(const Isometry3d& a, const Isometry3d& b) {
  return std::memcmp(a.matrix().data(), b.matrix().data(), 16 * sizeof(double)) == 0;
}

/// Lane poses of random configurations of some of the tree's variables, each against the
/// scalar FK of the same full configuration.
void expectScalarBits(LaneIsa isa) {
  const LaneIsa before = laneIsa();
  setLaneIsa(isa);
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> angle(-3.2, 3.2);
  for (int trial = 0; trial < 40; ++trial) {
    const KinematicTree tree = randomTree(rng, 4 + trial % 20);
    const std::size_t vars = tree.variable_count;
    std::vector<double> fixed(vars);
    for (double& v : fixed) v = angle(rng);
    std::vector<std::int32_t> lane_vars;
    for (std::size_t v = 0; v < vars; ++v)
      if (rng() % 3) lane_vars.push_back(static_cast<std::int32_t>(v));
    const LaneKinematics lanes(tree, fixed, lane_vars);
    auto ws = lanes.makeWorkspace();
    std::vector<double> q(lane_vars.size() * kLanes);
    for (double& v : q) v = angle(rng);
    lanes.compute(q.data(), ws);
    std::vector<Isometry3d> poses(tree.linkCount());
    for (std::size_t k = 0; k < kLanes; ++k) {
      std::vector<double> full = fixed;
      for (std::size_t i = 0; i < lane_vars.size(); ++i) full[lane_vars[i]] = q[i * kLanes + k];
      forwardKinematics(tree, full.data(), poses.data());
      for (std::size_t l = 0; l < tree.linkCount(); ++l) {
        ASSERT_TRUE(sameBits(LaneKinematics::pose(ws, static_cast<std::int32_t>(l), k), poses[l]))
            << "trial " << trial << " lane " << k << " link " << l << "\n"
            << LaneKinematics::pose(ws, static_cast<std::int32_t>(l), k).matrix() << "\nscalar\n"
            << poses[l].matrix();
      }
    }
  }
  setLaneIsa(before);
}

TEST(LaneKinematics, PortableLanesGiveTheScalarPosesBitForBit) {
  expectScalarBits(LaneIsa::Portable);
}

TEST(LaneKinematics, Avx512LanesGiveTheScalarPosesBitForBit) {
  if (!cpuHasAvx512F()) GTEST_SKIP() << "this CPU has no AVX-512F";
  expectScalarBits(LaneIsa::Avx512);
}

TEST(LaneKinematics, WantedLinksBringTheirAncestorsOnly) {
  std::mt19937_64 rng(3);
  const KinematicTree tree = randomTree(rng, 30);
  std::vector<std::int32_t> all(tree.variable_count);
  for (std::size_t v = 0; v < all.size(); ++v) all[v] = static_cast<std::int32_t>(v);
  const std::vector<double> fixed(tree.variable_count, 0.1);
  const std::int32_t leaf = 29;
  const LaneKinematics chain(tree, fixed, all, {&leaf, 1});
  std::size_t depth = 0;
  for (std::int32_t a = leaf; a > 0; a = tree.parent[a]) ++depth;
  EXPECT_LE(chain.movingLinkCount(), depth);
  std::size_t moving = 0;  // links with a joint variable on their path to the root
  std::vector<bool> moves(tree.linkCount(), false);
  for (std::size_t l = 1; l < tree.linkCount(); ++l) {
    moves[l] = moves[tree.parent[l]] || tree.variable[l] >= 0;
    moving += moves[l];
  }
  EXPECT_EQ(LaneKinematics(tree, fixed, all).movingLinkCount(), moving);
}

TEST(LaneKinematics, RefusesBadSizesAndIndices) {
  std::mt19937_64 rng(5);
  const KinematicTree tree = randomTree(rng, 8);
  const std::vector<double> fixed(tree.variable_count, 0.0);
  const std::int32_t bad[] = {static_cast<std::int32_t>(tree.variable_count)};
  EXPECT_THROW(LaneKinematics(tree, std::vector<double>(tree.variable_count + 1), {}),
               std::invalid_argument);
  EXPECT_THROW(LaneKinematics(tree, fixed, bad), std::invalid_argument);
  const std::int32_t link = 99;
  EXPECT_THROW(LaneKinematics(tree, fixed, {}, {&link, 1}), std::invalid_argument);
}

TEST(LaneIsa, OnlyACpuWithAvx512FCanChooseIt) {
  const LaneIsa before = laneIsa();
  setLaneIsa(LaneIsa::Portable);
  EXPECT_EQ(laneIsa(), LaneIsa::Portable);
  if (!cpuHasAvx512F()) EXPECT_THROW(setLaneIsa(LaneIsa::Avx512), std::invalid_argument);
  setLaneIsa(before);
  EXPECT_STREQ(laneIsaName(LaneIsa::Avx512), "avx512");
}

}  // namespace
}  // namespace privmap::kernels
