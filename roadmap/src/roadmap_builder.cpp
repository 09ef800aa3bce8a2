#include "privmap/roadmap/roadmap_builder.hpp"

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/util/RandomNumbers.h>
#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/info.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_sort.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <mutex>

#include "privmap/foundation/input_error.hpp"
#include "privmap/foundation/stopwatch.hpp"
#include "privmap/roadmap/connection_strategy.hpp"
#include "privmap/roadmap/nearest_neighbors.hpp"
#include "privmap/roadmap/ompl_adapters.hpp"
#include "privmap/roadmap/sampling.hpp"
#include "privmap/roadmap/state_space.hpp"

namespace privmap::roadmap {

namespace {

/// One phase of a build on the caller's Progress: begun on construction, ended on destruction.
struct Phase {
  const Progress& p;
  Phase(const Progress& progress, std::string_view name, std::uint64_t total) : p(progress) {
    p.start(name, total);
  }
  ~Phase() { p.finish(); }
  void advance(std::uint64_t n) const {
    if (n) p.step(n);
    p.throwIfCancelled();
  }
};

/// The first `n` valid samples of the seed's stream, in index order.
std::vector<double> sampleValidStates(const ConfigurationChecker& checker,
                                      const GroupStateSpace& space, std::size_t n,
                                      std::uint64_t seed, const Phase& phase, BuildStats& stats) {
  const std::size_t d = space.dimension();
  const IndexedSampler sampler(space, seed);
  tbb::enumerable_thread_specific<ConfigurationChecker::Workspace> workspaces(
      [&] { return checker.makeWorkspace(); });
  std::vector<double> states;
  states.reserve(n * d);
  std::vector<std::uint8_t> valid;
  std::vector<double> q(d);
  std::uint64_t next = 0;  // first candidate index not yet drawn
  std::size_t kept = 0;
  const std::uint64_t give_up = 1'000'000 + 2'000ULL * n;
  while (kept < n) {
    // Size the batch from the acceptance rate so far; the kept states do not depend on it.
    const std::size_t remaining = n - kept;
    const double rate =
        next == 0 ? 0.5 : std::max(1e-3, static_cast<double>(kept) / static_cast<double>(next));
    const auto batch = static_cast<std::size_t>(
        std::clamp(1.1 * static_cast<double>(remaining) / rate + 64.0, 256.0, 65536.0));
    valid.assign(batch, 0);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, batch, 64), [&](const auto& r) {
      auto& ws = workspaces.local();
      std::vector<double> s(d);
      for (std::size_t i = r.begin(); i != r.end(); ++i) {
        sampler.sample(next + i, s);
        valid[i] = checker.isValid(s, ws);
      }
    });
    std::size_t added = 0;
    for (std::size_t i = 0; i < batch && kept < n; ++i) {
      if (!valid[i]) continue;
      sampler.sample(next + i, q);
      states.insert(states.end(), q.begin(), q.end());
      ++kept;
      ++added;
      stats.samples_drawn = next + i + 1;
    }
    next += batch;
    phase.advance(added);
    if (kept < n && next >= give_up)
      throw InputError(checker.robot().descriptionPath().string() + ": groups." + space.group +
                       ": only " + std::to_string(kept) + " of " + std::to_string(next) +
                       " random configurations are valid in this scene; cannot find " +
                       std::to_string(n) +
                       " roadmap vertices (is the robot in collision at its fixed configuration?)");
  }
  return states;
}

/// Candidate pairs: every vertex with its k nearest others, as (low << 32 | high) keys, sorted
/// and distinct. That sorted order is the canonical edge order, whatever the thread count.
std::vector<std::uint64_t> candidatePairs(const std::vector<double>& states, std::size_t d,
                                          std::size_t n, std::size_t k) {
  std::vector<std::uint64_t> pairs(n * k, ~std::uint64_t{0});
  {
    const NearestNeighbors nn(states, d);
    tbb::enumerable_thread_specific<std::vector<Neighbor>> scratch;
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 64), [&](const auto& r) {
      auto& found = scratch.local();
      for (std::size_t v = r.begin(); v != r.end(); ++v) {
        nn.nearest({states.data() + v * d, d}, k, found, static_cast<std::int64_t>(v));
        for (std::size_t j = 0; j < found.size(); ++j) {
          const std::uint64_t a = std::min<std::uint64_t>(v, found[j].index);
          const std::uint64_t b = std::max<std::uint64_t>(v, found[j].index);
          pairs[v * k + j] = (a << 32) | b;
        }
      }
    });
  }
  tbb::parallel_sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  if (!pairs.empty() && pairs.back() == ~std::uint64_t{0}) pairs.pop_back();  // unfilled slots
  return pairs;
}

/// Checks each pair's motion once, in parallel, and keeps the valid ones as edges in the pairs'
/// (canonical) order. Sets stats.states_checked.
std::vector<RoadmapGraph::Edge> connectPairs(const ConfigurationChecker& checker,
                                             const std::vector<double>& states, std::size_t d,
                                             const std::vector<std::uint64_t>& pairs,
                                             double resolution, const Progress& progress,
                                             BuildStats& stats) {
  std::vector<std::uint8_t> ok(pairs.size(), 0);
  std::atomic<std::uint64_t> states_checked{0};
  {
    const Phase phase(progress, "connecting", pairs.size());
    tbb::enumerable_thread_specific<MotionWorkspace> workspaces(
        [&] { return MotionWorkspace(checker); });
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, pairs.size(), 32), [&](const auto& r) {
      auto& ws = workspaces.local();
      const std::uint64_t before = ws.states_checked;
      for (std::size_t i = r.begin(); i != r.end(); ++i) {
        const std::size_t a = pairs[i] >> 32, b = pairs[i] & 0xffffffffULL;
        ok[i] = motionValid(checker, ws, {states.data() + a * d, d}, {states.data() + b * d, d},
                            resolution);
      }
      states_checked += ws.states_checked - before;
      phase.advance(r.size());
    });
  }
  stats.states_checked = states_checked;
  std::vector<RoadmapGraph::Edge> edges;
  edges.reserve(pairs.size());
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    if (!ok[i]) continue;
    const auto a = static_cast<std::uint32_t>(pairs[i] >> 32);
    const auto b = static_cast<std::uint32_t>(pairs[i] & 0xffffffffULL);
    edges.push_back({a, b,
                     euclideanDistance({states.data() + std::size_t{a} * d, d},
                                       {states.data() + std::size_t{b} * d, d})});
  }
  return edges;
}

RoadmapGraph buildParallel(const ConfigurationChecker& checker, const GroupStateSpace& space,
                           const RoadmapSettings& s, std::size_t n, const Progress& progress,
                           BuildStats& stats) {
  const std::size_t d = space.dimension();
  auto t = Clock::now();
  std::vector<double> states;
  {
    const Phase phase(progress, "sampling", n);
    states = sampleValidStates(checker, space, n, s.seed, phase, stats);
  }
  stats.sampling_seconds = secondsSince(t);

  t = Clock::now();
  const std::size_t k = KStarRule{d}.k(n);
  stats.k = k;
  const std::vector<std::uint64_t> pairs = candidatePairs(states, d, n, k);
  stats.neighbor_seconds = secondsSince(t);
  stats.candidate_edges = pairs.size();

  t = Clock::now();
  std::vector<RoadmapGraph::Edge> edges =
      connectPairs(checker, states, d, pairs, s.resolution, progress, stats);
  stats.validation_seconds = secondsSince(t);
  return RoadmapGraph::fromEdges(d, std::move(states), std::move(edges));
}

RoadmapGraph buildOmpl(const ConfigurationChecker& checker, const GroupStateSpace& space,
                       const RoadmapSettings& s, std::size_t n, const Progress& progress,
                       BuildStats& stats) {
  namespace ob = ompl::base;
  namespace og = ompl::geometric;
  quietOmplLogs();
  static std::once_flag seeded;
  std::call_once(seeded, [&] {
    // OMPL refuses 0 and only honours the seed before its first random number.
    ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(s.seed % 4294967291ULL) + 1);
  });
  const std::size_t d = space.dimension();
  const auto t = Clock::now();
  const ob::SpaceInformationPtr si = makeOmplSpaceInformation(space, checker, s.resolution);
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  pdef->setOptimizationObjective(std::make_shared<ob::PathLengthOptimizationObjective>(si));
  og::PRMstar planner(si);
  planner.setProblemDefinition(pdef);
  planner.setup();
  {
    const Phase phase(progress, "PRMstar", n);
    std::size_t reported = 0;
    const ob::PlannerTerminationCondition done([&] {
      const std::size_t m = planner.milestoneCount();
      phase.advance(m - reported);
      reported = m;
      return m >= n;
    });
    planner.growRoadmap(done);
  }
  stats.sampling_seconds = secondsSince(t);

  const og::PRM::Graph& g = planner.getRoadmap();
  const std::size_t m = boost::num_vertices(g);
  std::vector<double> states(m * d);
  for (std::size_t v = 0; v < m; ++v) {
    const ob::State* state = boost::get(og::PRM::vertex_state_t(), g, v);
    const auto values = omplValues(state, d);
    std::copy(values.begin(), values.end(), states.begin() + static_cast<std::ptrdiff_t>(v * d));
  }
  std::vector<RoadmapGraph::Edge> edges;
  edges.reserve(boost::num_edges(g));
  for (const auto e : boost::make_iterator_range(boost::edges(g))) {
    const auto a = static_cast<std::uint32_t>(boost::source(e, g));
    const auto b = static_cast<std::uint32_t>(boost::target(e, g));
    edges.push_back({a, b,
                     euclideanDistance({states.data() + std::size_t{a} * d, d},
                                       {states.data() + std::size_t{b} * d, d})});
  }
  stats.candidate_edges = 0;
  for (std::size_t v = 0; v < m; ++v)
    stats.candidate_edges += std::min<std::size_t>(v, KStarRule{d}.k(v + 1));
  stats.states_checked =
      static_cast<const OmplMotionValidator&>(*si->getMotionValidator()).statesChecked();
  stats.samples_drawn = m;
  return RoadmapGraph::fromEdges(d, std::move(states), std::move(edges));
}

}  // namespace

BuildResult buildRoadmap(const ConfigurationChecker& checker, const RoadmapSettings& settings,
                         const ContentHash& scene_hash, const Progress& progress) {
  const GroupStateSpace space = GroupStateSpace::fromGroup(checker.robot(), checker.group());
  const std::size_t n = settings.vertices ? settings.vertices : defaultVertexCount(space.group);
  require(checkVertexCount(static_cast<double>(n), settings.allow_large), "vertices",
          "set RoadmapSettings::allow_large to build it anyway");
  if (!(settings.resolution > 0.0) || !std::isfinite(settings.resolution))
    throw InputError("resolution: must be a positive number, found " +
                     std::to_string(settings.resolution));

  BuildResult result;
  result.info.group = space.group;
  result.info.joints = space.names;
  result.info.lower = space.lower;
  result.info.upper = space.upper;
  result.info.scene_hash = scene_hash;
  result.info.builder = settings.builder;
  result.info.seed = settings.seed;
  result.info.requested_vertices = n;
  result.info.resolution = settings.resolution;

  const std::size_t threads = settings.builder == BuilderKind::Ompl ? 1
                              : settings.threads
                                  ? settings.threads
                                  : static_cast<std::size_t>(tbb::info::default_concurrency());
  result.stats.threads = threads;
  const auto start = Clock::now();
  tbb::task_arena arena(static_cast<int>(threads));
  arena.execute([&] {
    result.graph = settings.builder == BuilderKind::Ompl
                       ? buildOmpl(checker, space, settings, n, progress, result.stats)
                       : buildParallel(checker, space, settings, n, progress, result.stats);
  });
  result.stats.seconds = secondsSince(start);
  return result;
}

}  // namespace privmap::roadmap
