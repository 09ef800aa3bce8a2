#pragma once
// A scene as a viewer draws it: world-space triangle meshes for the obstacles and people, the
// privacy spheres with a colour per person, and the robot as its kinematic tree (a node per
// link, its collision spheres in the link frame) carrying the camera's cone. The glTF writer
// and the viewer page both draw from this one description, so they show the same thing.

#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "privmap/kernels/triangle_scene.hpp"
#include "privmap/scenes/loaded_scene.hpp"

namespace privmap::view {

using Colour = std::array<float, 3>;  ///< linear RGB in [0, 1]

/// A piece of the environment: an obstacle (primitives tessellated) or a person's mesh.
struct ViewMesh {
  enum class Kind : std::uint8_t { Obstacle, Human };
  std::string name;
  Kind kind = Kind::Obstacle;
  std::int32_t human = -1;  ///< Human: index into the scene's humans
  Colour colour{};
  kernels::TriangleMesh mesh;  ///< world coordinates
};

struct ViewRegion {
  std::string name;
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  double radius = 0.0;
  std::int32_t human = -1;  ///< owning person, -1 for a free-standing region
  Colour colour{};          ///< the owner's colour (free-standing regions have their own)
};

/// The robot's links in tree order (a link's parent precedes it), named as in the URDF.
struct ViewLink {
  std::string name;
  std::int32_t parent = -1;
};

struct ViewSphere {
  std::int32_t link = 0;
  Eigen::Vector3d center = Eigen::Vector3d::Zero();  ///< in the link frame
  double radius = 0.0;
};

/// The camera's visible volume (a spherical sector) fixed to a link: apex at the link origin,
/// axis along +z of `in_link` (the camera frame).
struct ViewCamera {
  std::int32_t link = 0;
  Eigen::Matrix3d in_link = Eigen::Matrix3d::Identity();  ///< link frame <- camera frame
  double half_angle = 0.0;                                ///< radians
  double range = 0.0;
};

struct ViewScene {
  std::string name;   ///< the scene file's stem
  std::string group;  ///< the planning group whose paths are shown
  std::vector<std::string> joints;
  std::vector<ViewMesh> meshes;
  std::vector<ViewRegion> regions;
  std::vector<ViewLink> links;
  std::vector<ViewSphere> spheres;
  ViewCamera camera;
  bool floor = true;
  /// World pose of every link at the group's rest configuration (the group's values at the
  /// midpoint of its bounds are not used: the scene's fixed configuration is).
  std::vector<Eigen::Isometry3d> rest_poses;
  Eigen::AlignedBox3d bounds;  ///< of the environment, the regions and the robot at rest
};

/// The person colours, in order (a categorical palette); person i gets personColour(i).
Colour personColour(std::size_t person) noexcept;
/// Pink, as the paper draws the camera's cone.
inline constexpr Colour kConeColour{1.0f, 0.31f, 0.64f};

/// Builds the description of `group` in the loaded scene. Throws InputError for a group the
/// scene does not set up or a mesh that cannot be read.
ViewScene viewScene(const scenes::LoadedScene& scene, const std::string& group);

/// World pose of every link for a group configuration q.
std::vector<Eigen::Isometry3d> linkPoses(const roadmap::ConfigurationChecker& checker,
                                         std::span<const double> q);

}  // namespace privmap::view
