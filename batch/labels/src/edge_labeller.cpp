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

void EdgeLabels::append(const MotionTally& tally, std::span<const RegionSeen> regions,
                        std::span<const std::uint32_t> sightings) {
  segments.push_back(tally.segments);
  violating.push_back(tally.violating);
  exposed_rays.push_back(tally.exposed_rays);
  region_seen.insert(region_seen.end(), regions.begin(), regions.end());
  region_offsets.push_back(region_seen.size());
  if (cameras > 1)
    camera_exposed_rays.insert(camera_exposed_rays.end(), tally.camera_exposed_rays.begin(),
                               tally.camera_exposed_rays.begin() + cameras);
  sighting_words.insert(sighting_words.end(), sightings.begin(), sightings.end());
  sighting_offsets.push_back(sighting_words.size());
  if (tally.violating > 0 && sightings.empty()) sightings_known = false;
}

namespace {

std::vector<LabelCamera> groupCamera(const roadmap::ConfigurationChecker& checker,
                                     const kernels::VisibilityKernel& kernel) {
  return {LabelCamera{"camera", checker.group().camera, &kernel}};
}

bool lexicographicLess(std::span<const std::uint32_t> a, std::span<const std::uint32_t> b) {
  return std::lexicographical_compare(a.begin(), a.end(), b.begin(), b.end());
}

}  // namespace

EdgeLabeller::EdgeLabeller(const roadmap::ConfigurationChecker& checker,
                           const kernels::VisibilityKernel& kernel, double resolution)
    : EdgeLabeller(checker, groupCamera(checker, kernel), resolution) {}

EdgeLabeller::EdgeLabeller(const roadmap::ConfigurationChecker& checker,
                           std::vector<LabelCamera> cameras, double resolution)
    : checker_(checker), cameras_(std::move(cameras)), resolution_(resolution) {
  if (!(resolution > 0.0)) throw std::invalid_argument("EdgeLabeller: resolution must be > 0");
  if (cameras_.empty() || cameras_.size() > kMaxLabelCameras)
    throw std::invalid_argument("EdgeLabeller: 1 to " + std::to_string(kMaxLabelCameras) +
                                " cameras, not " + std::to_string(cameras_.size()));
  for (const LabelCamera& c : cameras_)
    if (!c.kernel || c.kernel->regions().size() != kernel().regions().size() ||
        c.kernel->settings().model != kernel().settings().model ||
        c.kernel->bundle().size() != kernel().bundle().size())
      throw std::invalid_argument(
          "EdgeLabeller: every camera needs a kernel of the same regions, "
          "model and bundle");
  // The group's own camera alone rides on the checker's camera lanes; other mounts get
  // lanes of their own links.
  if (cameras_.size() > 1 || cameras_.front().mount.link != checker.group().camera.link) {
    std::vector<std::int32_t> links;
    for (const LabelCamera& c : cameras_) links.push_back(c.mount.link);
    const Eigen::VectorXd& fixed = checker.fixedConfiguration();
    lanes_ = std::make_shared<const kernels::LaneKinematics>(
        checker.robot().tree(),
        std::span<const double>(fixed.data(), static_cast<std::size_t>(fixed.size())),
        checker.group().variables, links);
  }
}

std::uint64_t EdgeLabeller::bundleRays() const noexcept {
  return kernel().settings().model == kernels::VisibilityModel::Rays ? kernel().bundle().size() : 0;
}

void EdgeLabeller::throwIfEmbreeError() const {
  for (const LabelCamera& c : cameras_)
    if (const auto* occluders = c.kernel->occluders()) occluders->device().throwIfError();
}

EdgeLabeller::Workspace EdgeLabeller::makeWorkspace() const {
  const std::size_t d = checker_.group().dimension();
  std::vector<roadmap::CameraMount> mounts;
  std::vector<kernels::VisibilityKernel::Workspace> visibility;
  std::vector<kernels::PoseVisibility> poses;
  for (const LabelCamera& c : cameras_) {
    mounts.push_back(c.mount);
    visibility.push_back(c.kernel->makeWorkspace());
    poses.push_back(c.kernel->makeResult());
  }
  Workspace ws{
      checker_.makeWorkspace(),
      lanes_ ? MidpointCameras(checker_, *lanes_, std::move(mounts)) : MidpointCameras(checker_),
      std::move(visibility),
      std::move(poses),
      std::vector<roadmap::CameraPose>(cameras_.size()),
      {},
      std::vector<double>(d),
      std::vector<std::uint32_t>(kernel().regions().size(), 0),
      {},
      {},
      {},
      {}};
  ws.seen.reserve(kernel().regions().size());
  return ws;
}

roadmap::CameraPose EdgeLabeller::cameraAt(const roadmap::ConfigurationChecker& checker,
                                           std::span<const double> q,
                                           roadmap::ConfigurationChecker::Workspace& ws) noexcept {
  checker.toFull(q, ws.full);
  kernels::forwardKinematics(checker.robot().tree(), ws.full.data(), ws.link_poses.data());
  return roadmap::cameraPose(checker.group().camera, ws.link_poses.data());
}

MidpointCameras::MidpointCameras(const roadmap::ConfigurationChecker& checker)
    : MidpointCameras(checker, checker.cameraLanes(), {checker.group().camera}) {}

MidpointCameras::MidpointCameras(const roadmap::ConfigurationChecker& checker,
                                 const kernels::LaneKinematics& lanes,
                                 std::vector<roadmap::CameraMount> mounts)
    : lanes_(&lanes),
      mounts_(std::move(mounts)),
      fk_(lanes.makeWorkspace()),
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
  lanes_->compute(lane_q_.data(), fk_);
}

roadmap::CameraPose MidpointCameras::camera(std::size_t k, std::size_t c) const noexcept {
  const roadmap::CameraMount& mount = mounts_[c];
  return roadmap::cameraPose(mount, kernels::LaneKinematics::pose(fk_, mount.link, k));
}

SegmentSight EdgeLabeller::evaluate(Workspace& ws) const noexcept {
  for (std::size_t c = 0; c < cameras_.size(); ++c)
    cameras_[c].kernel->evaluate(ws.camera_poses[c].position, ws.camera_poses[c].frame,
                                 ws.visibility[c], ws.poses[c]);
  if (cameras_.size() == 1) return {ws.camera_poses, ws.poses, ws.poses.front().seen};
  ws.seen.clear();
  for (const kernels::PoseVisibility& p : ws.poses) {
    const std::size_t before = ws.seen.size();
    ws.seen.insert(ws.seen.end(), p.seen.begin(), p.seen.end());
    std::inplace_merge(ws.seen.begin(), ws.seen.begin() + static_cast<std::ptrdiff_t>(before),
                       ws.seen.end());
  }
  ws.seen.erase(std::unique(ws.seen.begin(), ws.seen.end()), ws.seen.end());
  return {ws.camera_poses, ws.poses, ws.seen};
}

bool EdgeLabeller::seesAt(std::span<const double> q, Workspace& ws) const {
  checker_.toFull(q, ws.fk.full);
  kernels::forwardKinematics(checker_.robot().tree(), ws.fk.full.data(), ws.fk.link_poses.data());
  for (std::size_t c = 0; c < cameras_.size(); ++c)
    ws.camera_poses[c] = roadmap::cameraPose(cameras_[c].mount, ws.fk.link_poses.data());
  return !evaluate(ws).seen.empty();
}

bool EdgeLabeller::sightsAt(std::span<const double> q, Workspace& ws,
                            std::vector<std::uint32_t>& pairs) const {
  const bool seen = seesAt(q, ws);
  const auto cameras = static_cast<std::uint32_t>(cameras_.size());
  pairs.clear();
  for (std::uint32_t c = 0; c < cameras; ++c)
    for (const std::uint32_t r : ws.poses[c].seen) pairs.push_back(r * cameras + c);
  std::sort(pairs.begin(), pairs.end());
  return seen;
}

void EdgeLabeller::count(const SegmentSight& sight, Workspace& ws, MotionTally& tally) const {
  const auto cameras = static_cast<std::uint32_t>(cameras_.size());
  ws.pairs.clear();
  bool traced = false;  // a segment counts once, whichever cameras traced rays
  for (std::uint32_t c = 0; c < cameras; ++c) {
    const kernels::PoseVisibility& pose = sight.visibility[c];
    tally.rays_traced += pose.rays_traced;
    traced = traced || pose.rays_traced > 0;
    if (pose.seen.empty()) continue;
    tally.exposed_rays += pose.rays_exposed;
    tally.camera_exposed_rays[c] += pose.rays_exposed;
    for (const std::uint32_t r : pose.seen) ws.pairs.push_back(r * cameras + c);
  }
  tally.segments_traced += traced;
  if (sight.seen.empty()) return;
  ++tally.violating;
  for (const std::uint32_t r : sight.seen)
    if (ws.region_segments[r]++ == 0) ws.touched.push_back(r);
  if (cameras > 1) std::sort(ws.pairs.begin(), ws.pairs.end());
  // The segment joins the run of its pairs (a motion has few distinct ones).
  for (const std::uint32_t start : ws.run_starts) {
    const std::span<const std::uint32_t> run(ws.runs.data() + start + 2, ws.runs[start + 1]);
    if (std::ranges::equal(run, ws.pairs)) {
      ++ws.runs[start];
      return;
    }
  }
  ws.run_starts.push_back(static_cast<std::uint32_t>(ws.runs.size()));
  ws.runs.push_back(1);
  ws.runs.push_back(static_cast<std::uint32_t>(ws.pairs.size()));
  ws.runs.insert(ws.runs.end(), ws.pairs.begin(), ws.pairs.end());
}

void EdgeLabeller::flush(Workspace& ws, std::vector<RegionSeen>& seen,
                         std::vector<std::uint32_t>* sightings) const {
  std::sort(ws.touched.begin(), ws.touched.end());
  for (const std::uint32_t r : ws.touched) {
    seen.push_back({r, ws.region_segments[r]});
    ws.region_segments[r] = 0;
  }
  ws.touched.clear();
  if (sightings) {
    const auto pairsAt = [&](std::uint32_t start) {
      return std::span<const std::uint32_t>(ws.runs.data() + start + 2, ws.runs[start + 1]);
    };
    std::sort(ws.run_starts.begin(), ws.run_starts.end(), [&](std::uint32_t x, std::uint32_t y) {
      return lexicographicLess(pairsAt(x), pairsAt(y));
    });
    for (const std::uint32_t start : ws.run_starts)
      sightings->insert(sightings->end(), ws.runs.begin() + start,
                        ws.runs.begin() + start + 2 + ws.runs[start + 1]);
  }
  ws.runs.clear();
  ws.run_starts.clear();
}

MotionTally EdgeLabeller::label(std::span<const double> a, std::span<const double> b, double length,
                                Workspace& ws, std::vector<RegionSeen>& seen,
                                std::vector<std::uint32_t>* sightings) const {
  MotionTally tally;
  tally.segments = visitMidpoints(
      a, b, length, ws, [&](std::uint32_t, const SegmentSight& s) { count(s, ws, tally); });
  flush(ws, seen, sightings);
  return tally;
}

MotionTally EdgeLabeller::labelPoses(std::span<const Eigen::Vector3d> apex,
                                     std::span<const Eigen::Matrix3d> frame, Workspace& ws,
                                     std::vector<RegionSeen>& seen,
                                     std::vector<std::uint32_t>* sightings) const {
  if (cameras_.size() != 1)
    throw std::logic_error("EdgeLabeller::labelPoses: only for a labeller of one camera");
  MotionTally tally;
  tally.segments = static_cast<std::uint32_t>(apex.size());
  for (std::size_t i = 0; i < apex.size(); ++i) {
    ws.camera_poses.front().position = apex[i];
    ws.camera_poses.front().frame = frame[i];
    count(evaluate(ws), ws, tally);
  }
  flush(ws, seen, sightings);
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
  std::vector<std::uint32_t> sightings;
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
  labels.sighting_offsets.assign(edges + 1, 0);
  const auto cameras = static_cast<std::uint32_t>(labeller.cameras().size());
  labels.cameras = cameras;
  if (cameras > 1) labels.camera_exposed_rays.assign(edges * cameras, 0);
  std::vector<std::uint64_t> region_counts(edges, 0), sighting_counts(edges, 0);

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
              const std::size_t words_before = chunk.sightings.size();
              MotionTally t;
              if ((active.empty() || active[e]) && poses) {
                const std::size_t first = poses->offsets[e], n = poses->offsets[e + 1] - first;
                t = labeller.labelPoses({poses->apex.data() + first, n},
                                        {poses->frame.data() + first, n}, ws, chunk.seen,
                                        &chunk.sightings);
              } else if (active.empty() || active[e]) {
                t = labeller.label(graph.state(graph.source(e)), graph.state(graph.target(e)),
                                   graph.length(e), ws, chunk.seen, &chunk.sightings);
              } else {
                t.segments = static_cast<std::uint32_t>(
                    roadmap::motionSegments(graph.length(e), labeller.resolution()));
              }
              labels.segments[e] = t.segments;
              labels.violating[e] = t.violating;
              labels.exposed_rays[e] = t.exposed_rays;
              for (std::uint32_t k = 0; k < cameras && cameras > 1; ++k)
                labels.camera_exposed_rays[e * cameras + k] = t.camera_exposed_rays[k];
              region_counts[e] = chunk.seen.size() - before;
              sighting_counts[e] = chunk.sightings.size() - words_before;
              chunk.segments_traced += t.segments_traced;
              chunk.rays_traced += t.rays_traced;
            }
            progress.step(end - c * kChunkEdges);
            progress.throwIfCancelled();
          }
        });
  });
  labeller.throwIfEmbreeError();

  LabelStats s;
  for (std::size_t e = 0; e < edges; ++e) {
    labels.region_offsets[e + 1] = labels.region_offsets[e] + region_counts[e];
    labels.sighting_offsets[e + 1] = labels.sighting_offsets[e] + sighting_counts[e];
  }
  labels.region_seen.reserve(labels.region_offsets.back());
  labels.sighting_words.reserve(labels.sighting_offsets.back());
  for (Chunk& chunk : per_chunk) {
    labels.region_seen.insert(labels.region_seen.end(), chunk.seen.begin(), chunk.seen.end());
    labels.sighting_words.insert(labels.sighting_words.end(), chunk.sightings.begin(),
                                 chunk.sightings.end());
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
