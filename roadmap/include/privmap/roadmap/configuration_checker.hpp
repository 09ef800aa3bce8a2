#pragma once
// Is a configuration of a planning group valid? Inside the bounds, no robot sphere in an
// obstacle, and no pair of robot spheres outside the allowed list overlapping.
//
// The checker is the constant part (what to test); a Workspace is the per-thread scratch
// (link poses, world spheres). Tests run link first: a link's bounding sphere is tested before
// its spheres, so most links and link pairs cost one sphere test.
//
// Batches of up to kernels::kLanes configurations are checked at once in SIMD lanes
// (kernels/lane_collision.hpp) with exactly the verdicts check() gives each: the lanes settle
// every configuration clear of all contacts or deep in one by a margin, and check() decides
// the few within it.
//
// Checks whose answer the group cannot change are settled at construction: links the group
// does not move are tested against the world once (a hit makes every configuration invalid),
// and pairs of links the group cannot move relative to each other are never tested, as if
// allowed (an overlap there is an artefact of conservative spheres in the fixed posture, such
// as the Fetch's tucked arm over its base, and the same for every configuration).

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "privmap/kernels/collision_world.hpp"
#include "privmap/kernels/lane_collision.hpp"
#include "privmap/kernels/robot_spheres.hpp"
#include "privmap/roadmap/robot_model.hpp"

namespace privmap::roadmap {

/// Why a configuration is invalid (or that it is valid).
struct Contact {
  enum class Kind : std::uint8_t {
    None,           ///< valid
    NotFinite,      ///< a value is NaN or infinite; `variable` names it
    OutOfBounds,    ///< `variable` (group index) is outside the group's bounds
    SelfCollision,  ///< links `link_a` and `link_b` overlap
    Obstacle,       ///< link `link_a` penetrates `obstacle`
  };
  Kind kind = Kind::None;
  std::int32_t variable = -1;
  std::int32_t link_a = -1;
  std::int32_t link_b = -1;
  kernels::ObstacleHit obstacle;

  bool valid() const noexcept { return kind == Kind::None; }
};

class ConfigurationChecker {
 public:
  /// `group` carries the bounds to enforce (the scene may narrow the robot's); `fixed` is the
  /// full configuration that supplies every variable outside the group.
  ConfigurationChecker(std::shared_ptr<const RobotModel> robot, PlanningGroup group,
                       std::shared_ptr<const kernels::CollisionWorld> world, Eigen::VectorXd fixed);

  /// Per-thread scratch: reuse one per thread, never share.
  struct Workspace {
    Eigen::VectorXd full;
    std::vector<Eigen::Isometry3d> link_poses;
    kernels::WorldSpheres spheres;      ///< every robot sphere
    kernels::WorldSpheres link_bounds;  ///< one bounding sphere per link with spheres
  };
  Workspace makeWorkspace() const;

  /// The first reason q (group variables, in group order) is invalid, or Kind::None.
  Contact check(std::span<const double> q, Workspace& ws) const noexcept;
  bool isValid(std::span<const double> q, Workspace& ws) const noexcept {
    return check(q, ws).valid();
  }

  /// Per-thread scratch of the batch checks: reuse one per thread, never share.
  struct BatchWorkspace {
    kernels::LaneCollision::Workspace lanes;
    Workspace scalar;
    std::vector<double> q;  ///< [group variable][lane]
  };
  BatchWorkspace makeBatchWorkspace() const;

  /// Validity of `count` <= kernels::kLanes configurations, stored one after another in
  /// `states` (count × dimension values): valid[i] is isValid(state i), bit for bit.
  void checkBatch(std::span<const double> states, std::size_t count, BatchWorkspace& ws,
                  std::uint8_t* valid) const noexcept;
  /// Whether all `count` configurations are valid (stops at the first invalid one found);
  /// the same answer as isValid on each.
  bool allValid(std::span<const double> states, std::size_t count,
                BatchWorkspace& ws) const noexcept;

  /// Writes the full configuration for group values q into `full`.
  void toFull(std::span<const double> q, Eigen::VectorXd& full) const noexcept;

  /// Forward kinematics of the group's camera chain alone, kernels::kLanes configurations at
  /// a time (lane variables: the group's, in group order): the camera link's pose bit for bit
  /// as the full forwardKinematics gives it.
  const kernels::LaneKinematics& cameraLanes() const noexcept { return *camera_lanes_; }

  const RobotModel& robot() const noexcept { return *robot_; }
  const PlanningGroup& group() const noexcept { return group_; }
  const kernels::CollisionWorld& world() const noexcept { return *world_; }
  const Eigen::VectorXd& fixedConfiguration() const noexcept { return fixed_; }

  /// Counts of the sphere tests a check performs (for reports and benchmarks).
  std::size_t selfPairCount() const noexcept { return self_pairs_.size(); }
  std::size_t linkPairCount() const noexcept { return link_pairs_.size(); }
  std::size_t movingSphereCount() const noexcept;

 private:
  /// A link the group moves: its bounding sphere and its range of spheres.
  struct MovingLink {
    std::uint32_t bound;
    std::uint32_t sphere_begin, sphere_end;
    bool check_floor;
  };
  /// Two links the group moves relative to each other: their bounds and their sphere pairs.
  struct LinkPair {
    kernels::SpherePair bounds;
    std::uint32_t pair_begin, pair_end;
  };

  std::shared_ptr<const RobotModel> robot_;
  PlanningGroup group_;
  std::shared_ptr<const kernels::CollisionWorld> world_;
  Eigen::VectorXd fixed_;
  kernels::LinkSpheres link_bounds_;  ///< bounding sphere of each link's spheres
  std::vector<MovingLink> moving_links_;
  std::vector<LinkPair> link_pairs_;
  std::vector<kernels::SpherePair> self_pairs_;  ///< sphere pairs, grouped by link pair
  Contact static_contact_;                       ///< answer of the checks the group can't change
  std::shared_ptr<const kernels::LaneCollision> lanes_;  ///< the same tests, kLanes at a time
  std::shared_ptr<const kernels::LaneKinematics> camera_lanes_;

  /// Fills ws.q from the states that pass the bounds (flagged in `in_bounds`); false when none.
  bool gatherLanes(std::span<const double> states, std::size_t count, BatchWorkspace& ws,
                   std::uint8_t* in_bounds) const noexcept;
  /// The NotFinite and OutOfBounds checks of check().
  bool withinBounds(std::span<const double> q) const noexcept;
};

/// A one-line description of a contact, with link, joint and obstacle names.
/// `obstacle_name` maps an obstacle hit to a scene name (may be empty: kind and index are used).
std::string describeContact(
    const Contact& contact, const ConfigurationChecker& checker,
    const std::function<std::string(const kernels::ObstacleHit&)>& obstacle_name = {});

}  // namespace privmap::roadmap
