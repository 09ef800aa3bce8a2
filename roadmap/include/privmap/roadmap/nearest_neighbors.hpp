#pragma once
// Exact k-nearest-neighbour queries over a fixed set of states (a nanoflann k-d tree).
//
// The tree is built once, serially, so its answers are the same for every thread count;
// queries are const and may run concurrently. Results are sorted by (distance, index), which
// makes ties canonical.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

namespace privmap::roadmap {

struct Neighbor {
  std::uint32_t index = 0;
  double distance = 0.0;  ///< Euclidean
};

class NearestNeighbors {
 public:
  /// `states` holds count × dimension values, row-major; it must outlive this object.
  NearestNeighbors(std::span<const double> states, std::size_t dimension);
  ~NearestNeighbors();
  NearestNeighbors(NearestNeighbors&&) noexcept;
  NearestNeighbors& operator=(NearestNeighbors&&) noexcept;

  std::size_t size() const noexcept;
  std::size_t dimension() const noexcept { return dimension_; }

  /// The k nearest states to q (fewer if there are fewer states). `exclude` (e.g. q's own index)
  /// is skipped. `out` is replaced.
  void nearest(std::span<const double> q, std::size_t k, std::vector<Neighbor>& out,
               std::int64_t exclude = -1) const;

 private:
  struct Tree;
  std::size_t dimension_;
  std::unique_ptr<Tree> tree_;
};

}  // namespace privmap::roadmap
