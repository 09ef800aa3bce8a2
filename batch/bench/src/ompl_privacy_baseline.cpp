#include "privmap/bench/ompl_privacy_baseline.hpp"

#include <ompl/base/PlannerData.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/util/Exception.h>

#include <algorithm>
#include <chrono>
#include <limits>
#include <stdexcept>
#include <string>

#include "privmap/kernels/embree_device.hpp"
#include "privmap/labels/privacy_cost.hpp"
#include "privmap/roadmap/ompl_adapters.hpp"
#include "privmap/roadmap/state_space.hpp"

namespace privmap::batch {

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

/// OMPL states holding the roadmap's vertices, freed with it.
class RoadmapStates {
 public:
  RoadmapStates(const ob::SpaceInformationPtr& si, const roadmap::RoadmapGraph& graph) : si_(si) {
    states_.reserve(graph.vertexCount());
    for (std::size_t v = 0; v < graph.vertexCount(); ++v) {
      ob::State* state = si_->allocState();
      const auto q = graph.state(v);
      std::copy(q.begin(), q.end(), state->as<ob::RealVectorStateSpace::StateType>()->values);
      states_.push_back(state);
    }
  }
  ~RoadmapStates() {
    for (ob::State* s : states_) si_->freeState(s);
  }
  RoadmapStates(const RoadmapStates&) = delete;
  RoadmapStates& operator=(const RoadmapStates&) = delete;

  const ob::State* operator[](std::size_t v) const noexcept { return states_[v]; }

 private:
  ob::SpaceInformationPtr si_;
  std::vector<ob::State*> states_;
};

/// Finds the roadmap vertex at a state (OMPL's paths and PRM hold copies of the states, with
/// the same values): roadmap vertex ids sorted by their values, looked up by binary search.
class VertexIndex {
 public:
  explicit VertexIndex(const roadmap::RoadmapGraph& graph) : graph_(graph) {
    order_.resize(graph.vertexCount());
    for (std::uint32_t v = 0; v < order_.size(); ++v) order_[v] = v;
    std::sort(order_.begin(), order_.end(), [&](std::uint32_t x, std::uint32_t y) {
      return less(graph.state(x), graph.state(y));
    });
    for (std::size_t i = 1; i < order_.size(); ++i)
      if (!less(graph.state(order_[i - 1]), graph.state(order_[i])))
        throw std::invalid_argument("runOmplPrivacyBaseline: roadmap vertices " +
                                    std::to_string(order_[i - 1]) + " and " +
                                    std::to_string(order_[i]) + " are at the same state");
  }

  std::uint32_t find(std::span<const double> q) const {
    const auto it = std::lower_bound(
        order_.begin(), order_.end(), q,
        [&](std::uint32_t v, std::span<const double> x) { return less(graph_.state(v), x); });
    if (it == order_.end() || less(q, graph_.state(*it)))
      throw std::logic_error("runOmplPrivacyBaseline: OMPL returned a state not in the roadmap");
    return *it;
  }

 private:
  static bool less(std::span<const double> x, std::span<const double> y) {
    return std::lexicographical_compare(x.begin(), x.end(), y.begin(), y.end());
  }

  const roadmap::RoadmapGraph& graph_;
  std::vector<std::uint32_t> order_;
};

/// OMPL's PRM on a roadmap loaded from PlannerData, asked for the cheapest path between two of
/// its milestones with the search PRM::solve() uses (see the header for why not solve()).
class FixedRoadmapPrm : public og::PRM {
 public:
  explicit FixedRoadmapPrm(const ob::PlannerData& data) : og::PRM(data) {}

  /// PRM's vertex of every roadmap vertex.
  std::vector<Vertex> roadmapVertices(const VertexIndex& index, std::size_t vertices,
                                      std::size_t dimension) const {
    constexpr Vertex kNone = std::numeric_limits<Vertex>::max();
    std::vector<Vertex> out(vertices, kNone);
    for (const Vertex v : boost::make_iterator_range(boost::vertices(g_)))
      out[index.find(roadmap::omplValues(stateProperty_[v], dimension))] = v;
    if (std::find(out.begin(), out.end(), kNone) != out.end())
      throw std::logic_error("runOmplPrivacyBaseline: PRM lost a roadmap vertex");
    return out;
  }

  /// The min-cost path start → goal under the objective set by setup(); null if none.
  ob::PathPtr cheapestPath(Vertex start, Vertex goal) {
    try {
      return constructSolution(start, goal);
    } catch (const ompl::Exception&) {  // "Could not find solution path": goal unreachable
      return nullptr;
    }
  }
};

// Weights valid, dimensions agreeing and query vertices in range, checked in that order.
void requireValidInputs(const roadmap::RoadmapGraph& graph,
                        const roadmap::ConfigurationChecker& checker, const EdgeLabeller& labeller,
                        std::span<const double> weights,
                        std::span<const OmplBaselineQuery> queries) {
  for (const double w : weights) batch::requireValidPrivacyWeight(w, "weights");
  const std::size_t d = checker.group().dimension();
  if (graph.dimension() != d || labeller.checker().group().dimension() != d)
    throw std::invalid_argument("runOmplPrivacyBaseline: the roadmap is " +
                                std::to_string(graph.dimension()) + "-D, group " +
                                checker.group().name + " is " + std::to_string(d) + "-D");
  for (const OmplBaselineQuery& q : queries)
    if (q.start >= graph.vertexCount() || q.goal >= graph.vertexCount())
      throw std::invalid_argument("runOmplPrivacyBaseline: query vertex out of range (" +
                                  std::to_string(std::max(q.start, q.goal)) + " of " +
                                  std::to_string(graph.vertexCount()) + " vertices)");
}

// What every weight shares: OMPL's view of the space, the roadmap's states and their index,
// and the roadmap as PlannerData (built once; only its edge weights change per weight).
struct BaselineRoadmap {
  const roadmap::RoadmapGraph& graph;
  ob::SpaceInformationPtr si;
  RoadmapStates states;
  VertexIndex index;
  ob::PlannerData data;
  std::size_t d;

  BaselineRoadmap(const roadmap::RoadmapGraph& g, const roadmap::ConfigurationChecker& checker,
                  double resolution)
      : graph(g),
        si(roadmap::makeOmplSpaceInformation(
            roadmap::GroupStateSpace::fromGroup(checker.robot(), checker.group()), checker,
            resolution)),
        states(si, g),
        index(g),
        data(si),
        d(checker.group().dimension()) {
    for (std::size_t v = 0; v < g.vertexCount(); ++v)
      data.addVertex(ob::PlannerDataVertex(states[v]));
    for (std::size_t e = 0; e < g.edgeCount(); ++e) data.addEdge(g.source(e), g.target(e));
  }
};

// PRM set up on the weighted PlannerData with the objective; throws if it lost anything.
void setUpPlanner(FixedRoadmapPrm& planner, const BaselineRoadmap& m,
                  const std::shared_ptr<PrivacyObjective>& objective) {
  auto pdef = std::make_shared<ob::ProblemDefinition>(m.si);
  pdef->setOptimizationObjective(objective);
  planner.setProblemDefinition(pdef);
  planner.setup();
  const auto& graph = m.graph;
  if (planner.milestoneCount() != graph.vertexCount() || planner.edgeCount() != graph.edgeCount())
    throw std::logic_error(
        "runOmplPrivacyBaseline: PRM loaded " + std::to_string(planner.milestoneCount()) +
        " milestones and " + std::to_string(planner.edgeCount()) + " edges from the roadmap's " +
        std::to_string(graph.vertexCount()) + " and " + std::to_string(graph.edgeCount()));
}

// The sum of PlannerData's edge weights along a path of roadmap vertices.
double pathCost(const ob::PlannerData& data, const std::vector<std::uint32_t>& vertices) {
  double cost = 0.0;
  for (std::size_t k = 1; k < vertices.size(); ++k) {
    ob::Cost c;
    if (!data.getEdgeWeight(std::min(vertices[k - 1], vertices[k]),
                            std::max(vertices[k - 1], vertices[k]), &c))
      throw std::logic_error("runOmplPrivacyBaseline: OMPL's path leaves the roadmap");
    cost += c.value();
  }
  return cost;
}

// Query i's cheapest path into r (found, path as roadmap vertices, cost).
void solveQuery(FixedRoadmapPrm& planner, const BaselineRoadmap& m,
                const std::vector<og::PRM::Vertex>& prm_vertex, const OmplBaselineQuery& q,
                std::size_t i, OmplBaselineWeight& r) {
  if (q.start == q.goal) {
    r.found[i] = true;
    r.paths[i] = {q.start};
    return;
  }
  const ob::PathPtr path = planner.cheapestPath(prm_vertex[q.start], prm_vertex[q.goal]);
  if (!path) return;
  std::vector<std::uint32_t>& vertices = r.paths[i];
  const auto& geometric = static_cast<const og::PathGeometric&>(*path);
  for (std::size_t k = 0; k < geometric.getStateCount(); ++k)
    vertices.push_back(m.index.find(roadmap::omplValues(geometric.getState(k), m.d)));
  const double cost = pathCost(m.data, vertices);
  r.found[i] = true;
  r.cost[i] = cost;
}

// One weight: the edge weights, PRM loaded from them, then every query; each step timed.
OmplBaselineWeight baselineWeight(BaselineRoadmap& m, const EdgeLabeller& labeller, double w,
                                  std::span<const OmplBaselineQuery> queries) {
  OmplBaselineWeight r;
  r.weight = w;
  const auto objective = std::make_shared<PrivacyObjective>(m.si, labeller, w);

  auto t = Clock::now();
  m.data.computeEdgeWeights(*objective);
  r.weighting_seconds = secondsSince(t);
  if (const auto* occluders = labeller.kernel().occluders()) occluders->device().throwIfError();

  t = Clock::now();
  FixedRoadmapPrm planner(m.data);
  setUpPlanner(planner, m, objective);
  const auto prm_vertex = planner.roadmapVertices(m.index, m.graph.vertexCount(), m.d);
  r.loading_seconds = secondsSince(t);

  t = Clock::now();
  r.found.assign(queries.size(), false);
  r.cost.assign(queries.size(), 0.0);
  r.paths.resize(queries.size());
  for (std::size_t i = 0; i < queries.size(); ++i)
    solveQuery(planner, m, prm_vertex, queries[i], i, r);
  r.search_seconds = secondsSince(t);
  r.motion_cost_calls = objective->motionCostCalls();
  return r;
}

}  // namespace

std::vector<OmplBaselineWeight> runOmplPrivacyBaseline(const roadmap::RoadmapGraph& graph,
                                                       const roadmap::ConfigurationChecker& checker,
                                                       const EdgeLabeller& labeller,
                                                       std::span<const double> weights,
                                                       std::span<const OmplBaselineQuery> queries) {
  roadmap::quietOmplLogs();
  requireValidInputs(graph, checker, labeller, weights, queries);
  BaselineRoadmap m(graph, checker, labeller.resolution());
  std::vector<OmplBaselineWeight> results;
  results.reserve(weights.size());
  for (const double w : weights) results.push_back(baselineWeight(m, labeller, w, queries));
  return results;
}

}  // namespace privmap::batch
