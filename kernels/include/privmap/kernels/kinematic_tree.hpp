#pragma once
// Forward kinematics of a kinematic tree stored as flat, index-addressed arrays.
//
// The tree is the constant model (Pinocchio's Model); the caller owns the output buffer
// (the Data), so the hot loop never allocates. Links are in topological order: a link's
// parent always has a smaller index, so one forward pass computes every pose.

#include <Eigen/Geometry>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace privmap::kernels {

enum class JointKind : std::uint8_t {
  Fixed,      ///< rigid: the link moves with its parent
  Revolute,   ///< rotation about `axis` by q radians (URDF revolute and continuous)
  Prismatic,  ///< translation along `axis` by q metres
};

/// A kinematic tree, one entry per link; entry i describes the joint from parent[i] to i.
/// Link 0 is the root (the world frame), with parent -1.
struct KinematicTree {
  std::vector<std::int32_t> parent;             ///< parent link index, -1 for the root
  std::vector<Eigen::Isometry3d> joint_origin;  ///< parent link frame -> joint frame
  std::vector<JointKind> kind;                  ///< joint type
  std::vector<Eigen::Vector3d> axis;            ///< unit axis in the joint frame
  std::vector<std::int32_t> variable;           ///< index into q, -1 for fixed joints
  std::size_t variable_count = 0;               ///< length of the configuration vector

  std::size_t linkCount() const noexcept { return parent.size(); }

  /// Appends a link; returns its index. Throws std::invalid_argument when the parent does not
  /// precede the child or the variable index is out of order.
  ///
  /// The first link is the root: parent -1, a Fixed joint. Every later link needs an earlier
  /// parent. Moving joints take the next variable (0, 1, 2, ... in the order they are added);
  /// fixed joints pass -1. The axis of a moving joint must be finite and non-zero and is stored
  /// normalised; a fixed joint's axis is ignored (stored as zero).
  std::int32_t addLink(std::int32_t parent_link, const Eigen::Isometry3d& origin, JointKind kind,
                       const Eigen::Vector3d& axis, std::int32_t variable);
};

/// World pose of every link for the full configuration q (length tree.variable_count).
/// link_poses must hold tree.linkCount() entries. No allocation, no exceptions.
void forwardKinematics(const KinematicTree& tree, const double* q,
                       Eigen::Isometry3d* link_poses) noexcept;

}  // namespace privmap::kernels
