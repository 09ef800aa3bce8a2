#include "privmap/kernels/kinematic_tree.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>
#include <vector>

namespace privmap::kernels {
namespace {

using Eigen::Isometry3d;
using Eigen::Matrix3d;
using Eigen::Vector3d;

constexpr double kPi = std::numbers::pi;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

Isometry3d transform(const Vector3d& t, const Matrix3d& r = Matrix3d::Identity()) {
  Isometry3d m = Isometry3d::Identity();
  m.linear() = r;
  m.translation() = t;
  return m;
}

Matrix3d rot(const Vector3d& axis, double angle) {
  return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
}

void expectPoseNear(const Isometry3d& actual, const Isometry3d& expected, double tol) {
  EXPECT_LE((actual.matrix() - expected.matrix()).cwiseAbs().maxCoeff(), tol)
      << "actual\n"
      << actual.matrix() << "\nexpected\n"
      << expected.matrix();
}

// Root, revolute z, prismatic x (joint frame rotated about x), revolute y (frame rotated
// about z): every joint kind, with origins that rotate.
KinematicTree threeLinkChain() {
  KinematicTree tree;
  tree.addLink(-1, Isometry3d::Identity(), JointKind::Fixed, Vector3d::Zero(), -1);
  tree.addLink(0, transform({0, 0, 1}), JointKind::Revolute, Vector3d::UnitZ(), 0);
  tree.addLink(1, transform({1, 0, 0}, rot(Vector3d::UnitX(), kPi / 2)), JointKind::Prismatic,
               Vector3d::UnitX(), 1);
  tree.addLink(2, transform({0, 0, 0.5}, rot(Vector3d::UnitZ(), kPi / 2)), JointKind::Revolute,
               Vector3d::UnitY(), 2);
  return tree;
}

TEST(KinematicTree, ThreeLinkChainMatchesHandComputedPoses) {
  const KinematicTree tree = threeLinkChain();
  ASSERT_EQ(tree.linkCount(), 4u);
  ASSERT_EQ(tree.variable_count, 3u);

  const double q[] = {kPi / 2, 0.3, kPi / 2};
  std::vector<Isometry3d> poses(tree.linkCount());
  forwardKinematics(tree, q, poses.data());

  Matrix3d r1;  // Rz(90)
  r1 << 0, -1, 0, 1, 0, 0, 0, 0, 1;
  Matrix3d r2;  // Rz(90) Rx(90): x -> y, y -> z, z -> x
  r2 << 0, 0, 1, 1, 0, 0, 0, 1, 0;
  Matrix3d r3;  // r2 Rz(90) Ry(90)
  r3 << -1, 0, 0, 0, -1, 0, 0, 0, 1;

  constexpr double kTol = 1e-15;
  expectPoseNear(poses[0], Isometry3d::Identity(), 0.0);
  expectPoseNear(poses[1], transform({0, 0, 1}, r1), kTol);
  // Slide 0.3 along the joint x axis, which is world y after Rz(90).
  expectPoseNear(poses[2], transform({0, 1.3, 1}, r2), kTol);
  // Offset 0.5 along link-2 z, which is world x.
  expectPoseNear(poses[3], transform({0.5, 1.3, 1}, r3), kTol);
  EXPECT_LT((poses[3] * Vector3d(1, 0, 0) - Vector3d(-0.5, 1.3, 1)).norm(), kTol);
}

TEST(KinematicTree, ThreeLinkChainAtASecondConfiguration) {
  const KinematicTree tree = threeLinkChain();
  const double q[] = {0.0, -0.2, 0.0};
  std::vector<Isometry3d> poses(tree.linkCount());
  forwardKinematics(tree, q, poses.data());

  const Matrix3d rx = rot(Vector3d::UnitX(), kPi / 2);
  constexpr double kTol = 1e-15;
  expectPoseNear(poses[1], transform({0, 0, 1}), kTol);
  expectPoseNear(poses[2], transform({0.8, 0, 1}, rx), kTol);
  expectPoseNear(poses[3], transform({0.8, -0.5, 1}, rx * rot(Vector3d::UnitZ(), kPi / 2)), kTol);
}

TEST(KinematicTree, FixedJointsIgnoreTheConfiguration) {
  KinematicTree tree;
  tree.addLink(-1, transform({1, 2, 3}, rot(Vector3d(1, 1, 0), 0.4)), JointKind::Fixed,
               Vector3d::Zero(), -1);
  tree.addLink(0, transform({0, 0, 1}), JointKind::Revolute, Vector3d::UnitZ(), 0);
  const Isometry3d mount = transform({0.1, 0, 0}, rot(Vector3d::UnitY(), 0.7));
  tree.addLink(1, mount, JointKind::Fixed, Vector3d::UnitX(), -1);
  tree.addLink(0, mount, JointKind::Fixed, Vector3d::Zero(), -1);
  EXPECT_EQ(tree.variable_count, 1u);
  EXPECT_EQ(tree.variable[2], -1);
  EXPECT_EQ(tree.axis[2], Vector3d::Zero());

  std::vector<Isometry3d> poses(tree.linkCount());
  const double q = 1.1;
  forwardKinematics(tree, &q, poses.data());
  // The root's pose is its origin; a fixed child is rigidly attached.
  expectPoseNear(poses[0], tree.joint_origin[0], 0.0);
  expectPoseNear(poses[2], poses[1] * mount, 1e-15);
  expectPoseNear(poses[3], poses[0] * mount, 1e-15);
  const Isometry3d link1_at_zero = poses[0] * transform({0, 0, 1});
  EXPECT_GT((poses[1].linear() - link1_at_zero.linear()).norm(), 0.5);
}

TEST(KinematicTree, AxesAreNormalisedAndSignsRespected) {
  KinematicTree tree;
  tree.addLink(-1, Isometry3d::Identity(), JointKind::Fixed, Vector3d::Zero(), -1);
  tree.addLink(0, Isometry3d::Identity(), JointKind::Revolute, Vector3d(0, 0, -3), 0);
  tree.addLink(0, Isometry3d::Identity(), JointKind::Prismatic, Vector3d(0, 2, 0), 1);
  tree.addLink(0, Isometry3d::Identity(), JointKind::Revolute, Vector3d(1, 2, 2), 2);
  EXPECT_EQ(tree.axis[1], Vector3d(0, 0, -1));
  EXPECT_EQ(tree.axis[2], Vector3d(0, 1, 0));
  EXPECT_NEAR(tree.axis[3].norm(), 1.0, 1e-15);

  const double q[] = {0.25, 0.5, -0.8};
  std::vector<Isometry3d> poses(tree.linkCount());
  forwardKinematics(tree, q, poses.data());
  expectPoseNear(poses[1], transform(Vector3d::Zero(), rot(Vector3d::UnitZ(), -0.25)), 1e-15);
  expectPoseNear(poses[2], transform({0, 0.5, 0}), 0.0);
  expectPoseNear(poses[3], transform(Vector3d::Zero(), rot(Vector3d(1, 2, 2), -0.8)), 4e-15);
}

TEST(KinematicTree, AddLinkRejectsMalformedLinks) {
  const Isometry3d id = Isometry3d::Identity();
  KinematicTree tree;
  EXPECT_THROW(tree.addLink(0, id, JointKind::Fixed, Vector3d::Zero(), -1), std::invalid_argument);
  EXPECT_THROW(tree.addLink(-1, id, JointKind::Revolute, Vector3d::UnitZ(), 0),
               std::invalid_argument);
  ASSERT_EQ(tree.addLink(-1, id, JointKind::Fixed, Vector3d::Zero(), -1), 0);
  ASSERT_EQ(tree.addLink(0, id, JointKind::Revolute, Vector3d::UnitZ(), 0), 1);

  // Parent must precede the child; only the root has parent -1.
  EXPECT_THROW(tree.addLink(2, id, JointKind::Fixed, Vector3d::Zero(), -1), std::invalid_argument);
  EXPECT_THROW(tree.addLink(7, id, JointKind::Fixed, Vector3d::Zero(), -1), std::invalid_argument);
  EXPECT_THROW(tree.addLink(-1, id, JointKind::Fixed, Vector3d::Zero(), -1), std::invalid_argument);
  EXPECT_THROW(tree.addLink(-2, id, JointKind::Fixed, Vector3d::Zero(), -1), std::invalid_argument);

  // Variables: -1 for fixed joints, the next index for moving ones.
  EXPECT_THROW(tree.addLink(1, id, JointKind::Fixed, Vector3d::Zero(), 1), std::invalid_argument);
  EXPECT_THROW(tree.addLink(1, id, JointKind::Revolute, Vector3d::UnitZ(), -1),
               std::invalid_argument);
  EXPECT_THROW(tree.addLink(1, id, JointKind::Revolute, Vector3d::UnitZ(), 0),
               std::invalid_argument);
  EXPECT_THROW(tree.addLink(1, id, JointKind::Prismatic, Vector3d::UnitZ(), 2),
               std::invalid_argument);

  // Axes of moving joints must be usable; origins must be finite.
  EXPECT_THROW(tree.addLink(1, id, JointKind::Revolute, Vector3d::Zero(), 1),
               std::invalid_argument);
  EXPECT_THROW(tree.addLink(1, id, JointKind::Prismatic, Vector3d(kNaN, 0, 1), 1),
               std::invalid_argument);
  Isometry3d bad = id;
  bad.translation().x() = kNaN;
  EXPECT_THROW(tree.addLink(1, bad, JointKind::Fixed, Vector3d::Zero(), -1), std::invalid_argument);
  EXPECT_THROW(tree.addLink(1, id, static_cast<JointKind>(9), Vector3d::UnitZ(), 1),
               std::invalid_argument);

  // Failed calls left the tree untouched.
  EXPECT_EQ(tree.linkCount(), 2u);
  EXPECT_EQ(tree.variable_count, 1u);
  for (const std::size_t n :
       {tree.joint_origin.size(), tree.kind.size(), tree.axis.size(), tree.variable.size()}) {
    EXPECT_EQ(n, 2u);
  }
  EXPECT_EQ(tree.addLink(1, id, JointKind::Prismatic, Vector3d::UnitX(), 1), 2);
  EXPECT_EQ(tree.variable_count, 2u);
}

// Naive reference: recursive composition with Eigen's AngleAxis and Translation.
Isometry3d referencePose(const KinematicTree& tree, const std::vector<double>& q, int link) {
  if (tree.parent[link] < 0) return tree.joint_origin[link];
  Isometry3d motion = Isometry3d::Identity();
  const double v = tree.variable[link] >= 0 ? q[tree.variable[link]] : 0.0;
  if (tree.kind[link] == JointKind::Revolute) {
    motion = Eigen::AngleAxisd(v, tree.axis[link]);
  } else if (tree.kind[link] == JointKind::Prismatic) {
    motion = Eigen::Translation3d(tree.axis[link] * v);
  }
  return referencePose(tree, q, tree.parent[link]) * tree.joint_origin[link] * motion;
}

TEST(KinematicTree, MatchesNaiveReferenceOnRandomTrees) {
  std::mt19937_64 rng(20240611);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_int_distribution<int> kind_pick(0, 2);
  std::uniform_int_distribution<int> axis_pick(0, 6);
  const auto random_rotation = [&] {
    return Eigen::Quaterniond(unit(rng), unit(rng), unit(rng), unit(rng))
        .normalized()
        .toRotationMatrix();
  };

  double worst = 0.0;
  for (int trial = 0; trial < 200; ++trial) {
    KinematicTree tree;
    tree.addLink(-1, transform({unit(rng), unit(rng), unit(rng)}, random_rotation()),
                 JointKind::Fixed, Vector3d::Zero(), -1);
    const int links = 1 + trial % 40;
    for (int i = 1; i < links; ++i) {
      // Mostly chains (deep trees accumulate error), with some branching.
      std::uniform_int_distribution<int> parent_pick(std::max(0, i - 3), i - 1);
      const auto kind = static_cast<JointKind>(kind_pick(rng));
      Vector3d axis;
      const int a = axis_pick(rng);  // coordinate axes (either sign) or a generic one
      if (a < 6) {
        axis = Vector3d::Unit(a % 3) * (a < 3 ? 1.0 : -1.0);
      } else {
        axis = Vector3d(unit(rng), unit(rng), unit(rng));
      }
      const int variable = kind == JointKind::Fixed ? -1 : static_cast<int>(tree.variable_count);
      tree.addLink(parent_pick(rng),
                   transform(0.5 * Vector3d(unit(rng), unit(rng), unit(rng)), random_rotation()),
                   kind, axis, variable);
    }
    std::vector<double> q(tree.variable_count);
    for (double& v : q) v = 4.0 * unit(rng);

    // Stale garbage in the output buffer must not leak into the result.
    std::vector<Isometry3d> poses(tree.linkCount());
    for (Isometry3d& p : poses) p.matrix().setConstant(kNaN);
    forwardKinematics(tree, q.data(), poses.data());

    for (int i = 0; i < static_cast<int>(tree.linkCount()); ++i) {
      const Isometry3d expected = referencePose(tree, q, i);
      const double err = (poses[i].matrix() - expected.matrix()).cwiseAbs().maxCoeff();
      ASSERT_LE(err, 1e-12) << "trial " << trial << " link " << i;
      ASSERT_EQ(poses[i].matrix().row(3), Eigen::RowVector4d(0, 0, 0, 1));
      worst = std::max(worst, err);
    }
  }
  RecordProperty("worst_abs_error", std::to_string(worst));
}

TEST(KinematicTree, EmptyTreeAndRootOnly) {
  KinematicTree empty;
  forwardKinematics(empty, nullptr, nullptr);  // nothing to write

  KinematicTree root;
  const Isometry3d origin = transform({1, 2, 3}, rot(Vector3d::UnitZ(), 0.1));
  root.addLink(-1, origin, JointKind::Fixed, Vector3d::Zero(), -1);
  Isometry3d pose;
  forwardKinematics(root, nullptr, &pose);
  expectPoseNear(pose, origin, 0.0);
}

}  // namespace
}  // namespace privmap::kernels
