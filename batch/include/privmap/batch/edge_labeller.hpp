#pragma once
// Labels straight motions with what the camera sees (DESIGN.md, "Edge label"): the serial
// per-motion labeller, and the whole roadmap labelled once by TBB running that same labeller
// over ranges of edges, with one workspace per thread.
//
// Determinism: each edge's label depends only on its endpoints, so the labels are the same
// bits for every thread count; the per-region parts of chunks of edges are concatenated in edge
// order.

#include <cstdint>
#include <span>
#include <vector>

#include "privmap/batch/edge_labels.hpp"
#include "privmap/batch/progress.hpp"
#include "privmap/kernels/visibility.hpp"
#include "privmap/roadmap/configuration_checker.hpp"
#include "privmap/roadmap/roadmap_graph.hpp"

namespace privmap::batch {

class EdgeLabeller {
 public:
  /// `checker` supplies the group (its variables, its camera) and the fixed configuration;
  /// `resolution` is the longest a segment may be. Both objects must outlive the labeller.
  EdgeLabeller(const roadmap::ConfigurationChecker& checker,
               const kernels::VisibilityKernel& kernel, double resolution);

  /// One thread's scratch; reuse it for every motion, never share it.
  struct Workspace {
    roadmap::ConfigurationChecker::Workspace fk;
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

  const roadmap::ConfigurationChecker& checker() const noexcept { return checker_; }
  const kernels::VisibilityKernel& kernel() const noexcept { return kernel_; }
  double resolution() const noexcept { return resolution_; }
  /// N for the exposure integral: the bundle size of the rays model, 0 for the analytic one.
  std::uint64_t bundleRays() const noexcept;

 private:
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

/// Labels every edge of `graph`. threads = 0: all cores. `progress` (may be null) is ticked
/// once per edge. Throws kernels::EmbreeError if Embree reported an error.
EdgeLabels labelRoadmap(const roadmap::RoadmapGraph& graph, const EdgeLabeller& labeller,
                        std::size_t threads, ProgressBar* progress, LabelStats* stats = nullptr);

}  // namespace privmap::batch
