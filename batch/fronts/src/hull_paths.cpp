#include "privmap/fronts/hull_paths.hpp"

#include <nlohmann/json.hpp>
#include <sstream>

#include "privmap/foundation/input_error.hpp"

namespace privmap::batch {

namespace {

using nlohmann::json;

/// Where a line of the file is, for its messages.
struct LineContext {
  const std::string& file;
  std::size_t line;
  [[noreturn]] void fail(const std::string& field, const std::string& what) const {
    throw InputError(file + ":" + std::to_string(line) + ": " + field + ": " + what);
  }
};

/// An unsigned index below `limit`.
std::uint32_t index(const json& j, const std::string& field, std::size_t limit,
                    const LineContext& at) {
  if (!j.is_number_unsigned() || j.get<std::uint64_t>() >= limit)
    at.fail(field, "expected an index below " + std::to_string(limit) + ", found " + j.dump());
  return j.get<std::uint32_t>();
}

std::vector<std::uint32_t> indices(const json& path, const char* key, std::size_t limit,
                                   const std::string& field, const LineContext& at) {
  if (!path.contains(key) || !path[key].is_array()) at.fail(field + "." + key, "expected a list");
  std::vector<std::uint32_t> out;
  for (std::size_t i = 0; i < path[key].size(); ++i)
    out.push_back(
        index(path[key][i], field + "." + key + "[" + std::to_string(i) + "]", limit, at));
  return out;
}

/// One path of the file, checked against the roadmap and the query.
PathRecord readPath(const json& path, const std::string& field, const roadmap::RoadmapGraph& g,
                    const SweepQuery& query, const LineContext& at) {
  if (!path.is_object()) at.fail(field, "expected an object");
  PathRecord r;
  for (const char* key : {"start_link", "goal_link"})
    if (!path.contains(key)) at.fail(field + "." + key, "missing");
  r.start_link =
      index(path["start_link"], field + ".start_link", query.start.connections.size(), at);
  r.goal_link = index(path["goal_link"], field + ".goal_link", query.goal.connections.size(), at);
  r.vertices = indices(path, "vertices", g.vertexCount(), field, at);
  r.edges = indices(path, "edges", g.edgeCount(), field, at);
  if (r.vertices.empty() || r.edges.size() + 1 != r.vertices.size())
    at.fail(field, "expected one vertex more than edges, found " +
                       std::to_string(r.vertices.size()) + " and " +
                       std::to_string(r.edges.size()));
  if (r.vertices.front() != query.start.connections[r.start_link].vertex ||
      r.vertices.back() != query.goal.connections[r.goal_link].vertex)
    at.fail(field, "the path does not begin and end at its links' vertices");
  for (std::size_t k = 0; k < r.edges.size(); ++k) {
    const std::uint32_t e = r.edges[k], a = r.vertices[k], b = r.vertices[k + 1];
    if (!((g.source(e) == a && g.target(e) == b) || (g.source(e) == b && g.target(e) == a)))
      at.fail(field + ".edges[" + std::to_string(k) + "]",
              "edge " + std::to_string(e) + " does not join vertices " + std::to_string(a) +
                  " and " + std::to_string(b));
  }
  return r;
}

}  // namespace

std::string hullPathsJsonl(const TradeOffResult& result) {
  std::string out;
  for (std::size_t q = 0; q < result.queries.size(); ++q) {
    json paths = json::array();
    for (const FrontPoint& p : result.queries[q].hull.vertices)
      paths.push_back({{"start_link", p.path.start_link},
                       {"goal_link", p.path.goal_link},
                       {"vertices", p.path.vertices},
                       {"edges", p.path.edges}});
    out += json{{"query", q}, {"paths", std::move(paths)}}.dump() + '\n';
  }
  return out;
}

std::vector<QueryHull> readHullPaths(const std::string& text, const std::string& file,
                                     const roadmap::RoadmapGraph& graph, const EdgeMeasures& edges,
                                     std::size_t regions, std::span<const SweepQuery> queries) {
  const EdgeObjectives objectives(edges, {});
  std::vector<QueryHull> hulls;
  std::istringstream in(text);
  std::string line;
  for (std::size_t number = 1; hulls.size() < queries.size(); ++number) {
    const LineContext at{file, number};
    if (!std::getline(in, line))
      at.fail("query", "the file ends after " + std::to_string(hulls.size()) + " of " +
                           std::to_string(queries.size()) + " queries");
    const json j = json::parse(line, nullptr, false);
    if (!j.is_object() || !j.contains("query") || !j.contains("paths") || !j["paths"].is_array())
      at.fail("line", "expected {\"query\": …, \"paths\": […]}");
    const std::size_t q = hulls.size();
    if (j["query"] != q)
      at.fail("query", "expected query " + std::to_string(q) + ", found " + j["query"].dump());
    std::vector<FrontPoint> points;
    for (std::size_t k = 0; k < j["paths"].size(); ++k)
      points.push_back(measureFrontPoint(
          readPath(j["paths"][k], "paths[" + std::to_string(k) + "]", graph, queries[q], at), graph,
          edges, objectives, regions, queries[q]));
    QueryHull& hull = hulls.emplace_back();
    setHullVertices(hull, std::move(points));
  }
  return hulls;
}

}  // namespace privmap::batch
