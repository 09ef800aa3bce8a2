#pragma once
// What the camera sees along a planner's path, labelled densely as the roadmap's edges are.
//
// A path is a polyline of group configurations. Each consecutive motion a → b is labelled by
// EdgeLabeller::label with L = euclideanDistance(a, b) (the roadmap metric): cut into
// ceil(L / resolution) segments, visibility at each midpoint. The path's measures are the sums
// over its motions in path order, so a path that is one roadmap edge measures as that edge.

#include <span>
#include <vector>

#include "privmap/labels/edge_labeller.hpp"

namespace privmap::batch {

struct PathPrivacy {
  double length = 0.0;       ///< ΣL
  double violation = 0.0;    ///< ΣV: length along which the camera sees some region
  double exposure = 0.0;     ///< Σ exposure integral (0 for the analytic model)
  std::vector<double> seen;  ///< per region of the labeller's kernel: seen length
  std::size_t segments = 0;  ///< label segments evaluated

  double violationFraction() const noexcept { return length > 0.0 ? violation / length : 0.0; }
};

/// Labels the polyline `states` (each of the labeller's group dimension) motion by motion.
/// `regions`: the number of privacy regions (the size of `seen`). Fewer than two states give
/// zero length.
PathPrivacy measurePathPrivacy(std::span<const std::vector<double>> states,
                               const EdgeLabeller& labeller, std::size_t regions,
                               EdgeLabeller::Workspace& workspace);

}  // namespace privmap::batch
