#include "privmap/labels/edge_labeller.hpp"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>
#include <stdexcept>

#include "privmap/foundation/thread_arena.hpp"
#include "privmap/kernels/embree_device.hpp"
#include "privmap/kernels/kinematic_tree.hpp"

namespace privmap::batch {

void EdgeLabels::append(const MotionTally& tally, std::span<const RegionSeen> regions) {
  segments.push_back(tally.segments);
  violating.push_back(tally.violating);
  exposed_rays.push_back(tally.exposed_rays);
  region_seen.insert(region_seen.end(), regions.begin(), regions.end());
  region_offsets.push_back(region_seen.size());
}

EdgeLabeller::EdgeLabeller(const roadmap::ConfigurationChecker& checker,
                           const kernels::VisibilityKernel& kernel, double resolution)
    : checker_(checker), kernel_(kernel), resolution_(resolution) {
  if (!(resolution > 0.0)) throw std::invalid_argument("EdgeLabeller: resolution must be > 0");
}

std::uint64_t EdgeLabeller::bundleRays() const noexcept {
  return kernel_.settings().model == kernels::VisibilityModel::Rays ? kernel_.bundle().size() : 0;
}

EdgeLabeller::Workspace EdgeLabeller::makeWorkspace() const {
  const std::size_t d = checker_.group().dimension();
  return Workspace{checker_.makeWorkspace(),
                   MidpointCameras(checker_),
                   kernel_.makeWorkspace(),
                   kernel_.makeResult(),
                   std::vector<double>(d),
                   std::vector<std::uint32_t>(kernel_.regions().size(), 0),
                   {}};
}

roadmap::CameraPose EdgeLabeller::cameraAt(const roadmap::ConfigurationChecker& checker,
                                           std::span<const double> q,
                                           roadmap::ConfigurationChecker::Workspace& ws) noexcept {
  checker.toFull(q, ws.full);
  kernels::forwardKinematics(checker.robot().tree(), ws.full.data(), ws.link_poses.data());
  return roadmap::cameraPose(checker.group().camera, ws.link_poses.data());
}

MidpointCameras::MidpointCameras(const roadmap::ConfigurationChecker& checker)
    : checker_(&checker),
      fk_(checker.cameraLanes().makeWorkspace()),
      q_(checker.group().dimension()),
      lane_q_(checker.group().dimension() * kernels::kLanes) {}

void MidpointCameras::compute(std::span<const double> a, std::span<const double> b, std::uint32_t n,
                              std::uint32_t first, std::uint32_t count) noexcept {
  const double inv = 1.0 / static_cast<double>(n);
  for (std::size_t k = 0; k < kernels::kLanes; ++k) {
    // Unused lanes repeat the last midpoint.
    const auto i = first + static_cast<std::uint32_t>(std::min<std::size_t>(k, count - 1));
    roadmap::interpolate(a, b, (static_cast<double>(i) + 0.5) * inv, q_);
    for (std::size_t j = 0; j < q_.size(); ++j) lane_q_[j * kernels::kLanes + k] = q_[j];
  }
  checker_->cameraLanes().compute(lane_q_.data(), fk_);
}

roadmap::CameraPose MidpointCameras::camera(std::size_t k) const noexcept {
  const roadmap::CameraMount& mount = checker_->group().camera;
  return roadmap::cameraPose(mount, kernels::LaneKinematics::pose(fk_, mount.link, k));
}

bool EdgeLabeller::seesAt(std::span<const double> q, Workspace& ws) const {
  const roadmap::CameraPose camera = cameraAt(checker_, q, ws.fk);
  kernel_.evaluate(camera.position, camera.frame, ws.visibility, ws.pose);
  return !ws.pose.seen.empty();
}

void EdgeLabeller::count(const kernels::PoseVisibility& pose, Workspace& ws,
                         MotionTally& tally) const {
  tally.rays_traced += pose.rays_traced;
  tally.segments_traced += pose.rays_traced > 0;
  if (pose.seen.empty()) return;
  ++tally.violating;
  tally.exposed_rays += pose.rays_exposed;
  for (const std::uint32_t r : pose.seen)
    if (ws.region_segments[r]++ == 0) ws.touched.push_back(r);
}

void EdgeLabeller::flush(Workspace& ws, std::vector<RegionSeen>& seen) const {
  std::sort(ws.touched.begin(), ws.touched.end());
  for (const std::uint32_t r : ws.touched) {
    seen.push_back({r, ws.region_segments[r]});
    ws.region_segments[r] = 0;
  }
  ws.touched.clear();
}

MotionTally EdgeLabeller::label(std::span<const double> a, std::span<const double> b, double length,
                                Workspace& ws, std::vector<RegionSeen>& seen) const {
  MotionTally tally;
  tally.segments =
      visitMidpoints(a, b, length, ws,
                     [&](std::uint32_t, const roadmap::CameraPose&,
                         const kernels::PoseVisibility& pose) { count(pose, ws, tally); });
  flush(ws, seen);
  return tally;
}

MotionTally EdgeLabeller::labelPoses(std::span<const Eigen::Vector3d> apex,
                                     std::span<const Eigen::Matrix3d> frame, Workspace& ws,
                                     std::vector<RegionSeen>& seen) const {
  MotionTally tally;
  tally.segments = static_cast<std::uint32_t>(apex.size());
  for (std::size_t i = 0; i < apex.size(); ++i) {
    kernel_.evaluate(apex[i], frame[i], ws.visibility, ws.pose);
    count(ws.pose, ws, tally);
  }
  flush(ws, seen);
  return tally;
}

MidpointPoses midpointPoses(const roadmap::RoadmapGraph& graph,
                            const roadmap::ConfigurationChecker& checker, double resolution,
                            std::size_t threads) {
  MidpointPoses poses;
  poses.offsets.assign(graph.edgeCount() + 1, 0);
  for (std::size_t e = 0; e < graph.edgeCount(); ++e)
    poses.offsets[e + 1] = poses.offsets[e] + roadmap::motionSegments(graph.length(e), resolution);
  poses.apex.resize(poses.offsets.back());
  poses.frame.resize(poses.offsets.back());
  tbb::enumerable_thread_specific<MidpointCameras> scratch(
      [&] { return MidpointCameras(checker); });
  runWithThreads(threads, [&] {
    tbb::parallel_for(std::size_t{0}, graph.edgeCount(), [&](std::size_t e) {
      MidpointCameras& cameras = scratch.local();
      const auto a = graph.state(graph.source(e)), b = graph.state(graph.target(e));
      const std::uint64_t at = poses.offsets[e];
      const auto n = static_cast<std::uint32_t>(poses.offsets[e + 1] - at);
      // The same midpoints, in the same arithmetic, as EdgeLabeller::visitMidpoints.
      for (std::uint32_t first = 0; first < n; first += kernels::kLanes) {
        const std::uint32_t count = std::min<std::uint32_t>(kernels::kLanes, n - first);
        cameras.compute(a, b, n, first, count);
        for (std::uint32_t k = 0; k < count; ++k) {
          const roadmap::CameraPose c = cameras.camera(k);
          poses.apex[at + first + k] = c.position;
          poses.frame[at + first + k] = c.frame;
        }
      }
    });
  });
  return poses;
}

namespace {

/// Edges per task: large enough to amortise the task, small enough to balance edges that see
/// people (slow) against edges that see nobody (fast).
constexpr std::size_t kChunkEdges = 64;

struct Chunk {
  std::vector<RegionSeen> seen;
  std::uint64_t segments_traced = 0, rays_traced = 0;
};

}  // namespace

EdgeLabels labelRoadmap(const roadmap::RoadmapGraph& graph, const EdgeLabeller& labeller,
                        std::size_t threads, const Progress& progress, LabelStats* stats,
                        std::span<const std::uint8_t> active, const MidpointPoses* poses) {
  const auto start = std::chrono::steady_clock::now();

  const std::size_t edges = graph.edgeCount();
  EdgeLabels labels;
  labels.segments.resize(edges);
  labels.violating.resize(edges);
  labels.exposed_rays.resize(edges);
  labels.region_offsets.assign(edges + 1, 0);
  std::vector<std::uint64_t> region_counts(edges, 0);

  const std::size_t chunks = (edges + kChunkEdges - 1) / kChunkEdges;
  std::vector<Chunk> per_chunk(chunks);
  tbb::enumerable_thread_specific<EdgeLabeller::Workspace> workspaces(
      [&] { return labeller.makeWorkspace(); });
  runWithThreads(threads, [&] {
    tbb::parallel_for(
        tbb::blocked_range<std::size_t>(0, chunks, 1),
        [&](const tbb::blocked_range<std::size_t>& range) {
          EdgeLabeller::Workspace& ws = workspaces.local();
          for (std::size_t c = range.begin(); c != range.end(); ++c) {
            Chunk& chunk = per_chunk[c];
            const std::size_t end = std::min(edges, (c + 1) * kChunkEdges);
            for (std::size_t e = c * kChunkEdges; e < end; ++e) {
              const std::size_t before = chunk.seen.size();
              MotionTally t;
              if ((active.empty() || active[e]) && poses) {
                const std::size_t first = poses->offsets[e], n = poses->offsets[e + 1] - first;
                t = labeller.labelPoses({poses->apex.data() + first, n},
                                        {poses->frame.data() + first, n}, ws, chunk.seen);
              } else if (active.empty() || active[e]) {
                t = labeller.label(graph.state(graph.source(e)), graph.state(graph.target(e)),
                                   graph.length(e), ws, chunk.seen);
              } else {
                t.segments = static_cast<std::uint32_t>(
                    roadmap::motionSegments(graph.length(e), labeller.resolution()));
              }
              labels.segments[e] = t.segments;
              labels.violating[e] = t.violating;
              labels.exposed_rays[e] = t.exposed_rays;
              region_counts[e] = chunk.seen.size() - before;
              chunk.segments_traced += t.segments_traced;
              chunk.rays_traced += t.rays_traced;
            }
            progress.step(end - c * kChunkEdges);
            progress.throwIfCancelled();
          }
        });
  });
  if (const auto* occluders = labeller.kernel().occluders()) occluders->device().throwIfError();

  LabelStats s;
  for (std::size_t e = 0; e < edges; ++e)
    labels.region_offsets[e + 1] = labels.region_offsets[e] + region_counts[e];
  labels.region_seen.reserve(labels.region_offsets.back());
  for (Chunk& chunk : per_chunk) {
    labels.region_seen.insert(labels.region_seen.end(), chunk.seen.begin(), chunk.seen.end());
    s.segments_traced += chunk.segments_traced;
    s.rays_traced += chunk.rays_traced;
  }
  if (stats) {
    const std::uint64_t bundle = labeller.bundleRays();
    s.threads = resolveThreads(threads);
    s.edges = edges;
    for (std::size_t e = 0; e < edges; ++e) {
      s.segments += labels.segments[e];
      const MotionMeasures m = labels.measuresOf(e, graph.length(e), bundle);
      s.total_length += m.length;
      s.violating_length += m.violation;
    }
    s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    *stats = s;
  }
  return labels;
}

}  // namespace privmap::batch
