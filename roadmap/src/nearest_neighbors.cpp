#include "privmap/roadmap/nearest_neighbors.hpp"

#include <algorithm>
#include <cmath>
#include <nanoflann.hpp>

#include "privmap/roadmap/state_space.hpp"

namespace privmap::roadmap {

namespace {

struct FlatStates {
  std::span<const double> values;
  std::size_t dimension;

  std::size_t kdtree_get_point_count() const { return values.size() / dimension; }
  double kdtree_get_pt(std::size_t i, std::size_t j) const { return values[i * dimension + j]; }
  template <class Box>
  bool kdtree_get_bbox(Box&) const {
    return false;
  }
};

using KdTree =
    nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Adaptor<double, FlatStates, double>,
                                        FlatStates, -1, std::uint32_t>;

}  // namespace

struct NearestNeighbors::Tree {
  FlatStates data;
  KdTree index;
  Tree(FlatStates d)
      : data(d),
        index(static_cast<int>(d.dimension), data, nanoflann::KDTreeSingleIndexAdaptorParams(12)) {}
};

NearestNeighbors::NearestNeighbors(std::span<const double> states, std::size_t dimension)
    : dimension_(dimension), tree_(std::make_unique<Tree>(FlatStates{states, dimension})) {}

NearestNeighbors::~NearestNeighbors() = default;
NearestNeighbors::NearestNeighbors(NearestNeighbors&&) noexcept = default;
NearestNeighbors& NearestNeighbors::operator=(NearestNeighbors&&) noexcept = default;

std::size_t NearestNeighbors::size() const noexcept { return tree_->data.kdtree_get_point_count(); }

void NearestNeighbors::nearest(std::span<const double> q, std::size_t k, std::vector<Neighbor>& out,
                               std::int64_t exclude) const {
  out.clear();
  const std::size_t n = size();
  const std::size_t want = std::min(n, k + (exclude >= 0 ? 1 : 0));
  if (want == 0 || k == 0) return;
  std::vector<std::uint32_t> indices(want);
  std::vector<double> squared(want);
  const std::size_t found = tree_->index.knnSearch(q.data(), want, indices.data(), squared.data());
  out.reserve(found);
  for (std::size_t i = 0; i < found; ++i) {
    if (static_cast<std::int64_t>(indices[i]) == exclude) continue;
    // Recomputed with the roadmap metric so every caller sees the same bits for a pair.
    out.push_back(
        {indices[i], euclideanDistance(q, tree_->data.values.subspan(
                                              std::size_t{indices[i]} * dimension_, dimension_))});
  }
  std::sort(out.begin(), out.end(), [](const Neighbor& a, const Neighbor& b) {
    return a.distance != b.distance ? a.distance < b.distance : a.index < b.index;
  });
  if (out.size() > k) out.resize(k);
}

}  // namespace privmap::roadmap
