// Ranges of meaningful input numbers and the messages that name their limits.

#include "privmap/foundation/number_range.hpp"

#include <gtest/gtest.h>

#include <limits>

namespace privmap {
namespace {

TEST(NumberRange, ClosedRangeIncludesBothEnds) {
  const NumberRange r = closedRange(-1000, 1000, "m");
  EXPECT_EQ(rangeProblem(-1000, r), "");
  EXPECT_EQ(rangeProblem(1000, r), "");
  EXPECT_EQ(rangeProblem(0.5, r), "");
  EXPECT_EQ(rangeProblem(1000.0001, r), "must be within [-1000, 1000] m, found 1000.0001");
  EXPECT_EQ(rangeProblem(1e308, r), "must be within [-1000, 1000] m, found 1e+308");
}

TEST(NumberRange, PositiveRangeExcludesZero) {
  const NumberRange r = positiveUpTo(100, "m");
  EXPECT_EQ(rangeProblem(100, r), "");
  EXPECT_EQ(rangeProblem(1e-9, r), "");
  EXPECT_EQ(rangeProblem(0, r), "must be greater than 0 and at most 100 m, found 0");
  EXPECT_EQ(rangeProblem(-1, r), "must be greater than 0 and at most 100 m, found -1");
  EXPECT_EQ(rangeProblem(101, closedRange(0, 100)), "must be within [0, 100], found 101");
}

TEST(NumberRange, NonFiniteIsNeverInRange) {
  const NumberRange all = closedRange(-std::numeric_limits<double>::infinity(),
                                      std::numeric_limits<double>::infinity());
  EXPECT_EQ(rangeProblem(std::numeric_limits<double>::quiet_NaN(), all),
            "is not a finite number (nan)");
  EXPECT_EQ(rangeProblem(std::numeric_limits<double>::infinity(), all),
            "is not a finite number (inf)");
  EXPECT_EQ(rangeProblem(-std::numeric_limits<double>::infinity(), positiveUpTo(1)),
            "is not a finite number (-inf)");
}

}  // namespace
}  // namespace privmap
