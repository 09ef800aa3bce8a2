#pragma once
// Internal to the lane collision kernel: the plain data its loops take, shared by the portable
// loops (portable.cpp), the AVX-512 loops (avx512.cpp) and their driver (lane_collision.cpp).
//
// Data only, for the reason visibility/tile_job.hpp gives: avx512.cpp is compiled with
// -mavx512f, so any inline function it compiled could be picked by the linker for portable
// code. This header defines no function and includes only <cstddef> and <cstdint>.
//
// Layout: every per-lane quantity is an array of kLanes doubles, one per configuration, so each
// arithmetic step is one vector operation. A link pose is 12 such arrays (rotation row-major,
// then translation): pose[(slot * 12 + entry) * kLanes + lane].

#include <cstddef>
#include <cstdint>

#if defined(__x86_64__) || defined(__i386__)
#define PRIVMAP_LANES_AVX512 1  // avx512.cpp is compiled (kernels/CMakeLists.txt)
#else
#define PRIVMAP_LANES_AVX512 0
#endif

namespace privmap::kernels::detail {

/// Configurations per batch: one AVX-512 register of doubles.
constexpr std::size_t kLaneCount = 8;
constexpr std::size_t kPoseEntries = 12;

enum class LaneJointKind : std::uint8_t { Fixed, Revolute, Prismatic };

/// One link whose pose depends on the lanes' configurations, in tree order.
struct LaneJoint {
  std::uint32_t slot;         ///< the link's pose slot
  std::uint32_t parent_slot;  ///< the parent's pose slot (computed earlier or constant)
  LaneJointKind kind;
  std::int8_t coordinate_axis;  ///< 0, 1, 2 when the axis is ±e_k, else -1
  double axis_sign;             ///< sign of the axis along e_k (coordinate axes only)
  std::int32_t variable;        ///< row of q, -1 for fixed joints
  double origin[12];            ///< parent frame -> joint frame, in the pose layout
  double axis[3];               ///< unit axis in the joint frame
};

/// Forward kinematics of the lanes: every joint in order, sin and cos of q[variable] by the
/// caller (sin_q, cos_q rows, as q's), poses in the layout above.
struct FkJob {
  const LaneJoint* joints;
  std::size_t joint_count;
  const double* q;      ///< [variable][lane]
  const double* sin_q;  ///< [variable][lane], for revolute variables
  const double* cos_q;
  double* poses;
};

/// Spheres fixed in their links, placed in the world for every lane.
struct PlaceJob {
  const std::uint32_t* slot;  ///< pose slot of each sphere's link
  const double* cx;           ///< centres in the link frames
  const double* cy;
  const double* cz;
  std::size_t count;
  const double* poses;
  double* x;  ///< [sphere][lane]
  double* y;
  double* z;
};

/// The analytic obstacles, structure of arrays, with the margin every verdict keeps.
struct WorldJob {
  double margin;
  bool has_floor;
  double floor_height;
  std::size_t boxes;
  const double* box_pose;  ///< world -> box, 12 per box (rotation row-major, translation)
  const double* box_half;  ///< 3 per box
  std::size_t balls;
  const double* ball;  ///< x, y, z, radius per ball
  std::size_t cylinders;
  const double* cylinder_pose;  ///< world -> cylinder, 12 per cylinder
  const double* cylinder;       ///< radius, half length per cylinder
  std::size_t meshes;
  const double* mesh_box;  ///< min x, y, z, max x, y, z per mesh
};

/// Verdict bits of one lane: kClear, or any of kHit (surely invalid), kUnsure (within the
/// margin of a contact: the scalar checker decides) and kNearMesh (inside the margin-widened
/// bounding box of a mesh: the driver asks the mesh).
constexpr std::uint8_t kClear = 0, kHit = 1, kUnsure = 2, kNearMesh = 4;

/// Obstacle tests of spheres [0, count) of a placed set; flags[lane] collects verdict bits.
/// near_mesh (optional) gets each sphere's kNearMesh bits by lane.
struct ObstacleJob {
  const double* x;
  const double* y;
  const double* z;
  const double* r;  ///< radius per sphere
  const std::uint8_t* check_floor;
  std::size_t count;
  std::uint8_t* flags;      ///< [lane]
  std::uint8_t* near_mesh;  ///< [sphere][lane]
};

/// Sphere pair tests: pair k is spheres ends[2k], ends[2k + 1] of one placed set.
struct PairJob {
  const double* x;
  const double* y;
  const double* z;
  const double* r;
  const std::uint32_t* ends;
  std::size_t count;
  double margin;
  std::uint8_t* flags;  ///< [lane]
};

}  // namespace privmap::kernels::detail
