#pragma once
// The roadmap as flat arrays (VAMP's planning/roadmap.hh layout): vertex states in one
// row-major buffer, undirected adjacency in CSR form with each edge's length on both of its
// arcs. Immutable once built; cheap to search, to label in parallel and to write to a file.
//
// Edges are numbered canonically: edge e joins source(e) < target(e), sorted by (source,
// target). Arc i of vertex v (neighbors(v)[i]) belongs to edge neighborEdges(v)[i]; later
// stages keep one label per edge and find it from either direction.

#include <cstddef>
#include <cstdint>
#include <span>
#include <stdexcept>
#include <vector>

namespace privmap::roadmap {

class RoadmapGraph {
 public:
  struct Edge {
    std::uint32_t a = 0, b = 0;
    double length = 0.0;
  };

  RoadmapGraph() = default;

  /// From a list of undirected edges (any order, either orientation). Throws
  /// std::invalid_argument on a self-loop, a repeated edge or an index out of range.
  static RoadmapGraph fromEdges(std::size_t dimension, std::vector<double> states,
                                std::vector<Edge> edges);

  /// From CSR arrays (as stored in a file). Checks every invariant in O(arcs) and throws
  /// std::invalid_argument saying which one fails: offsets monotone and ending at the arc
  /// count, targets in range, sorted and free of self-loops, every arc matched by its reverse
  /// with the same length, lengths finite and non-negative.
  static RoadmapGraph fromCsr(std::size_t dimension, std::vector<double> states,
                              std::vector<std::uint64_t> offsets,
                              std::vector<std::uint32_t> targets, std::vector<double> lengths);

  std::size_t dimension() const noexcept { return dimension_; }
  std::size_t vertexCount() const noexcept { return offsets_.empty() ? 0 : offsets_.size() - 1; }
  std::size_t edgeCount() const noexcept { return edge_source_.size(); }
  std::size_t arcCount() const noexcept { return targets_.size(); }

  std::span<const double> state(std::size_t v) const noexcept {
    return {states_.data() + v * dimension_, dimension_};
  }
  std::size_t degree(std::size_t v) const noexcept { return offsets_[v + 1] - offsets_[v]; }
  std::span<const std::uint32_t> neighbors(std::size_t v) const noexcept {
    return {targets_.data() + offsets_[v], degree(v)};
  }
  std::span<const double> neighborLengths(std::size_t v) const noexcept {
    return {lengths_.data() + offsets_[v], degree(v)};
  }
  std::span<const std::uint32_t> neighborEdges(std::size_t v) const noexcept {
    return {arc_edge_.data() + offsets_[v], degree(v)};
  }

  std::uint32_t source(std::size_t e) const noexcept { return edge_source_[e]; }
  std::uint32_t target(std::size_t e) const noexcept { return targets_[edge_arc_[e]]; }
  double length(std::size_t e) const noexcept { return lengths_[edge_arc_[e]]; }

  // The raw arrays (for files and bulk loops).
  std::span<const double> states() const noexcept { return states_; }
  std::span<const std::uint64_t> offsets() const noexcept { return offsets_; }
  std::span<const std::uint32_t> targets() const noexcept { return targets_; }
  std::span<const double> lengths() const noexcept { return lengths_; }

  friend bool operator==(const RoadmapGraph& x, const RoadmapGraph& y) noexcept {
    return x.dimension_ == y.dimension_ && x.states_ == y.states_ && x.offsets_ == y.offsets_ &&
           x.targets_ == y.targets_ && x.lengths_ == y.lengths_;
  }

 private:
  void indexEdges();

  std::size_t dimension_ = 0;
  std::vector<double> states_;
  std::vector<std::uint64_t> offsets_;
  std::vector<std::uint32_t> targets_;
  std::vector<double> lengths_;
  // Derived on construction, not stored in files.
  std::vector<std::uint32_t> arc_edge_;
  std::vector<std::uint32_t> edge_source_;
  std::vector<std::uint64_t> edge_arc_;  ///< the arc source → target of each edge
};

/// Connected components: a label per vertex (components numbered by their smallest vertex, in
/// vertex order), the number of components and the size of the largest.
struct Components {
  std::vector<std::uint32_t> label;
  std::size_t count = 0;
  std::size_t largest = 0;
};
Components connectedComponents(const RoadmapGraph& graph);

}  // namespace privmap::roadmap
