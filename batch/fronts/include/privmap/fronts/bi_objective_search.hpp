#pragma once
// Every non-dominated (V, U) path of a query, supported or not, by BOA* (Hernández, Yeoh,
// Baier, Zhang, Salvetti, Felner, Koenig: "Simple and efficient bi-objective search
// algorithms via fast dominance checks", Artificial Intelligence 2023).
//
// Labels (a vertex, the costs g = (V, U) of one path to it) leave the open list in
// lexicographic order of f = g + h, with h = (h_V, h_U) the exact per-objective bounds to the
// goal (goal_bounds.hpp), so each vertex sees its labels' V grow: a label is dominated exactly
// when its U is no less than the least U expanded at its vertex so far (g2_min), and a path
// that cannot beat the last solution's U is cut (f_U ≥ g2_min(goal)). Every check is O(1).
// The query's goal is a virtual vertex behind the goal connections, its start a set of
// labels, one per start connection.
//
// One path per non-dominated cost vector: of labels with equal (V, U) at a vertex the first
// popped stays; ties in f are broken by label creation order, so the result is deterministic.
//
// Points known to be on the front beforehand (the hull's vertices) start the search: a label
// whose bound f is weakly dominated by one of them is cut when it is made, rather than when
// BOA* would reach that point itself, so the open list stays smaller; they are not returned.

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "privmap/fronts/goal_bounds.hpp"
#include "privmap/fronts/label_queue.hpp"

namespace privmap::batch {

class BiObjectiveSearch {
 public:
  explicit BiObjectiveSearch(const roadmap::RoadmapGraph& graph);

  struct Stats {
    std::size_t generated = 0;  ///< labels pushed
    std::size_t expanded = 0;   ///< labels expanded (not dominated when popped)
  };

  /// The front's paths (links, vertices and edges set; V ascending, U descending) but those
  /// weakly dominated by a point of `known` (V ascending, U descending; may be empty); empty
  /// when no path joins the query. `bounds` are the query's (computeGoalBounds).
  std::vector<PathRecord> search(const EdgeObjectives& objectives, const SweepQuery& query,
                                 const GoalBounds& bounds, std::span<const FrontPoint> known,
                                 Stats& stats);

 private:
  static constexpr std::uint32_t kNone = 0xffffffffu;

  struct Label {
    double v, u;           ///< g: the path's violation and unseen length so far
    std::uint32_t vertex;  ///< roadmap vertex, or the virtual goal (vertex count)
    std::uint32_t parent;  ///< label it extends, kNone for a start label
    std::uint32_t via;     ///< edge id; the start link for a start label; the goal link at the goal
  };
  void begin(const SweepQuery& query, std::span<const FrontPoint> known);
  void push(const Label& label, double fv, double fu, Stats& stats);
  bool dominated(std::uint32_t vertex, double u, double fu) const noexcept;
  bool cutByKnown(double fv, double fu) const noexcept;
  void expand(std::uint32_t id, const EdgeObjectives& objectives, const SweepQuery& query,
              const GoalBounds& bounds, Stats& stats);
  PathRecord trace(std::uint32_t label) const;

  const roadmap::RoadmapGraph* graph_;
  std::vector<Label> labels_;
  LabelQueue open_;
  std::vector<double> min_unseen_;         ///< g2_min per vertex, the virtual goal last
  std::vector<std::uint32_t> goal_first_;  ///< a vertex's first entry in goal_order_ (stamped)
  std::vector<std::uint32_t> goal_stamp_;
  std::vector<std::uint32_t> goal_order_;  ///< goal links sorted by (vertex, index)
  std::vector<double> known_v_, known_u_;  ///< the known front points, V ascending
  std::uint32_t generation_ = 0;
};

}  // namespace privmap::batch
