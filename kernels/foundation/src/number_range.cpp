#include "privmap/foundation/number_range.hpp"

#include <cmath>

#include "privmap/foundation/text_format.hpp"

namespace privmap {

namespace {

std::string unitSuffix(const char* unit) { return *unit ? std::string(" ") + unit : std::string(); }

}  // namespace

std::string rangeProblem(double value, const NumberRange& range) {
  if (!std::isfinite(value)) return "is not a finite number (" + numberText(value) + ")";
  const bool low = range.exclude_lo ? !(value > range.lo) : value < range.lo;
  if (!low && value <= range.hi) return {};
  const std::string limits =
      range.exclude_lo
          ? "greater than " + numberText(range.lo) + " and at most " + numberText(range.hi)
          : "within [" + numberText(range.lo) + ", " + numberText(range.hi) + "]";
  return "must be " + limits + unitSuffix(range.unit) + ", found " + numberText(value);
}

}  // namespace privmap
