#pragma once
// Labels straight motions with what the camera sees (edge_labels.hpp): the serial
// per-motion labeller, and the whole roadmap labelled once by TBB running that same labeller
// over ranges of edges, with one workspace per thread.
//
// Determinism: each edge's label depends only on its endpoints, so the labels are the same
// bits for every thread count; the per-region parts of chunks of edges are concatenated in edge
// order.

#include <algorithm>
#include <cstdint>
#include <span>
#include <vector>

#include "privmap/foundation/progress.hpp"
#include "privmap/kernels/lane_collision.hpp"
#include "privmap/kernels/visibility.hpp"
#include "privmap/labels/edge_labels.hpp"
#include "privmap/roadmap/configuration_checker.hpp"
#include "privmap/roadmap/motion_validation.hpp"
#include "privmap/roadmap/roadmap_graph.hpp"
#include "privmap/roadmap/state_space.hpp"

namespace privmap::batch {

/// The camera pose at every label midpoint of every edge of a roadmap (FK done once), for
/// labelling the same roadmap again among other people (crowd instances): edge e's poses are
/// [offsets[e], offsets[e + 1]).
struct MidpointPoses {
  std::vector<std::uint64_t> offsets{0};
  std::vector<Eigen::Vector3d> apex;
  std::vector<Eigen::Matrix3d> frame;
};

/// Camera poses at a motion's label midpoints, kernels::kLanes at a time through the camera
/// chain's FK (ConfigurationChecker::cameraLanes): the same bits as EdgeLabeller::cameraAt at
/// each midpoint. Per-thread scratch; the checker must outlive it.
class MidpointCameras {
 public:
  explicit MidpointCameras(const roadmap::ConfigurationChecker& checker);

  /// Midpoints [first, first + count) (count <= kernels::kLanes) of a → b cut into n equal
  /// segments: midpoint i at fraction (i + 0.5) / n.
  void compute(std::span<const double> a, std::span<const double> b, std::uint32_t n,
               std::uint32_t first, std::uint32_t count) noexcept;
  /// The camera at midpoint first + k of the last compute().
  roadmap::CameraPose camera(std::size_t k) const noexcept;

 private:
  const roadmap::ConfigurationChecker* checker_;
  kernels::LaneKinematics::Workspace fk_;
  std::vector<double> q_, lane_q_;  ///< one midpoint; [group variable][lane]
};

class EdgeLabeller {
 public:
  /// `checker` supplies the group (its variables, its camera) and the fixed configuration;
  /// `resolution` is the longest a segment may be. Both objects must outlive the labeller.
  EdgeLabeller(const roadmap::ConfigurationChecker& checker,
               const kernels::VisibilityKernel& kernel, double resolution);

  /// One thread's scratch; reuse it for every motion, never share it.
  struct Workspace {
    roadmap::ConfigurationChecker::Workspace fk;
    MidpointCameras cameras;
    kernels::VisibilityKernel::Workspace visibility;
    kernels::PoseVisibility pose;
    std::vector<double> q;
    std::vector<std::uint32_t> region_segments;  ///< per region; zero between motions
    std::vector<std::uint32_t> touched;          ///< regions with a non-zero count
  };
  Workspace makeWorkspace() const;

  /// Labels the straight motion a → b of length `length` (the roadmap metric of a − b) and
  /// appends the regions it sees, ascending, to `seen`.
  MotionTally label(std::span<const double> a, std::span<const double> b, double length,
                    Workspace& ws, std::vector<RegionSeen>& seen) const;

  /// label() from the camera poses of the motion's midpoints (as MidpointPoses holds them).
  MotionTally labelPoses(std::span<const Eigen::Vector3d> apex,
                         std::span<const Eigen::Matrix3d> frame, Workspace& ws,
                         std::vector<RegionSeen>& seen) const;

  /// The camera pose of group configuration q (FK into ws): what every labelling uses.
  static roadmap::CameraPose cameraAt(const roadmap::ConfigurationChecker& checker,
                                      std::span<const double> q,
                                      roadmap::ConfigurationChecker::Workspace& ws) noexcept;

  /// Whether the camera at configuration q sees some region (a query end in view makes every
  /// path of its query violate, whatever the weight).
  bool seesAt(std::span<const double> q, Workspace& ws) const;

  /// The loop label() runs: for each of the motion's segments i (in order), the camera at its
  /// midpoint (the camera chain's FK, kernels::kLanes midpoints at a time: the same bits as
  /// cameraAt) and the kernel's answer there, handed to visit(i, camera, ws.pose). Returns the
  /// segment count. For benchmarks and references that need per-segment answers.
  template <class Visit>
  std::uint32_t visitMidpoints(std::span<const double> a, std::span<const double> b, double length,
                               Workspace& ws, Visit&& visit) const {
    const auto n = static_cast<std::uint32_t>(roadmap::motionSegments(length, resolution_));
    for (std::uint32_t first = 0; first < n; first += kernels::kLanes) {
      const std::uint32_t count = std::min<std::uint32_t>(kernels::kLanes, n - first);
      ws.cameras.compute(a, b, n, first, count);
      for (std::uint32_t k = 0; k < count; ++k) {
        const roadmap::CameraPose camera = ws.cameras.camera(k);
        kernel_.evaluate(camera.position, camera.frame, ws.visibility, ws.pose);
        visit(first + k, camera, ws.pose);
      }
    }
    return n;
  }

  const roadmap::ConfigurationChecker& checker() const noexcept { return checker_; }
  const kernels::VisibilityKernel& kernel() const noexcept { return kernel_; }
  double resolution() const noexcept { return resolution_; }
  /// N for the exposure integral: the bundle size of the rays model, 0 for the analytic one.
  std::uint64_t bundleRays() const noexcept;

 private:
  /// Adds one segment's answer to the tally and the per-region counts.
  void count(const kernels::PoseVisibility& pose, Workspace& ws, MotionTally& tally) const;
  /// Moves the per-region counts into `seen` (ascending) and clears them.
  void flush(Workspace& ws, std::vector<RegionSeen>& seen) const;

  const roadmap::ConfigurationChecker& checker_;
  const kernels::VisibilityKernel& kernel_;
  double resolution_;
};

/// What labelling a roadmap did.
struct LabelStats {
  std::size_t threads = 0;
  std::uint64_t edges = 0, segments = 0, segments_traced = 0, rays_traced = 0;
  double total_length = 0.0, violating_length = 0.0;
  double seconds = 0.0;
};

/// The midpoint camera poses of every edge at the labeller's resolution (parallel).
MidpointPoses midpointPoses(const roadmap::RoadmapGraph& graph,
                            const roadmap::ConfigurationChecker& checker, double resolution,
                            std::size_t threads);

/// Labels every edge of `graph`. threads = 0: all cores. `progress` advances once per edge
/// (and may cancel between chunks of edges: Cancelled). `active` (empty: every edge) names the
/// edges to label; the others get the label of a motion that sees nobody (their segment count,
/// nothing seen) without FK or rays: for edges a caller knows to be out of every region's reach.
/// `poses` (may be null): the roadmap's midpoint poses at the labeller's resolution, used instead
/// of FK (same answers). Throws kernels::EmbreeError if Embree reported an error.
EdgeLabels labelRoadmap(const roadmap::RoadmapGraph& graph, const EdgeLabeller& labeller,
                        std::size_t threads, const Progress& progress = {},
                        LabelStats* stats = nullptr, std::span<const std::uint8_t> active = {},
                        const MidpointPoses* poses = nullptr);

}  // namespace privmap::batch
