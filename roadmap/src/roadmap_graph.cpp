#include "privmap/roadmap/roadmap_graph.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace privmap::roadmap {

namespace {

[[noreturn]] void invalid(const std::string& what) { throw std::invalid_argument(what); }

}  // namespace

RoadmapGraph RoadmapGraph::fromEdges(std::size_t dimension, std::vector<double> states,
                                     std::vector<Edge> edges) {
  if (dimension == 0 || states.size() % dimension != 0)
    invalid("states: " + std::to_string(states.size()) + " values are not a whole number of " +
            std::to_string(dimension) + "-D states");
  const std::size_t n = states.size() / dimension;
  if (n > std::numeric_limits<std::uint32_t>::max())
    invalid("vertices: too many for 32-bit indices");
  for (Edge& e : edges) {
    if (e.a >= n || e.b >= n) invalid("edges: vertex index out of range");
    if (e.a == e.b) invalid("edges: self-loop at vertex " + std::to_string(e.a));
    if (e.a > e.b) std::swap(e.a, e.b);
  }
  std::sort(edges.begin(), edges.end(),
            [](const Edge& x, const Edge& y) { return x.a != y.a ? x.a < y.a : x.b < y.b; });
  for (std::size_t i = 1; i < edges.size(); ++i)
    if (edges[i].a == edges[i - 1].a && edges[i].b == edges[i - 1].b)
      invalid("edges: repeated edge " + std::to_string(edges[i].a) + "-" +
              std::to_string(edges[i].b));

  RoadmapGraph g;
  g.dimension_ = dimension;
  g.states_ = std::move(states);
  g.offsets_.assign(n + 1, 0);
  for (const Edge& e : edges) {
    ++g.offsets_[e.a + 1];
    ++g.offsets_[e.b + 1];
  }
  for (std::size_t v = 0; v < n; ++v) g.offsets_[v + 1] += g.offsets_[v];
  g.targets_.resize(2 * edges.size());
  g.lengths_.resize(2 * edges.size());
  // Edges sorted by (a, b) fill every vertex's list in ascending target order: a vertex v first
  // receives its lower neighbours (from edges (u, v), u < v, which sort before edges (v, ·)),
  // then its higher ones.
  std::vector<std::uint64_t> cursor(g.offsets_.begin(), g.offsets_.end() - 1);
  for (const Edge& e : edges) {
    g.targets_[cursor[e.a]] = e.b;
    g.lengths_[cursor[e.a]++] = e.length;
    g.targets_[cursor[e.b]] = e.a;
    g.lengths_[cursor[e.b]++] = e.length;
  }
  g.indexEdges();
  return g;
}

RoadmapGraph RoadmapGraph::fromCsr(std::size_t dimension, std::vector<double> states,
                                   std::vector<std::uint64_t> offsets,
                                   std::vector<std::uint32_t> targets,
                                   std::vector<double> lengths) {
  if (dimension == 0) invalid("dimension: must be at least 1");
  if (offsets.empty()) invalid("offsets: empty (needs vertex count + 1 entries)");
  const std::size_t n = offsets.size() - 1;
  if (states.size() != n * dimension) invalid("states: size does not match the vertex count");
  if (offsets[0] != 0) invalid("offsets: the first offset must be 0");
  for (std::size_t v = 0; v < n; ++v)
    if (offsets[v + 1] < offsets[v]) invalid("offsets: decrease at vertex " + std::to_string(v));
  if (offsets[n] != targets.size()) invalid("offsets: the last offset is not the arc count");
  if (lengths.size() != targets.size()) invalid("lengths: not one per arc");
  for (std::size_t v = 0; v < n; ++v) {
    for (std::uint64_t i = offsets[v]; i < offsets[v + 1]; ++i) {
      if (targets[i] >= n)
        invalid("targets: vertex index out of range at vertex " + std::to_string(v));
      if (targets[i] == v) invalid("targets: self-loop at vertex " + std::to_string(v));
      if (i > offsets[v] && targets[i] <= targets[i - 1])
        invalid("targets: not strictly ascending at vertex " + std::to_string(v));
      if (!std::isfinite(lengths[i]) || lengths[i] < 0.0)
        invalid("lengths: not a finite non-negative length at vertex " + std::to_string(v));
    }
  }
  RoadmapGraph g;
  g.dimension_ = dimension;
  g.states_ = std::move(states);
  g.offsets_ = std::move(offsets);
  g.targets_ = std::move(targets);
  g.lengths_ = std::move(lengths);
  g.indexEdges();
  return g;
}

void RoadmapGraph::indexEdges() {
  const std::size_t n = vertexCount();
  if (targets_.size() % 2 != 0) invalid("targets: an odd arc count cannot be symmetric");
  arc_edge_.assign(targets_.size(), 0);
  edge_source_.clear();
  edge_arc_.clear();
  edge_source_.reserve(targets_.size() / 2);
  edge_arc_.reserve(targets_.size() / 2);
  // Visiting vertices in ascending order, the reverse arcs (v, u) of edges (u, v) are met in
  // ascending u, which is exactly the order of v's lower neighbours: one cursor per vertex
  // pairs every arc with its reverse in O(arcs).
  std::vector<std::uint64_t> cursor(offsets_.begin(), offsets_.end() - 1);
  for (std::size_t u = 0; u < n; ++u) {
    for (std::uint64_t i = offsets_[u]; i < offsets_[u + 1]; ++i) {
      const std::uint32_t v = targets_[i];
      if (v < u) continue;
      const std::uint64_t r = cursor[v]++;
      if (r >= offsets_[v + 1] || targets_[r] != u)
        invalid("targets: arc " + std::to_string(u) + "->" + std::to_string(v) +
                " has no reverse arc");
      if (lengths_[r] != lengths_[i])
        invalid("lengths: the two arcs of edge " + std::to_string(u) + "-" + std::to_string(v) +
                " differ");
      const auto e = static_cast<std::uint32_t>(edge_source_.size());
      arc_edge_[i] = arc_edge_[r] = e;
      edge_source_.push_back(static_cast<std::uint32_t>(u));
      edge_arc_.push_back(i);
    }
    // All of u's lower neighbours must have been matched by now.
    const auto first = targets_.begin() + static_cast<std::ptrdiff_t>(offsets_[u]);
    const auto last = targets_.begin() + static_cast<std::ptrdiff_t>(offsets_[u + 1]);
    const auto lower = static_cast<std::uint64_t>(std::lower_bound(first, last, u) - first);
    if (cursor[u] != offsets_[u] + lower)
      invalid("targets: an arc into vertex " + std::to_string(u) + " has no reverse arc");
  }
}

Components connectedComponents(const RoadmapGraph& graph) {
  const std::size_t n = graph.vertexCount();
  constexpr std::uint32_t kUnset = std::numeric_limits<std::uint32_t>::max();
  Components c;
  c.label.assign(n, kUnset);
  std::vector<std::uint32_t> stack;
  for (std::size_t s = 0; s < n; ++s) {
    if (c.label[s] != kUnset) continue;
    const auto id = static_cast<std::uint32_t>(c.count++);
    std::size_t size = 0;
    c.label[s] = id;
    stack.push_back(static_cast<std::uint32_t>(s));
    while (!stack.empty()) {
      const std::uint32_t v = stack.back();
      stack.pop_back();
      ++size;
      for (const std::uint32_t w : graph.neighbors(v))
        if (c.label[w] == kUnset) {
          c.label[w] = id;
          stack.push_back(w);
        }
    }
    c.largest = std::max(c.largest, size);
  }
  return c;
}

}  // namespace privmap::roadmap
