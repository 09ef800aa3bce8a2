// The batch validity checks on the two-link robot (box, ball, floor): the scalar verdicts,
// state by state and motion by motion, on every instruction set.
#include <gtest/gtest.h>

#include "lane_cross_check.hpp"
#include "two_link_world.hpp"

namespace privmap::roadmap {
namespace {

class LaneChecker : public ::testing::TestWithParam<const char*> {};

TEST_P(LaneChecker, BatchesGiveTheScalarVerdictOfEveryState) {
  const auto checker = test::twoLinkChecker(GetParam());
  const auto states = test::randomStates(checker, 20000, 1);
  test::expectBatchVerdictsMatch(checker, states);
}

TEST_P(LaneChecker, StatesWithinTheMarginOfAContactGetTheScalarVerdict) {
  const auto checker = test::twoLinkChecker(GetParam());
  const auto states = test::boundaryStates(checker, 300, 2);
  ASSERT_GT(states.size(), 1000u);
  test::expectBatchVerdictsMatch(checker, states);
}

TEST_P(LaneChecker, MotionsGiveTheScalarVerdict) {
  const auto checker = test::twoLinkChecker(GetParam());
  const std::size_t valid = test::expectMotionVerdictsMatch(checker, 3000, 3, 0.05);
  EXPECT_GT(valid, 300u);  // both verdicts occur
  EXPECT_LT(valid, 2700u);
}

INSTANTIATE_TEST_SUITE_P(TwoLink, LaneChecker, ::testing::Values("arm", "mobile"));

}  // namespace
}  // namespace privmap::roadmap
