#include "privmap/foundation/number_range.hpp"

#include <cmath>

#include "privmap/foundation/text_format.hpp"

namespace privmap {

namespace {

std::string number(double v) {
  std::string out;
  appendNumber(out, v);
  return out;
}

std::string unitSuffix(const char* unit) { return *unit ? std::string(" ") + unit : std::string(); }

}  // namespace

std::string rangeProblem(double value, const NumberRange& range) {
  if (!std::isfinite(value)) return "is not a finite number (" + number(value) + ")";
  const bool low = range.exclude_lo ? !(value > range.lo) : value < range.lo;
  if (!low && value <= range.hi) return {};
  const std::string limits =
      range.exclude_lo ? "greater than " + number(range.lo) + " and at most " + number(range.hi)
                       : "within [" + number(range.lo) + ", " + number(range.hi) + "]";
  return "must be " + limits + unitSuffix(range.unit) + ", found " + number(value);
}

}  // namespace privmap
