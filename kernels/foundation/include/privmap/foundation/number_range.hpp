#pragma once
// The meaningful range of a number read from an input: loaders state it once, and every
// refusal says the limit it broke ("must be within [-1000, 1000] m, found 1e+308").

#include <string>

namespace privmap {

struct NumberRange {
  double lo = 0.0, hi = 0.0;
  bool exclude_lo = false;  ///< (lo, hi] instead of [lo, hi]: "greater than 0"
  const char* unit = "";    ///< appended to the limits in messages ("m", "degrees")
};

/// [lo, hi].
constexpr NumberRange closedRange(double lo, double hi, const char* unit = "") {
  return {lo, hi, false, unit};
}
/// (0, hi]: sizes, radii, ranges.
constexpr NumberRange positiveUpTo(double hi, const char* unit = "") {
  return {0.0, hi, true, unit};
}

/// What is wrong with `value` for `range` ("is not a finite number (nan)", "must be greater
/// than 0 and at most 100 m, found 0"), or an empty string when it is finite and in range.
std::string rangeProblem(double value, const NumberRange& range);

}  // namespace privmap
