#pragma once
// Forward kinematics and sphere collision tests of eight configurations at once, in SIMD lanes
// (the idea of VAMP: Thomason, Kingston, Kavraki, "Motions in Microseconds via Vectorized
// Sampling-Based Planning", ICRA 2024).
//
// Lane k of every array holds configuration k, so each arithmetic step of forward kinematics
// and of a sphere test is one vector operation over all eight. The loops exist twice, for
// AVX-512F and for the baseline instruction set, chosen at run time (laneIsa()); both give the
// same answers.
//
// LaneKinematics gives link poses bit for bit as forwardKinematics() does (the same operations
// in the same order, no FMA). LaneCollision does not try to reproduce the scalar checker's
// arithmetic: it keeps a margin (kLaneMargin) instead. A configuration is Valid only when every
// sphere clears every obstacle and every tested sphere pair by the margin, Invalid only when
// some contact is deeper than the margin, and Unsure otherwise, so a caller that rechecks the
// Unsure ones with the scalar checker gets exactly the scalar verdicts. Link bounding spheres
// cull whole links first, and a mesh is asked (through its BVH) only for spheres inside its
// margin-widened bounding box.

#include <Eigen/Geometry>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "privmap/kernels/collision_world.hpp"
#include "privmap/kernels/kinematic_tree.hpp"
#include "privmap/kernels/robot_spheres.hpp"

namespace privmap::kernels {

/// Configurations per batch (one AVX-512 register of doubles).
inline constexpr std::size_t kLanes = 8;

/// What a Valid or Invalid lane verdict clears a contact by, in metres: far above the
/// difference between the lanes' and the scalar checker's rounding (about 1e-15 m here).
inline constexpr double kLaneMargin = 1e-9;

/// Off: callers use their scalar checks (for benchmarks and as a reference); Portable: the
/// baseline instruction set; Avx512: AVX-512F.
enum class LaneIsa : std::uint8_t { Off, Portable, Avx512 };

/// The instruction set the lane loops run on: AVX-512 where the CPU has AVX-512F, unless the
/// environment variable PRIVMAP_LANES is "portable" or "off" (read once, at the first call).
/// The lane functions run the portable loops when it is Off.
LaneIsa laneIsa() noexcept;
/// Forces the instruction set for this process (tests, benchmarks). Throws
/// std::invalid_argument for Avx512 on a CPU without AVX-512F.
void setLaneIsa(LaneIsa isa);
/// Whether this CPU (and its OS) runs AVX-512F code.
bool cpuHasAvx512F() noexcept;
/// "off", "portable" or "avx512".
const char* laneIsaName(LaneIsa isa) noexcept;

/// Forward kinematics of kLanes configurations that differ only in some variables.
class LaneKinematics {
 public:
  /// `fixed`: the full configuration (tree.variable_count values) that supplies every variable
  /// the lanes do not set; `lane_variables`: the variables the lanes set, as indices into it;
  /// `wanted_links`: the links whose poses are needed (their ancestors come with them; empty:
  /// every link). Throws std::invalid_argument for a size or index out of range.
  LaneKinematics(const KinematicTree& tree, std::span<const double> fixed,
                 std::span<const std::int32_t> lane_variables,
                 std::span<const std::int32_t> wanted_links = {});
  ~LaneKinematics();
  LaneKinematics(LaneKinematics&&) noexcept;

  /// Per-thread scratch: the lanes' variables and every link pose.
  struct Workspace {
    std::vector<double> q, sin_q, cos_q;  ///< [variable][lane]
    std::vector<double> poses;            ///< [link][12][lane], see link()
  };
  Workspace makeWorkspace() const;

  /// Poses of the wanted links for the lane configurations q: q[i * kLanes + k] is lane k's
  /// value of lane_variables[i]. No allocation, no exceptions.
  void compute(const double* q, Workspace& ws) const noexcept;

  /// Lane k's pose of a wanted link (or of a link no lane moves) after compute().
  static Eigen::Isometry3d pose(const Workspace& ws, std::int32_t link, std::size_t lane) noexcept;

  std::size_t laneVariableCount() const noexcept { return lane_variables_.size(); }
  /// Links computed per call (those the lanes move, among the wanted ones and their ancestors).
  std::size_t movingLinkCount() const noexcept;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::vector<std::int32_t> lane_variables_;
};

/// A robot's collision spheres grouped by link, and which groups and pairs to test.
struct LaneCollisionLayout {
  /// A link with spheres: its bounding sphere is `bounds` entry i for range i.
  struct Range {
    std::uint32_t begin, end;  ///< its spheres in `spheres`
    bool check_floor;          ///< false for links that may rest on the floor
  };
  /// Two ranges tested against each other: sphere pairs [pair_begin, pair_end) of `pairs`,
  /// every sphere of a with every sphere of b, a-major (the constructor checks it).
  struct RangePair {
    std::uint32_t a, b;
    std::uint32_t pair_begin, pair_end;
  };
  LinkSpheres spheres;                ///< every robot sphere, in its link's frame
  LinkSpheres bounds;                 ///< one bounding sphere per range
  std::vector<Range> ranges;          ///< one per link with spheres
  std::vector<std::uint32_t> moving;  ///< ranges tested against the world
  std::vector<RangePair> range_pairs;
  std::vector<SpherePair> pairs;  ///< indices into `spheres`
};

enum class LaneVerdict : std::uint8_t { Valid, Invalid, Unsure };

/// The sphere tests of a planning group for kLanes configurations at once.
class LaneCollision {
 public:
  /// The spheres and pairs to test, the world, and the kinematics as LaneKinematics takes them.
  LaneCollision(const KinematicTree& tree, std::span<const double> fixed,
                std::span<const std::int32_t> lane_variables, LaneCollisionLayout layout,
                std::shared_ptr<const CollisionWorld> world);
  ~LaneCollision();
  LaneCollision(LaneCollision&&) noexcept;

  struct Workspace {
    LaneKinematics::Workspace fk;
    std::vector<double> bound_x, bound_y, bound_z;     ///< [range][lane]
    std::vector<double> sphere_x, sphere_y, sphere_z;  ///< [sphere][lane]
    std::vector<std::uint8_t> near_mesh;               ///< [sphere][lane]
    std::vector<std::uint32_t> placed;                 ///< per range: the call that placed it
    std::vector<double> cull;  ///< x, y, z of a sphere and a bounding sphere: [3][2][lane]
    std::uint32_t call = 0;
  };
  Workspace makeWorkspace() const;

  /// Classifies the lane configurations q (as LaneKinematics::compute takes them; fill unused
  /// lanes with a copy of a used one) into verdicts[0, kLanes) (may be null). Returns whether
  /// some lane is Invalid. With stop_at_invalid it returns as soon as one is, and the other
  /// lanes' verdicts are then not settled. No allocation, no exceptions.
  bool classify(const double* q, Workspace& ws, LaneVerdict* verdicts,
                bool stop_at_invalid) const noexcept;

  const LaneKinematics& kinematics() const noexcept { return kinematics_; }

 private:
  struct Impl;
  LaneKinematics kinematics_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace privmap::kernels
