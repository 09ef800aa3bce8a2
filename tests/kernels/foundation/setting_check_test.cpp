// Work-size checks: whole numbers within [minimum, limit], the limit lifted by allow_large up
// to a hard limit, and messages that say what was found and how to lift a limit.

#include "privmap/foundation/setting_check.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "../../test_support.hpp"

namespace privmap {
namespace {

constexpr SizeRule kQueries{1, 1e5, 1e8, "queries"};

TEST(SettingCheck, WholeNumbersWithinTheLimitsPass) {
  EXPECT_FALSE(checkSize(1, kQueries, false));
  EXPECT_FALSE(checkSize(100000, kQueries, false));
  EXPECT_FALSE(checkSize(100001, kQueries, true));
  EXPECT_FALSE(checkSize(1e8, kQueries, true));
}

TEST(SettingCheck, EachProblemSaysWhatWasFound) {
  EXPECT_EQ(checkSize(-5, kQueries, false)->message, "must be at least 1, found -5");
  EXPECT_EQ(checkSize(2.5, kQueries, false)->message, "expected a whole number, found 2.5");
  EXPECT_EQ(checkSize(NAN, kQueries, false)->message, "expected a whole number, found nan");
  const SettingCheck over = checkSize(100001, kQueries, false, "about 7 searches");
  ASSERT_TRUE(over);
  EXPECT_TRUE(over->liftable);
  EXPECT_EQ(over->message,
            "100001 queries (about 7 searches) is more than the default limit of 100000");
  const SettingCheck huge = checkSize(1e11, kQueries, true);
  ASSERT_TRUE(huge);
  EXPECT_FALSE(huge->liftable);
  EXPECT_EQ(huge->message,
            "100000000000 queries is more than privmap can hold (at most 100000000)");
}

TEST(SettingCheck, RequireNamesTheFieldAndHowToLiftTheLimit) {
  test::expectInputError([] { require(checkSize(100001, kQueries, false), "--queries", "pass X"); },
                         {"--queries: 100001 queries is more", "; pass X"});
  test::expectInputError([] { require(checkSize(0, kQueries, false), "queries", "pass X"); },
                         {"queries: must be at least 1, found 0"});
  EXPECT_NO_THROW(require(std::nullopt, "queries", "pass X"));
}

}  // namespace
}  // namespace privmap
