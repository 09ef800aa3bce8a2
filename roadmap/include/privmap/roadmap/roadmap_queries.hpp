#pragma once
// Joining query configurations to a roadmap, and how well a roadmap answers random queries.
//
// A query state connects to the roadmap as a new vertex would: to its k(N + 1) nearest
// vertices (KStarRule), keeping the connections whose motion is valid.

#include <cstdint>
#include <span>
#include <vector>

#include "privmap/roadmap/configuration_checker.hpp"
#include "privmap/roadmap/motion_validation.hpp"
#include "privmap/roadmap/nearest_neighbors.hpp"
#include "privmap/roadmap/roadmap_graph.hpp"
#include "privmap/roadmap/sampling.hpp"

namespace privmap::roadmap {

struct QueryLink {
  std::uint32_t vertex = 0;
  double length = 0.0;
};

/// The valid PRM* connections of q (assumed valid) to the roadmap, nearest first.
/// `nn` indexes graph.states().
std::vector<QueryLink> connectToRoadmap(const RoadmapGraph& graph, const NearestNeighbors& nn,
                                        const ConfigurationChecker& checker, MotionWorkspace& ws,
                                        std::span<const double> q, double resolution);

/// The first `count` valid samples of the sampler's stream, in index order (so the same for
/// every run and thread count); fewer when `max_samples` draws do not find them.
std::vector<std::vector<double>> sampleValidStates(const ConfigurationChecker& checker,
                                                   const IndexedSampler& sampler, std::size_t count,
                                                   std::uint64_t max_samples);

struct ConnectivityReport {
  std::size_t queries = 0;
  std::size_t connected = 0;   ///< start and goal reach the same component
  std::size_t unattached = 0;  ///< start or goal has no valid connection at all
  double fraction() const noexcept {
    return queries ? static_cast<double>(connected) / static_cast<double>(queries) : 0.0;
  }
};

/// Draws `queries` random valid start/goal pairs (deterministic by seed), connects both ends
/// and counts the pairs whose ends land in one connected component. Runs in parallel.
ConnectivityReport measureQueryConnectivity(const RoadmapGraph& graph,
                                            const ConfigurationChecker& checker, double resolution,
                                            std::size_t queries = 100, std::uint64_t seed = 2023);

}  // namespace privmap::roadmap
