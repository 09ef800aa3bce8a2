#pragma once
// The weight sweep itself: for each privacy weight, edge costs from the cached labels only
// (paper eq. 1 and 2) and a search per query; no ray is traced per weight. The search is
// bidirectional, steered by the straight-line bound L/|w| (roadmap/bidirectional_search.hpp):
// the costs Dijkstra's search finds, bit for bit, and its paths but between exact ties.
//
// Work is parallel over (query, weight) pairs with TBB, one search workspace per thread; each
// pair's answer depends only on its inputs, so results are the same for any thread count.

#include <cstdint>
#include <span>
#include <vector>

#include "privmap/labels/edge_labels.hpp"
#include "privmap/roadmap/graph_search.hpp"
#include "privmap/roadmap/roadmap_graph.hpp"
#include "privmap/sweep/sweep_queries.hpp"

namespace privmap::batch {

/// The roadmap's labels as per-edge lengths, from the label file's counts.
/// In a targeted sweep (sweep_focus.hpp) `violation` is the targets' seen length, `others`
/// the length that sees someone else but no target, and costs are targetedCost with
/// `others_weight`.
struct EdgeMeasures {
  std::vector<double> length, violation, exposure;
  std::vector<double> others;  ///< empty unless targeted with |others_weight| != 1
  double others_weight = 1.0;
  const EdgeLabels* labels = nullptr;  ///< for the per-region seen lengths

  EdgeMeasures(const roadmap::RoadmapGraph& graph, const EdgeLabels& labels,
               std::uint64_t bundle_rays);

  /// An edge's cost at weight w.
  double cost(double w, std::size_t e) const noexcept;
  /// Every edge's cost at weight w into `out`.
  void costs(double w, std::span<double> out) const noexcept;
  /// A query connection's cost at weight w, as an edge's.
  double cost(double w, const MotionMeasures& connection) const noexcept;
};

/// One query answered at one weight.
struct PathRecord {
  bool solved = false;
  double cost = 0.0;                            ///< the minimised cost (the weight's objective)
  double length = 0.0;                          ///< ΣL
  double violation = 0.0;                       ///< ΣV (targeted: of the targets)
  double others = 0.0;                          ///< targeted: Σ length seeing only others
  double exposure = 0.0;                        ///< Σ exposure integral (rays model)
  std::vector<double> seen;                     ///< seen length per region (all regions)
  std::vector<std::uint32_t> vertices;          ///< roadmap vertices along the path
  std::vector<std::uint32_t> edges;             ///< roadmap edges along the path
  std::uint32_t start_link = 0, goal_link = 0;  ///< the query connections the path uses
  double search_seconds = 0.0;                  ///< wall time of this search (not deterministic)
  std::size_t settled = 0;                      ///< vertices the search settled

  double violationFraction() const noexcept { return length > 0.0 ? violation / length : 0.0; }
};

struct SweepResult {
  std::vector<double> weights;
  std::size_t queries = 0;
  std::vector<PathRecord> records;         ///< query-major: records[q · weights + w]
  std::vector<PathRecord> agnostic;        ///< per query, w = 1: the reference of the paired ratio
  std::vector<std::uint8_t> ends_in_view;  ///< per query: how many of its ends are in view
  double seconds = 0.0;

  const PathRecord& at(std::size_t query, std::size_t weight) const noexcept {
    return records[query * weights.size() + weight];
  }
  /// length / the agnostic length of the same query; NaN when either is unsolved.
  double lengthRatio(std::size_t query, std::size_t weight) const noexcept;
};

/// Fills the metrics of a path whose links and edges are set (`r.start_link`, `r.goal_link`,
/// `r.edges`): length, violation, exposure and seen length per region, each summed in path
/// order (start connection, roadmap edges, goal connection), as the sweep reports them.
void measureRecord(PathRecord& r, const roadmap::RoadmapGraph& graph, const EdgeMeasures& edges,
                   std::size_t regions, const SweepQuery& query);

/// The cost of a path at a privacy weight, summed as the search sums it (start connection,
/// edges, goal connection, each costed by privacyCost): bit-identical to the cost runSweep
/// reports when it finds this path.
double weightedPathCost(double weight, const PathRecord& path, const EdgeMeasures& edges,
                        const SweepQuery& query);

/// The search links of a query's two ends at a weight: one per connection, costed as the
/// sweep costs edges (`start` and `goal` are overwritten).
void queryLinks(const SweepQuery& query, double weight, const EdgeMeasures& edges,
                std::vector<roadmap::SearchLink>& start, std::vector<roadmap::SearchLink>& goal);

/// Answers every query at every weight (weights must be valid: |w| >= 1). regions: the number
/// of privacy regions. threads = 0: all cores. `blocked` (empty: none) marks edges no path may
/// use (a crowd standing on them).
SweepResult runSweep(const roadmap::RoadmapGraph& graph, const EdgeMeasures& edges,
                     std::size_t regions, std::span<const SweepQuery> queries,
                     std::span<const double> weights, std::size_t threads,
                     std::span<const std::uint8_t> blocked = {});

/// The violating length and exposure of a path found by runSweep, measured with other labels
/// of the same roadmap (`edges`) and of the same query (`query`: its connections labelled with
/// those labels): the same path, seen through another camera model.
struct PathMeasure {
  double length = 0.0, violation = 0.0, exposure = 0.0;
};
PathMeasure measurePath(const PathRecord& path, const EdgeMeasures& edges, const SweepQuery& query);

}  // namespace privmap::batch
