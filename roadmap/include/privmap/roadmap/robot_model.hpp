#pragma once
// The robot: kinematic tree, joint limits and collision spheres from a URDF (through
// urdfdom), plus what URDF cannot say, from the robot description YAML beside it:
// planning groups with their cameras, a planar base, named states, the allowed-collision list.

#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "privmap/kernels/kinematic_tree.hpp"
#include "privmap/kernels/robot_spheres.hpp"

namespace privmap::yaml {
class YamlNode;
}

namespace privmap::roadmap {

/// One configuration variable: a non-fixed URDF joint, or a virtual planar-base joint.
struct Variable {
  std::string name;
  double lower = 0.0;  ///< continuous joints: -pi; planar base x/y: -inf until a scene bounds it
  double upper = 0.0;
  bool continuous = false;
  double default_value = 0.0;  ///< inside the bounds (0 clamped into them)
};

/// A camera rigidly attached to a link, looking along `axis` (unit, in the link frame).
struct CameraMount {
  std::int32_t link = -1;
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  /// Link frame <- camera frame, whose +z is `axis` (the frame ray bundles are laid out in).
  Eigen::Matrix3d camera_in_link = Eigen::Matrix3d::Identity();
};

/// A camera the robot description names (`cameras:`), for labelling with several cameras.
struct NamedCamera {
  std::string name;
  CameraMount mount;
};

/// A planning group: the variables a planner moves, in order, and the camera it carries.
struct PlanningGroup {
  std::string name;
  std::vector<std::int32_t> variables;  ///< indices into RobotModel::variables()
  Eigen::VectorXd lower, upper;         ///< per group variable
  CameraMount camera;
  std::size_t dimension() const noexcept { return variables.size(); }
};

/// Why a pair of links need not be checked against each other.
struct AllowedCollision {
  std::int32_t link_a = -1;
  std::int32_t link_b = -1;
  std::string reason;  ///< "adjacent", "never", "always", "default"
};

class RobotModel {
 public:
  /// Loads a robot description YAML (which names its URDF). Throws InputError naming the file
  /// and field on any problem: unreadable file, URDF rejected by urdfdom, unknown joint or link,
  /// non-sphere collision geometry.
  /// with_allowed_collisions = false skips the allowed-collision file (for its generator).
  static RobotModel load(const std::filesystem::path& description,
                         bool with_allowed_collisions = true);

  /// Builds a model from a URDF alone (no groups, no planar base unless base_link is given).
  static RobotModel fromUrdf(const std::filesystem::path& urdf,
                             const std::string& planar_base_link = "");

  const std::string& name() const noexcept { return name_; }
  const std::filesystem::path& descriptionPath() const noexcept { return description_path_; }
  const std::filesystem::path& urdfPath() const noexcept { return urdf_path_; }

  const kernels::KinematicTree& tree() const noexcept { return tree_; }
  const kernels::LinkSpheres& spheres() const noexcept { return spheres_; }

  /// Link names by tree index; virtual links (world, planar base) are flagged.
  const std::vector<std::string>& linkNames() const noexcept { return link_names_; }
  bool isVirtualLink(std::int32_t link) const noexcept { return link_is_virtual_[link]; }
  /// The joint name that moves link i into its parent ("" for the root).
  const std::vector<std::string>& jointNames() const noexcept { return joint_names_; }

  const std::vector<Variable>& variables() const noexcept { return variables_; }
  std::size_t variableCount() const noexcept { return variables_.size(); }

  /// -1 when absent.
  std::int32_t linkIndex(const std::string& name) const noexcept;
  std::int32_t variableIndex(const std::string& name) const noexcept;

  const std::map<std::string, PlanningGroup>& groups() const noexcept { return groups_; }
  /// The named cameras, in file order.
  const std::vector<NamedCamera>& cameras() const noexcept { return cameras_; }
  /// Throws InputError listing the known groups when absent.
  const PlanningGroup& group(const std::string& name) const;

  /// Named full configurations ("tucked", ...), variables not named take their default.
  const std::map<std::string, Eigen::VectorXd>& namedStates() const noexcept {
    return named_states_;
  }
  Eigen::VectorXd defaultConfiguration() const;

  const std::vector<AllowedCollision>& allowedCollisions() const noexcept { return allowed_; }
  bool isCollisionAllowed(std::int32_t a, std::int32_t b) const noexcept;
  /// Links that may rest on the floor (wheels, base): exempt from the floor test.
  bool touchesFloor(std::int32_t link) const noexcept { return floor_contact_[link]; }

  /// Links connected by a joint (through links without spheres): always allowed to touch.
  std::vector<std::pair<std::int32_t, std::int32_t>> adjacentLinkPairs() const;

  /// Replaces the allowed-collision list (used by the generator of that list).
  void setAllowedCollisions(std::vector<AllowedCollision> allowed);

 private:
  std::string name_;
  std::filesystem::path description_path_, urdf_path_;
  kernels::KinematicTree tree_;
  kernels::LinkSpheres spheres_;
  std::vector<std::string> link_names_, joint_names_;
  std::vector<bool> link_is_virtual_;
  std::vector<Variable> variables_;
  std::map<std::string, PlanningGroup> groups_;
  std::vector<NamedCamera> cameras_;
  std::map<std::string, Eigen::VectorXd> named_states_;
  std::vector<AllowedCollision> allowed_;
  std::vector<std::vector<bool>> allowed_matrix_;
  std::vector<bool> floor_contact_;
};

/// World pose of a group's camera and its unit viewing direction.
struct CameraPose {
  Eigen::Vector3d position;
  Eigen::Quaterniond orientation;  ///< of the camera's link
  Eigen::Vector3d axis;            ///< unit viewing direction in the world
  Eigen::Matrix3d frame;           ///< world <- camera frame; frame.col(2) == axis
};

/// The `link` and `axis` fields of a camera mount in a robot description or scene (InputError
/// at the field for an unknown link or a zero axis; other fields are the caller's to check).
CameraMount readCameraMount(const yaml::YamlNode& node, const RobotModel& robot);

CameraPose cameraPose(const CameraMount& mount, const Eigen::Isometry3d* link_poses) noexcept;
/// The same from the pose of the camera's link alone.
CameraPose cameraPose(const CameraMount& mount, const Eigen::Isometry3d& link_pose) noexcept;

}  // namespace privmap::roadmap
