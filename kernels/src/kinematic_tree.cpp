#include "privmap/kernels/kinematic_tree.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace privmap::kernels {

namespace {

[[noreturn]] void invalid(std::size_t link, const std::string& what) {
  throw std::invalid_argument("KinematicTree::addLink: link " + std::to_string(link) + ": " + what);
}

// Rotation about the unit axis a by the angle with cosine c and sine s (Rodrigues), written out:
// AngleAxis would re-derive the same terms through a temporary and a generic product.
inline Eigen::Matrix3d axisRotation(const Eigen::Vector3d& a, double c, double s) noexcept {
  const double t = 1.0 - c;
  const double x = a.x(), y = a.y(), z = a.z();
  const double tx = t * x, ty = t * y, tz = t * z;
  const double sx = s * x, sy = s * y, sz = s * z;
  Eigen::Matrix3d r;
  r << tx * x + c, tx * y - sz, tx * z + sy,  //
      tx * y + sz, ty * y + c, ty * z - sx,   //
      tx * z - sy, ty * z + sx, tz * z + c;
  return r;
}

// out = m * R(e_k, q) for a coordinate axis e_k (sign folded into s): only two columns mix.
// URDF joints are nearly always about x, y or z, so this is the common path.
template <typename In>
inline void rotateColumns(const In& m, int k, double c, double s, Eigen::Matrix3d& out) noexcept {
  const int i = (k + 1) % 3;
  const int j = (k + 2) % 3;
  out.col(k) = m.col(k);
  out.col(i) = c * m.col(i) + s * m.col(j);
  out.col(j) = c * m.col(j) - s * m.col(i);
}

template <typename T>
void reserveOneMore(std::vector<T>& v) {
  if (v.size() == v.capacity()) v.reserve(v.empty() ? 16 : 2 * v.capacity());
}

// Index of the coordinate axis a equals up to sign, or -1.
inline int coordinateAxis(const Eigen::Vector3d& a) noexcept {
  for (int k = 0; k < 3; ++k) {
    if (a[(k + 1) % 3] == 0.0 && a[(k + 2) % 3] == 0.0) return k;
  }
  return -1;
}

}  // namespace

std::int32_t KinematicTree::addLink(std::int32_t parent_link, const Eigen::Isometry3d& origin,
                                    JointKind joint_kind, const Eigen::Vector3d& joint_axis,
                                    std::int32_t joint_variable) {
  const std::size_t index = linkCount();
  if (index >= static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max())) {
    invalid(index, "too many links");
  }
  if (index == 0) {
    if (parent_link != -1) invalid(index, "the root must have parent -1");
    if (joint_kind != JointKind::Fixed) invalid(index, "the root joint must be fixed");
  } else if (parent_link < 0 || static_cast<std::size_t>(parent_link) >= index) {
    invalid(index, "parent " + std::to_string(parent_link) + " does not precede the link");
  }
  if (!origin.matrix().allFinite()) invalid(index, "joint origin is not finite");

  Eigen::Vector3d unit_axis = Eigen::Vector3d::Zero();
  if (joint_kind == JointKind::Fixed) {
    if (joint_variable != -1) invalid(index, "a fixed joint takes variable -1");
  } else {
    if (joint_kind != JointKind::Revolute && joint_kind != JointKind::Prismatic) {
      invalid(index, "unknown joint kind");
    }
    if (joint_variable != static_cast<std::int64_t>(variable_count)) {
      invalid(index, "variable " + std::to_string(joint_variable) + " is out of order (expected " +
                         std::to_string(variable_count) + ")");
    }
    const double norm = joint_axis.norm();
    if (!std::isfinite(norm) || norm <= 1e-12) invalid(index, "joint axis is zero or not finite");
    unit_axis = joint_axis / norm;
  }

  // Grow every array first so a bad_alloc cannot leave them with different lengths.
  reserveOneMore(parent);
  reserveOneMore(joint_origin);
  reserveOneMore(kind);
  reserveOneMore(axis);
  reserveOneMore(variable);
  parent.push_back(parent_link);
  joint_origin.push_back(origin);
  kind.push_back(joint_kind);
  axis.push_back(unit_axis);
  variable.push_back(joint_variable);
  if (joint_kind != JointKind::Fixed) ++variable_count;
  return static_cast<std::int32_t>(index);
}

void forwardKinematics(const KinematicTree& tree, const double* q,
                       Eigen::Isometry3d* link_poses) noexcept {
  const std::size_t n = tree.linkCount();
  if (n == 0) return;
  link_poses[0] = tree.joint_origin[0];

  for (std::size_t i = 1; i < n; ++i) {
    const Eigen::Isometry3d& origin = tree.joint_origin[i];
    // Fold the joint motion into the origin first: that work does not depend on the parent,
    // so it overlaps the previous link's product instead of lengthening the chain.
    Eigen::Matrix3d local_r;
    Eigen::Vector3d local_t = origin.translation();
    const JointKind kind = tree.kind[i];
    if (kind == JointKind::Revolute) {
      const Eigen::Vector3d& a = tree.axis[i];
      const double angle = q[tree.variable[i]];
      const double s = std::sin(angle);  // the pair compiles to one sincos call
      const double c = std::cos(angle);
      if (const int k = coordinateAxis(a); k >= 0) {
        rotateColumns(origin.linear(), k, c, a[k] > 0.0 ? s : -s, local_r);  // R(-e,q) = R(e,-q)
      } else {
        local_r.noalias() = origin.linear() * axisRotation(a, c, s);
      }
    } else {
      local_r = origin.linear();
      if (kind == JointKind::Prismatic) {
        local_t.noalias() += origin.linear() * (tree.axis[i] * q[tree.variable[i]]);
      }
    }

    const Eigen::Isometry3d& up = link_poses[tree.parent[i]];
    Eigen::Isometry3d& pose = link_poses[i];
    pose.linear().noalias() = up.linear() * local_r;
    pose.translation().noalias() = up.linear() * local_t;
    pose.translation() += up.translation();
    pose.makeAffine();  // the caller's buffer may be uninitialised
  }
}

}  // namespace privmap::kernels
