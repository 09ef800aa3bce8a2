#pragma once
// A scene: the robot and where it stands, the obstacles, the people and their privacy
// regions, and the camera. Loaded from YAML (format in the README); immutable once loaded.

#include <Eigen/Geometry>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "privmap/roadmap/robot_model.hpp"

namespace privmap::scenes {

enum class Shape : std::uint8_t { Box, Sphere, Cylinder, Mesh };

struct Obstacle {
  std::string name;
  Shape shape = Shape::Box;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  ///< box: full extents
  double radius = 0.0;                             ///< sphere, cylinder
  double length = 0.0;                             ///< cylinder, along its local z
  std::filesystem::path mesh;                      ///< mesh: any format assimp reads
  double scale = 1.0;                              ///< mesh: uniform scale
};

struct Human {
  std::string name;
  std::filesystem::path mesh;  ///< the shipped human unless the scene names another
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  double scale = 1.0;          ///< uniform scale of the mesh (height / shipped height)
  Eigen::Vector3d head_local;  ///< head centre in the (unscaled) mesh frame
  double privacy_radius = 0.4;

  Eigen::Vector3d headCenter() const { return pose * (scale * head_local); }
};

/// A privacy sphere; `human` is the owning human's index, or -1 for a free-standing region.
struct PrivacyRegion {
  std::string name;
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  double radius = 0.4;
  std::int32_t human = -1;
};

/// The camera's visible volume: a spherical sector of full angle `fov_deg` and radius `range`.
struct CameraSpec {
  double fov_deg = 42.0;
  double range = 2.0;
  double halfAngle() const noexcept;  ///< radians
};

/// A camera a labelling may look through (docs/cameras.md): the robot description's named
/// cameras and the scene's own `cameras:`, each with its cone.
struct SceneCamera {
  std::string name;
  roadmap::CameraMount mount;
  CameraSpec spec;
};

/// The word for a group's own camera in camera lists.
inline constexpr std::string_view kGroupCamera = "camera";

/// Axis-aligned bounds of the planar base, metres.
struct Workspace {
  double x_min = 0, x_max = 0, y_min = 0, y_max = 0;
};

/// N humans placed at random in a rectangle, at least `min_spacing` apart, by seed.
struct CrowdSpec {
  std::size_t count = 0;
  Workspace region;
  double min_spacing = 0.8;  ///< between the humans' vertical axes, metres
  std::uint64_t seed = 1;
  double height_min = 1.75;  ///< heights drawn uniformly in [min, max], metres
  double height_max = 1.75;
  std::optional<Eigen::Vector2d> face_point;  ///< everyone faces this point; random yaw if unset
  double privacy_radius = 0.4;
  std::filesystem::path mesh;
};

struct Scene {
  std::filesystem::path file;
  std::shared_ptr<const roadmap::RobotModel> robot;
  std::vector<std::string> groups;      ///< the planning groups this scene is set up for
  Eigen::VectorXd fixed_configuration;  ///< full configuration: values outside the group
  std::optional<Workspace> workspace;   ///< bounds of a planar base
  bool floor = true;                    ///< the plane z = 0 is solid
  CameraSpec camera;                    ///< the group's camera's cone, and every camera's default
  std::vector<SceneCamera> cameras;     ///< the robot's named cameras, then the scene's own
  std::vector<Obstacle> obstacles;
  std::vector<Human> humans;           ///< listed humans, then generated crowd members
  std::vector<PrivacyRegion> regions;  ///< one per human (same order), then free-standing
  std::optional<CrowdSpec> crowd;

  /// The group with this scene's bounds (the workspace for base x/y). Throws InputError when
  /// the scene does not declare the group.
  roadmap::PlanningGroup group(const std::string& name) const;

  /// The cameras a labelling of `group` looks through, by name ("camera": the group's own;
  /// empty: the group's own alone). Throws InputError "<field>: unknown camera 'x' (the scene
  /// has: camera, wrist, head)" for a name it lacks, and for a repeated name.
  std::vector<SceneCamera> labelCameras(const std::string& group,
                                        std::span<const std::string> names,
                                        const std::string& field) const;
};

/// Loads and validates a scene file. Throws InputError ("file:line: field: problem").
Scene loadScene(const std::filesystem::path& file);

/// Height of the shipped human mesh and its head centre (in its own frame).
constexpr double kShippedHumanHeight = 1.75;
Eigen::Vector3d shippedHumanHead();

}  // namespace privmap::scenes
