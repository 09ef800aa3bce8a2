#pragma once
// The queries of a weight sweep (docs/architecture.md): start/goal pairs drawn once by seed and
// answered for every weight, so comparisons between weights are paired.
//
// Each end is a random valid configuration joined to the roadmap by the PRM* neighbour rule
// (roadmap::connectToRoadmap); every connection is labelled once, by the labeller that made the
// roadmap's labels, and its label is reused for every weight. With `query_vertices` the ends
// are roadmap vertices instead (no connection edges), for checks against other graph tools.

#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "privmap/labels/edge_labeller.hpp"
#include "privmap/labels/label_focus.hpp"
#include "privmap/roadmap/roadmap_graph.hpp"

namespace privmap::batch {

/// A labelled connection from a query end to a roadmap vertex.
struct QueryConnection {
  std::uint32_t vertex = 0;
  MotionMeasures measures;               ///< length, violation, exposure
  std::vector<RegionSeen> regions_seen;  ///< segment counts per region seen
  std::uint32_t segments = 0;
  MotionTally tally;                     ///< the counts behind `measures`
  std::vector<std::uint32_t> sightings;  ///< its sighting words (edge_labels.hpp)
};

struct QueryEnd {
  std::vector<double> q;                     ///< the configuration
  std::vector<QueryConnection> connections;  ///< nearest first; empty: not attached
  bool in_view = false;  ///< a camera at q itself sees a region: no path avoids violating
  std::vector<std::uint32_t> view_pairs;  ///< the (region, camera) pairs seen at q, ascending
};

struct SweepQuery {
  QueryEnd start, goal;
};

struct QueryOptions {
  std::size_t count = 100;
  std::uint64_t seed = 1;
  bool vertices = false;    ///< ends are roadmap vertices (each with one zero-length connection)
  std::size_t threads = 0;  ///< 0: all cores
  /// Vertices no query may connect to (invalid among a crowd); empty: none.
  std::span<const std::uint8_t> blocked_vertices;
  /// Only queries [first, first + only) of the `count` drawn are connected and returned (only
  /// = 0: to the last): a range of the queries, each the same as among all `count`.
  std::size_t first = 0, only = 0;
};

/// Draws and connects the queries. `resolution` is the roadmap's motion-check resolution.
/// Throws InputError when not enough valid configurations can be drawn (or the roadmap has
/// fewer than 2 vertices with `vertices`).
std::vector<SweepQuery> makeQueries(const roadmap::RoadmapGraph& graph,
                                    const EdgeLabeller& labeller, double resolution,
                                    const QueryOptions& options);

/// Queries with given ends (each assumed a valid configuration of the labeller's group),
/// connected and labelled exactly as makeQueries connects the ends it draws: what an audit of
/// a trajectory compares it with. `blocked_vertices` and `threads` of `options` apply.
std::vector<SweepQuery> connectQueries(
    const roadmap::RoadmapGraph& graph, const EdgeLabeller& labeller, double resolution,
    std::span<const std::pair<std::vector<double>, std::vector<double>>> ends,
    const QueryOptions& options = {});

/// The same queries (configurations and connections) labelled by another labeller of the same
/// roadmap and group: what makeQueries with that labeller and the same options would give,
/// without drawing and motion-checking the connections again.
std::vector<SweepQuery> relabelQueries(const std::vector<SweepQuery>& queries,
                                       const roadmap::RoadmapGraph& graph,
                                       const EdgeLabeller& labeller, const QueryOptions& options);

/// The queries seen through a focus (label_focus.hpp) of labels with `cameras` cameras and
/// `region_count` regions: every connection's label and every end's in-view flag as the
/// focused roadmap labels count them. `bundle_rays`: N of the exposure integral.
std::vector<SweepQuery> focusQueries(const std::vector<SweepQuery>& queries, std::uint32_t cameras,
                                     std::size_t region_count, const LabelFocus& focus,
                                     std::uint64_t bundle_rays);

}  // namespace privmap::batch
