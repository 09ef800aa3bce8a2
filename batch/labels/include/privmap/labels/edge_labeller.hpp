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
#include <memory>
#include <span>
#include <string>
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

/// A camera the labeller looks through: where it is mounted and what it can see (its cone,
/// the regions and occluders of its scene). The kernel must outlive the labeller.
struct LabelCamera {
  std::string name;
  roadmap::CameraMount mount;
  const kernels::VisibilityKernel* kernel = nullptr;
};

/// Camera poses at a motion's label midpoints, kernels::kLanes at a time through the camera
/// links' FK: the same bits as EdgeLabeller::cameraAt at each midpoint. Per-thread scratch;
/// the lanes and the checker must outlive it.
class MidpointCameras {
 public:
  /// The group's own camera, through ConfigurationChecker::cameraLanes.
  explicit MidpointCameras(const roadmap::ConfigurationChecker& checker);
  /// `lanes`: FK of the group's variables computing at least every mount's link.
  MidpointCameras(const roadmap::ConfigurationChecker& checker,
                  const kernels::LaneKinematics& lanes, std::vector<roadmap::CameraMount> mounts);

  /// Midpoints [first, first + count) (count <= kernels::kLanes) of a → b cut into n equal
  /// segments: midpoint i at fraction (i + 0.5) / n.
  void compute(std::span<const double> a, std::span<const double> b, std::uint32_t n,
               std::uint32_t first, std::uint32_t count) noexcept;
  /// Camera c at midpoint first + k of the last compute().
  roadmap::CameraPose camera(std::size_t k, std::size_t c = 0) const noexcept;

 private:
  const kernels::LaneKinematics* lanes_;
  std::vector<roadmap::CameraMount> mounts_;
  kernels::LaneKinematics::Workspace fk_;
  std::vector<double> q_, lane_q_;  ///< one midpoint; [group variable][lane]
};

/// What every camera saw at one midpoint: camera c's pose and answer, and the regions some
/// camera sees (ascending).
struct SegmentSight {
  std::span<const roadmap::CameraPose> cameras;
  std::span<const kernels::PoseVisibility> visibility;
  std::span<const std::uint32_t> seen;
};

class EdgeLabeller {
 public:
  /// The group's own camera: `checker` supplies the group (its variables, its camera) and the
  /// fixed configuration; `resolution` is the longest a segment may be. Both objects must
  /// outlive the labeller.
  EdgeLabeller(const roadmap::ConfigurationChecker& checker,
               const kernels::VisibilityKernel& kernel, double resolution);
  /// Several cameras (1 to kMaxLabelCameras, their kernels over the same regions), in the
  /// order the labels keep them. Throws std::invalid_argument for none, too many, or kernels
  /// with different region counts.
  EdgeLabeller(const roadmap::ConfigurationChecker& checker, std::vector<LabelCamera> cameras,
               double resolution);

  /// One thread's scratch; reuse it for every motion, never share it.
  struct Workspace {
    roadmap::ConfigurationChecker::Workspace fk;
    MidpointCameras cameras;
    std::vector<kernels::VisibilityKernel::Workspace> visibility;  ///< per camera
    std::vector<kernels::PoseVisibility> poses;                    ///< per camera
    std::vector<roadmap::CameraPose> camera_poses;                 ///< per camera
    std::vector<std::uint32_t> seen;  ///< regions some camera sees (several cameras)
    std::vector<double> q;
    std::vector<std::uint32_t> region_segments;   ///< per region; zero between motions
    std::vector<std::uint32_t> touched;           ///< regions with a non-zero count
    std::vector<std::uint32_t> pairs;             ///< one segment's (region, camera) pairs
    std::vector<std::uint32_t> runs, run_starts;  ///< the motion's sighting runs so far
  };
  Workspace makeWorkspace() const;

  /// Labels the straight motion a → b of length `length` (the roadmap metric of a − b),
  /// appends the regions it sees, ascending, to `seen`, and its sighting words (edge_labels.hpp)
  /// to `sightings` when given.
  MotionTally label(std::span<const double> a, std::span<const double> b, double length,
                    Workspace& ws, std::vector<RegionSeen>& seen,
                    std::vector<std::uint32_t>* sightings = nullptr) const;

  /// label() from the camera poses of the motion's midpoints (as MidpointPoses holds them).
  /// Only for a labeller of one camera.
  MotionTally labelPoses(std::span<const Eigen::Vector3d> apex,
                         std::span<const Eigen::Matrix3d> frame, Workspace& ws,
                         std::vector<RegionSeen>& seen,
                         std::vector<std::uint32_t>* sightings = nullptr) const;

  /// The camera pose of group configuration q (FK into ws): what every labelling uses.
  static roadmap::CameraPose cameraAt(const roadmap::ConfigurationChecker& checker,
                                      std::span<const double> q,
                                      roadmap::ConfigurationChecker::Workspace& ws) noexcept;

  /// Whether some camera at configuration q sees some region (a query end in view makes every
  /// path of its query violate, whatever the weight).
  bool seesAt(std::span<const double> q, Workspace& ws) const;
  /// seesAt(), also writing the (region, camera) pairs seen at q, ascending, into `pairs`.
  bool sightsAt(std::span<const double> q, Workspace& ws, std::vector<std::uint32_t>& pairs) const;

  /// The loop label() runs: for each of the motion's segments i (in order), every camera at
  /// its midpoint (the camera links' FK, kernels::kLanes midpoints at a time: the same bits as
  /// cameraAt) and the kernels' answers there, handed to visit(i, SegmentSight). Returns the
  /// segment count. For audits, benchmarks and references that need per-segment answers.
  template <class Visit>
  std::uint32_t visitMidpoints(std::span<const double> a, std::span<const double> b, double length,
                               Workspace& ws, Visit&& visit) const {
    const auto n = static_cast<std::uint32_t>(roadmap::motionSegments(length, resolution_));
    for (std::uint32_t first = 0; first < n; first += kernels::kLanes) {
      const std::uint32_t count = std::min<std::uint32_t>(kernels::kLanes, n - first);
      ws.cameras.compute(a, b, n, first, count);
      for (std::uint32_t k = 0; k < count; ++k) {
        for (std::size_t c = 0; c < cameras_.size(); ++c)
          ws.camera_poses[c] = ws.cameras.camera(k, c);
        visit(first + k, evaluate(ws));
      }
    }
    return n;
  }

  const roadmap::ConfigurationChecker& checker() const noexcept { return checker_; }
  /// The first camera's kernel (every camera's sees the same regions).
  const kernels::VisibilityKernel& kernel() const noexcept { return *cameras_.front().kernel; }
  const std::vector<LabelCamera>& cameras() const noexcept { return cameras_; }
  double resolution() const noexcept { return resolution_; }
  /// N for the exposure integral: the bundle size of the rays model, 0 for the analytic one.
  std::uint64_t bundleRays() const noexcept;
  /// Throws kernels::EmbreeError if Embree reported an error to any camera's occluders.
  void throwIfEmbreeError() const;

 private:
  /// Every camera's answer at the poses in ws.camera_poses.
  SegmentSight evaluate(Workspace& ws) const noexcept;
  /// Adds one segment's answers to the tally, the per-region counts and the sighting runs.
  void count(const SegmentSight& sight, Workspace& ws, MotionTally& tally) const;
  /// Moves the per-region counts into `seen` (ascending) and the runs into `sightings`, and
  /// clears them.
  void flush(Workspace& ws, std::vector<RegionSeen>& seen,
             std::vector<std::uint32_t>* sightings) const;

  const roadmap::ConfigurationChecker& checker_;
  std::vector<LabelCamera> cameras_;
  std::shared_ptr<const kernels::LaneKinematics> lanes_;  ///< null: the checker's camera lanes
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
