#pragma once
// hull_paths.jsonl: the paths of every query's hull, enough to answer any weight later without
// a search (`privmap sweep --from-front`). One line per query, in query order:
//   {"query": 0, "paths": [{"start_link": 0, "goal_link": 2, "vertices": [..], "edges": [..]}]}
// ("paths" empty for a query with no path), the hull's vertices by V ascending. Everything
// else (lengths, violations, the weight intervals) is measured again from the labels, so the
// hulls read back are those that were written, bit for bit.

#include <span>
#include <string>
#include <vector>

#include "privmap/fronts/query_hull.hpp"
#include "privmap/fronts/trade_offs.hpp"

namespace privmap::batch {

std::string hullPathsJsonl(const TradeOffResult& result);

/// The hulls of `queries` from the file's text, measured on `edges` (labels of `graph`).
/// InputError "<file>:<line>: <field>: …" for a malformed line, a query missing or out of
/// order, a link, vertex or edge out of range, or edges that do not join the vertices.
std::vector<QueryHull> readHullPaths(const std::string& text, const std::string& file,
                                     const roadmap::RoadmapGraph& graph, const EdgeMeasures& edges,
                                     std::size_t regions, std::span<const SweepQuery> queries);

}  // namespace privmap::batch
