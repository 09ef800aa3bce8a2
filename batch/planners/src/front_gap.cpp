#include "privmap/planners/front_gap.hpp"

#include <limits>

namespace privmap::batch {

double leastHullViolation(const QueryHull& hull, double length) noexcept {
  const auto& v = hull.vertices;
  if (length >= v.front().length()) return v.front().violation();
  for (std::size_t k = 0; k < hull.agnostic; ++k) {
    const double high = v[k].length(), low = v[k + 1].length();
    if (high > length && length >= low) {
      const double t = (high - length) / (high - low);
      return v[k].violation() + t * (v[k + 1].violation() - v[k].violation());
    }
  }
  return hull.agnosticPoint().violation();
}

double frontGap(const QueryHull& hull, double length, double violation) noexcept {
  if (!hull.solved) return std::numeric_limits<double>::quiet_NaN();
  return violation - leastHullViolation(hull, length);
}

}  // namespace privmap::batch
