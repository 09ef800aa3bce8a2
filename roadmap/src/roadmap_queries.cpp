#include "privmap/roadmap/roadmap_queries.hpp"

#include <tbb/parallel_for.h>

#include "privmap/roadmap/connection_strategy.hpp"
#include "privmap/roadmap/state_space.hpp"

namespace privmap::roadmap {

std::vector<QueryLink> connectToRoadmap(const RoadmapGraph& graph, const NearestNeighbors& nn,
                                        const ConfigurationChecker& checker, MotionWorkspace& ws,
                                        std::span<const double> q, double resolution) {
  const std::size_t k = KStarRule{graph.dimension()}.k(graph.vertexCount() + 1);
  std::vector<Neighbor> near;
  nn.nearest(q, k, near);
  std::vector<QueryLink> links;
  for (const Neighbor& n : near)
    if (motionValid(checker, ws, q, graph.state(n.index), resolution))
      links.push_back({n.index, n.distance});
  return links;
}

std::vector<std::vector<double>> sampleValidStates(const ConfigurationChecker& checker,
                                                   const IndexedSampler& sampler, std::size_t count,
                                                   std::uint64_t max_samples) {
  std::vector<std::vector<double>> out;
  auto ws = checker.makeWorkspace();
  std::vector<double> q(checker.group().dimension());
  for (std::uint64_t i = 0; out.size() < count && i < max_samples; ++i) {
    sampler.sample(i, q);
    if (checker.isValid(q, ws)) out.push_back(q);
  }
  return out;
}

ConnectivityReport measureQueryConnectivity(const RoadmapGraph& graph,
                                            const ConfigurationChecker& checker, double resolution,
                                            std::size_t queries, std::uint64_t seed) {
  const GroupStateSpace space = GroupStateSpace::fromGroup(checker.robot(), checker.group());
  const std::size_t d = space.dimension();
  const IndexedSampler sampler(space, seed, /*stream=*/0x9e57);
  // Valid query states: the first 2·queries valid samples of the stream, in order.
  const std::vector<std::vector<double>> ends =
      sampleValidStates(checker, sampler, 2 * queries, 1'000'000 + 1000 * queries);
  const Components components = connectedComponents(graph);
  const NearestNeighbors nn(graph.states(), d);
  // A pair connects when some link of the start and some link of the goal share a component.
  ConnectivityReport report;
  report.queries = ends.size() / 2;
  std::vector<std::vector<std::uint32_t>> reach(ends.size());
  tbb::parallel_for(std::size_t{0}, ends.size(), [&](std::size_t i) {
    MotionWorkspace ws(checker);
    for (const QueryLink& l : connectToRoadmap(graph, nn, checker, ws, ends[i], resolution))
      reach[i].push_back(components.label[l.vertex]);
  });
  for (std::size_t p = 0; p < report.queries; ++p) {
    const auto& a = reach[2 * p];
    const auto& b = reach[2 * p + 1];
    if (a.empty() || b.empty()) {
      ++report.unattached;
      continue;
    }
    bool shared = false;
    for (const std::uint32_t x : a)
      for (const std::uint32_t y : b) shared = shared || x == y;
    report.connected += shared;
  }
  return report;
}

}  // namespace privmap::roadmap
