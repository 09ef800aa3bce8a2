#pragma once
// Building the PRM* roadmap of one planning group in one scene.
//
// Two builders, one connection rule (KStarRule), one motion check (motionValid), one file:
//  - Parallel (default): draws candidate i from IndexedSampler(seed) and keeps the first N
//    valid ones in index order (validity checked in parallel); links every vertex to its
//    k(N) nearest others (nanoflann k-d tree), checks each distinct pair once in parallel and
//    keeps the valid ones, so the graph is the symmetric union of the k-nearest relations.
//    Every step is a pure function of (seed, index): the bytes do not depend on the threads.
//  - Ompl: ompl::geometric::PRMstar::growRoadmap until N milestones; milestone i connects to
//    its k(i) nearest predecessors (OMPL's KStarStrategy). The graph is copied out of
//    PRM::getRoadmap() (PlannerData would drop isolated milestones and the edge weights) and the
//    lengths recomputed with euclideanDistance. Serial, seeded through ompl::RNG::setSeed,
//    which OMPL honours only before its first random number in a process.

#include <cstdint>
#include <functional>
#include <string_view>

#include "privmap/foundation/content_hash.hpp"
#include "privmap/foundation/progress.hpp"
#include "privmap/roadmap/configuration_checker.hpp"
#include "privmap/roadmap/roadmap_file.hpp"
#include "privmap/roadmap/roadmap_settings.hpp"

namespace privmap::roadmap {

struct BuildStats {
  double seconds = 0.0;               ///< whole build
  double sampling_seconds = 0.0;      ///< finding N valid states
  double neighbor_seconds = 0.0;      ///< k-d tree and k-nearest queries (parallel builder)
  double validation_seconds = 0.0;    ///< checking candidate edges (parallel builder)
  std::uint64_t samples_drawn = 0;    ///< candidates up to the last kept one
  std::uint64_t candidate_edges = 0;  ///< distinct pairs checked
  std::uint64_t states_checked = 0;   ///< interior motion-check states over all edges
  std::size_t threads = 1;
  std::size_t k = 0;  ///< k(N) (parallel builder)
};

struct BuildResult {
  RoadmapInfo info;
  RoadmapGraph graph;
  BuildStats stats;
};

/// Builds the roadmap of checker.group() (bounds as the checker enforces them). Throws
/// InputError for N < 2, a non-positive resolution, unbounded variables, or a group in which
/// no valid state turns up.
BuildResult buildRoadmap(const ConfigurationChecker& checker, const RoadmapSettings& settings,
                         const ContentHash& scene_hash, const Progress& progress = {});

}  // namespace privmap::roadmap
