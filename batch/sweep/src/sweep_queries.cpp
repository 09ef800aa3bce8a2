#include "privmap/sweep/sweep_queries.hpp"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <iterator>

#include "privmap/foundation/input_error.hpp"
#include "privmap/foundation/thread_arena.hpp"
#include "privmap/kernels/embree_device.hpp"
#include "privmap/roadmap/nearest_neighbors.hpp"
#include "privmap/roadmap/roadmap_queries.hpp"
#include "privmap/roadmap/sampling.hpp"

namespace privmap::batch {

namespace {

/// Streams of the query seed, apart from the roadmap's own sampling streams.
constexpr std::uint64_t kQueryStateStream = 0x5eed5;
constexpr std::uint64_t kQueryVertexStream = 0x5eed7;

/// The end's in-view flag and (with `connections`) its connections' labels, by `labeller`.
void labelEnd(QueryEnd& end, const roadmap::RoadmapGraph& graph, const EdgeLabeller& labeller,
              EdgeLabeller::Workspace& ws, bool connections) {
  end.in_view = labeller.sightsAt(end.q, ws, end.view_pairs);
  if (!connections) return;
  for (QueryConnection& c : end.connections) {
    // The roadmap metric exactly as the labeller and the roadmap compute it.
    const auto target = graph.state(c.vertex);
    const double length = roadmap::euclideanDistance(end.q, target);
    c.regions_seen.clear();
    c.sightings.clear();
    const MotionTally t = labeller.label(end.q, target, length, ws, c.regions_seen, &c.sightings);
    c.segments = t.segments;
    c.tally = t;
    c.measures = measures(length, t.segments, t.violating, t.exposed_rays, labeller.bundleRays());
  }
}

std::vector<SweepQuery> vertexQueries(const roadmap::RoadmapGraph& graph,
                                      const EdgeLabeller& labeller, const QueryOptions& options) {
  const std::size_t n = graph.vertexCount();
  if (n < 2)
    throw InputError("--query-vertices: the roadmap has " + std::to_string(n) +
                     " vertices; a query needs two");
  std::vector<SweepQuery> queries(options.count);
  const std::uint64_t key = roadmap::splitmix64(options.seed ^ kQueryVertexStream);
  std::uint64_t draw = 0;
  auto next = [&] { return static_cast<std::uint32_t>(roadmap::splitmix64(key + draw++) % n); };
  EdgeLabeller::Workspace ws = labeller.makeWorkspace();
  for (SweepQuery& query : queries) {
    const std::uint32_t s = next();
    std::uint32_t g = next();
    while (g == s) g = next();
    for (auto [end, v] : {std::pair{&query.start, s}, std::pair{&query.goal, g}}) {
      const auto state = graph.state(v);
      end->q.assign(state.begin(), state.end());
      end->connections.push_back({v, {}, {}, 0, {}, {}});
      labelEnd(*end, graph, labeller, ws, /*connections=*/false);
    }
  }
  return queries;
}

/// The range [first, first + only) of `count` items that `options` asks for.
std::pair<std::size_t, std::size_t> queryRange(const QueryOptions& options) {
  const std::size_t first = std::min(options.first, options.count);
  const std::size_t rest = options.count - first;
  return {first, first + (options.only ? std::min(options.only, rest) : rest)};
}

/// Every state joined to the roadmap by the PRM* rule, with labelled connections (parallel).
std::vector<QueryEnd> connectEnds(const roadmap::RoadmapGraph& graph, const EdgeLabeller& labeller,
                                  double resolution, const std::vector<std::vector<double>>& states,
                                  const QueryOptions& options) {
  const roadmap::ConfigurationChecker& checker = labeller.checker();
  const roadmap::NearestNeighbors nn(graph.states(), graph.dimension());
  std::vector<QueryEnd> ends(states.size());
  runWithThreads(options.threads, [&] {
    tbb::parallel_for(std::size_t{0}, states.size(), [&](std::size_t i) {
      roadmap::MotionWorkspace motion(checker);
      EdgeLabeller::Workspace ws = labeller.makeWorkspace();
      QueryEnd& end = ends[i];
      end.q = states[i];
      for (const roadmap::QueryLink& link :
           roadmap::connectToRoadmap(graph, nn, checker, motion, end.q, resolution)) {
        if (!options.blocked_vertices.empty() && options.blocked_vertices[link.vertex]) continue;
        end.connections.push_back({link.vertex, {}, {}, 0, {}, {}});
      }
      labelEnd(end, graph, labeller, ws, /*connections=*/true);
    });
  });
  labeller.throwIfEmbreeError();
  return ends;
}

/// Ends 2p and 2p + 1 as query p's start and goal.
std::vector<SweepQuery> pairUp(std::vector<QueryEnd> ends) {
  std::vector<SweepQuery> queries(ends.size() / 2);
  for (std::size_t p = 0; p < queries.size(); ++p)
    queries[p] = {std::move(ends[2 * p]), std::move(ends[2 * p + 1])};
  return queries;
}

}  // namespace

std::vector<SweepQuery> makeQueries(const roadmap::RoadmapGraph& graph,
                                    const EdgeLabeller& labeller, double resolution,
                                    const QueryOptions& options) {
  const auto [first, end] = queryRange(options);
  if (options.vertices) {
    std::vector<SweepQuery> all = vertexQueries(graph, labeller, options);
    return {std::make_move_iterator(all.begin() + static_cast<std::ptrdiff_t>(first)),
            std::make_move_iterator(all.begin() + static_cast<std::ptrdiff_t>(end))};
  }

  const roadmap::ConfigurationChecker& checker = labeller.checker();
  const auto space = roadmap::GroupStateSpace::fromGroup(checker.robot(), checker.group());
  const roadmap::IndexedSampler sampler(space, options.seed, kQueryStateStream);
  const std::size_t wanted = 2 * options.count;
  const auto states =
      roadmap::sampleValidStates(checker, sampler, wanted, 1'000'000 + 1000 * wanted);
  if (states.size() < wanted)
    throw InputError("--queries: found only " + std::to_string(states.size()) +
                     " valid configurations of group '" + checker.group().name + "' in " +
                     std::to_string(1'000'000 + 1000 * wanted) + " random draws; " +
                     std::to_string(wanted) + " are needed");

  // Every query's ends are drawn (they fix which draws the later queries get); only the range
  // is connected.
  const std::vector<std::vector<double>> range(
      states.begin() + static_cast<std::ptrdiff_t>(2 * first),
      states.begin() + static_cast<std::ptrdiff_t>(2 * end));
  return pairUp(connectEnds(graph, labeller, resolution, range, options));
}

std::vector<SweepQuery> connectQueries(
    const roadmap::RoadmapGraph& graph, const EdgeLabeller& labeller, double resolution,
    std::span<const std::pair<std::vector<double>, std::vector<double>>> ends,
    const QueryOptions& options) {
  std::vector<std::vector<double>> states;
  for (const auto& [start, goal] : ends) {
    states.push_back(start);
    states.push_back(goal);
  }
  return pairUp(connectEnds(graph, labeller, resolution, states, options));
}

std::vector<SweepQuery> relabelQueries(const std::vector<SweepQuery>& queries,
                                       const roadmap::RoadmapGraph& graph,
                                       const EdgeLabeller& labeller, const QueryOptions& options) {
  std::vector<SweepQuery> out = queries;
  runWithThreads(options.threads, [&] {
    tbb::parallel_for(std::size_t{0}, 2 * out.size(), [&](std::size_t i) {
      EdgeLabeller::Workspace ws = labeller.makeWorkspace();
      QueryEnd& end = i % 2 ? out[i / 2].goal : out[i / 2].start;
      labelEnd(end, graph, labeller, ws, /*connections=*/!options.vertices);
    });
  });
  labeller.throwIfEmbreeError();
  return out;
}

}  // namespace privmap::batch

namespace privmap::batch {

std::vector<SweepQuery> focusQueries(const std::vector<SweepQuery>& queries, std::uint32_t cameras,
                                     std::size_t region_count, const LabelFocus& focus,
                                     std::uint64_t bundle_rays) {
  std::vector<SweepQuery> out = queries;
  if (focus.whole()) return out;
  // An end's view as one motion of one segment seeing its pairs.
  FocusScratch scratch;
  std::vector<RegionSeen> regions;
  std::vector<std::uint32_t> words;
  for (SweepQuery& query : out)
    for (QueryEnd* end : {&query.start, &query.goal}) {
      const std::vector<std::uint32_t> view = end->view_pairs;
      std::vector<std::uint32_t> run{1, static_cast<std::uint32_t>(view.size())};
      run.insert(run.end(), view.begin(), view.end());
      regions.clear();
      end->view_pairs.clear();
      const MotionTally one{1, view.empty() ? 0u : 1u, 0};
      const MotionTally seen =
          focusMotion({one, {}, view.empty() ? std::span<const std::uint32_t>() : std::span(run)},
                      cameras, region_count, focus, regions, words, scratch);
      if (seen.violating) end->view_pairs.assign(words.begin() + 2, words.end());
      words.clear();
      end->in_view = seen.violating > 0;
      for (QueryConnection& c : end->connections) {
        if (c.segments == 0) continue;  // a vertex end's zero-length connection
        const std::vector<std::uint32_t> all = std::move(c.sightings);
        c.regions_seen.clear();
        c.sightings.clear();
        c.tally = focusMotion({c.tally, {}, all}, cameras, region_count, focus, c.regions_seen,
                              c.sightings, scratch);
        c.measures = measures(c.measures.length, c.tally.segments, c.tally.violating,
                              c.tally.exposed_rays, bundle_rays);
      }
    }
  return out;
}

}  // namespace privmap::batch
