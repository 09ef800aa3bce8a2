#pragma once
// Which privacy regions a camera pose sees.
//
// Two models:
//  - analytic: region r is seen iff its sphere meets the camera's spherical sector (cone.hpp).
//    Exact, no occlusion, no rays.
//  - rays: a RayBundle of N directions over the cone; ray i sees region r iff it enters r's
//    sphere closer than the range and closer than its first hit on opaque geometry (the
//    OccluderScene: humans, obstacles, the floor). Exposure is the fraction of the bundle's rays
//    that see some region. With occlusion off the opaque geometry is ignored, and the ray model
//    converges to the analytic one as N grows.
//
// How the ray model avoids rays (every step is exact, so the answer equals tracing every ray):
//  1. The analytic test finds the regions that can be seen at all; a pose that meets none
//     is done without a ray.
//  2. Each tile of 16 neighbouring bundle rays has a bounding cone; a tile is skipped for every
//     region whose angular disc it misses. In the remaining tiles each ray's entry distance into
//     each sphere is solved analytically (in the camera frame, so no ray is rotated for it), a
//     tile at a time as one vector of 16 lanes; only the rays that enter a sphere are rotated
//     into the world and appended to the first-stage list.
//  3. With occlusion off that is the whole answer. With occlusion on, the floor is a plane test,
//     and each ray that enters some sphere asks Embree one any-hit question, "is the way to the
//     nearest entry blocked?" (rtcOccluded with tfar = that entry). Only the rare rays that
//     enter a second sphere and are clear up to the first ask a second question, the first hit
//     between their first and last entries (rtcIntersect).
// Rays go to Embree in packets of the width VisibilitySettings::tracing names, in the bundle's
// Hilbert order, with the coherent-rays context flag.
//
// Steps 1 and 2 and the tally of step 3 have two implementations: portable C++ that the
// compiler vectorises (cloned for AVX2 and AVX-512), and AVX-512 intrinsics (lane masks,
// compress) used when the CPU has AVX-512F. Both do the same IEEE operations in the same order
// (no FMA contraction, correctly rounded sqrt), so every answer and every ray handed to Embree is
// the same bit for bit; the tests run both.
//
// The kernel is the constant part (Pinocchio's Model); a Workspace is one thread's scratch
// (its Data). evaluate() allocates nothing: every buffer is sized by makeWorkspace() and
// makeResult(). The kernel is immutable and thread-safe; Workspaces must not be shared.

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "privmap/kernels/cone.hpp"
#include "privmap/kernels/occluder_scene.hpp"
#include "privmap/kernels/ray_bundle.hpp"

namespace privmap::kernels {

enum class VisibilityModel : std::uint8_t { Rays, Analytic };

/// How rays are handed to Embree: one at a time (rtcOccluded1/rtcIntersect1) or in packets.
/// All three give identical answers; 16-wide packets are the fastest on this project's
/// machines (AVX-512; `privmap bench visibility` measures all three, and rtcIntersect16
/// against rtcOccluded16 for the first-stage rays: the any-hit call is the cheaper).
enum class RayTracing : std::uint8_t { Single = 1, Packet8 = 8, Packet16 = 16 };

/// Bundle size chosen from the agreement curve of `privmap bench visibility` (README): the
/// smallest power of two at which rays without occlusion disagree with the analytic model on
/// fewer than half of the 0.5% budget of random poses of both case-study scenes, so that a
/// 5,000-pose test clears 99.5% with room to spare. Measured on 100,000 poses each:
/// N = 512 agrees on 99.63% (navigation_9) and 99.64% (manipulation_3), N = 1024 on 99.79%
/// and 99.78%; every disagreement is a sphere grazing the sector (the deepest part no ray
/// found is under 2 cm at N = 1024).
inline constexpr std::size_t kDefaultRayCount = 1024;

struct VisibilitySettings {
  VisibilityModel model = VisibilityModel::Rays;
  bool occlusion = true;
  std::size_t rays = kDefaultRayCount;  ///< bundle size N (rays model)
  RayTracing tracing = RayTracing::Packet16;
};

/// One pose's answer. Sized once by VisibilityKernel::makeResult(); evaluate() only resizes
/// within that capacity.
/// The analytic model has no rays: it fills `seen` only (rays_seen empty, exposure 0).
struct PoseVisibility {
  std::vector<std::uint32_t> seen;       ///< indices of the regions seen, ascending
  std::vector<std::uint32_t> rays_seen;  ///< rays model: bundle rays that see seen[i]
  std::uint32_t rays_exposed = 0;        ///< bundle rays that see some region (rays model)
  double exposure = 0.0;                 ///< rays_exposed / N (rays model)
  std::uint32_t rays_traced = 0;         ///< rays handed to Embree for this pose
};

/// Rays exactly as handed to Embree, one Call per traced list (a stage of one pose), for
/// benchmarks that replay them through raw Embree calls (traceRayBatch).
struct RayBatch {
  struct Call {
    bool intersect = false;  ///< rtcIntersect (first hit) rather than rtcOccluded (any hit)
    float origin[3] = {0, 0, 0};
    std::size_t first = 0, count = 0;  ///< into the per-ray arrays
  };
  std::vector<Call> calls;
  std::vector<float> dx, dy, dz, tnear, tfar;

  std::size_t rayCount() const noexcept { return dx.size(); }
  void clear() noexcept;
};

/// Traces every ray of the batch with the calls `tracing` names, exactly as the kernel does
/// (the same packing code: packets loaded and read back as whole vectors), and returns how many
/// rays hit something: the raw-Embree baseline.
std::size_t traceRayBatch(const OccluderScene& scene, const RayBatch& batch, RayTracing tracing);

namespace detail {
struct VisibilityBuffers;  // per-thread arrays and Embree packets (kernels/src/visibility/)
struct VisibilityBuffersDeleter {
  void operator()(VisibilityBuffers* buffers) const noexcept;
};

/// Whether this CPU (and its OS) runs AVX-512F code.
bool cpuHasAvx512() noexcept;
/// For tests: whether kernels constructed from now on may use the AVX-512 loops (default: yes,
/// where the CPU has them). A kernel keeps its choice; the portable loops give the same answers.
void allowAvx512(bool allow) noexcept;
}  // namespace detail

class VisibilityKernel {
 public:
  /// regions: the privacy spheres; half_angle (radians, in (0, π/2]) and range (> 0): the
  /// camera's cone; occluders: the opaque geometry (may be null: nothing is opaque).
  /// Throws std::invalid_argument for bad settings (rays = 0, a bad cone, negative radii).
  VisibilityKernel(RegionSpheres regions, double half_angle, double range,
                   const VisibilitySettings& settings,
                   std::shared_ptr<const OccluderScene> occluders);

  /// One thread's scratch; reuse it for every pose, never share it.
  class Workspace {
   public:
    Workspace(Workspace&&) noexcept = default;
    Workspace& operator=(Workspace&&) noexcept = default;
    /// Capacity of every buffer (for checks that nothing grows).
    std::size_t capacity() const noexcept;

   private:
    friend class VisibilityKernel;
    explicit Workspace(
        std::unique_ptr<detail::VisibilityBuffers, detail::VisibilityBuffersDeleter> b);
    std::unique_ptr<detail::VisibilityBuffers, detail::VisibilityBuffersDeleter> buffers_;
  };
  Workspace makeWorkspace() const;
  PoseVisibility makeResult() const;

  /// Visibility from a camera at `apex` with frame `camera_frame` (world <- camera, viewing
  /// along its +z column, orthonormal). `out` must come from makeResult(). Embree reports
  /// errors through the device (noexcept here): callers check occluders()->device().throwIfError()
  /// after a batch of poses.
  void evaluate(const Eigen::Vector3d& apex, const Eigen::Matrix3d& camera_frame, Workspace& ws,
                PoseVisibility& out) const noexcept;

  /// evaluate(), also appending every ray it hands to Embree to `record` (allocates).
  void evaluateRecorded(const Eigen::Vector3d& apex, const Eigen::Matrix3d& camera_frame,
                        Workspace& ws, PoseVisibility& out, RayBatch& record) const;

  /// The ray model without any culling, as a reference: every bundle ray is traced with
  /// rtcIntersect1 to its first hit within the range (whatever the settings' tracing), then
  /// compared with its entry into every sphere. Same answer as evaluate(), much slower.
  void evaluateExhaustive(const Eigen::Vector3d& apex, const Eigen::Matrix3d& camera_frame,
                          Workspace& ws, PoseVisibility& out) const noexcept;

  /// Appends the whole bundle of this pose as one occlusion call with tfar = range: what a
  /// kernel without culling would have to trace at least (the all-rays bound).
  void appendBundleRays(const Eigen::Vector3d& apex, const Eigen::Matrix3d& camera_frame,
                        RayBatch& batch) const;

  const RegionSpheres& regions() const noexcept { return regions_; }
  const RayBundle& bundle() const noexcept { return bundle_; }
  const VisibilitySettings& settings() const noexcept { return settings_; }
  double halfAngle() const noexcept { return half_angle_; }
  double range() const noexcept { return range_; }
  const OccluderScene* occluders() const noexcept { return occluders_.get(); }
  /// Whether evaluate() runs the AVX-512 loops (else the portable ones; same answers).
  bool usesAvx512() const noexcept { return avx512_; }

 private:
  template <class Recorder>
  void run(const Eigen::Vector3d& apex, const Eigen::Matrix3d& frame, Workspace& ws,
           PoseVisibility& out, const Recorder& recorder) const;

  RegionSpheres regions_;
  RegionSpheres cull_regions_;  // regions_ padded to whole vectors (the pads' verdicts are unused)
  double half_angle_;
  double cos_half_, sin_half_;
  double range_;
  VisibilitySettings settings_;
  RayBundle bundle_;
  std::shared_ptr<const OccluderScene> occluders_;
  bool avx512_ = false;  // the AVX-512 loops (same answers as the portable ones)
};

}  // namespace privmap::kernels
