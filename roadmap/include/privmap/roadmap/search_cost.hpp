#pragma once
// The costs a graph search adds and compares: a double, or a pair compared lexicographically.
//
// A lexicographic pair (first, then second) finds, among the paths cheapest in one objective,
// the one cheapest in the other: the two ends of a bi-objective trade-off, exactly, where a
// large weight on one objective would only approximate them.

#include <limits>

namespace privmap::roadmap {

/// Two objectives added componentwise and ordered lexicographically.
struct CostPair {
  double first = 0.0, second = 0.0;

  friend CostPair operator+(const CostPair& a, const CostPair& b) noexcept {
    return {a.first + b.first, a.second + b.second};
  }
  friend bool operator<(const CostPair& a, const CostPair& b) noexcept {
    return a.first != b.first ? a.first < b.first : a.second < b.second;
  }
  friend bool operator==(const CostPair&, const CostPair&) = default;
};

/// The cost no path reaches: +inf (in every component).
template <class Cost>
constexpr Cost infiniteCost() noexcept;

template <>
constexpr double infiniteCost<double>() noexcept {
  return std::numeric_limits<double>::infinity();
}

template <>
constexpr CostPair infiniteCost<CostPair>() noexcept {
  return {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
}

}  // namespace privmap::roadmap
