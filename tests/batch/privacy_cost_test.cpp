// The paper's edge costs (eq. 1 and 2): hand-computed values, the direction each weight pushes a
// path, the weights refused, weight lists, and the bulk pass against the scalar formula.

#include "privmap/labels/privacy_cost.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "../test_support.hpp"

namespace privmap::batch {
namespace {

struct Case {
  double w, length, violation, cost;
};

TEST(PrivacyCost, MatchesTheFormulasByHand) {
  // Preserving c = w·V + (L − V)/w; violating c = V/|w| + |w|·(L − V); agnostic c = L.
  const Case cases[] = {
      {2, 4, 0, 2},    {2, 4, 4, 8},     {2, 4, 1, 3.5},    {2, 3, 1.5, 3.75},
      {5, 4, 0, 0.8},  {5, 4, 4, 20},    {5, 4, 1, 5.6},    {5, 3, 1.5, 7.8},
      {10, 4, 0, 0.4}, {10, 4, 4, 40},   {10, 4, 1, 10.3},  {10, 3, 1.5, 15.15},
      {-2, 4, 0, 8},   {-2, 4, 4, 2},    {-2, 4, 1, 6.5},   {-2, 3, 1.5, 3.75},
      {-5, 4, 0, 20},  {-5, 4, 4, 0.8},  {-5, 4, 1, 15.2},  {-5, 3, 1.5, 7.8},
      {-10, 4, 0, 40}, {-10, 4, 4, 0.4}, {-10, 4, 1, 30.1}, {-10, 3, 1.5, 15.15},
      {1, 4, 0, 4},    {1, 4, 4, 4},     {1, 3, 1.5, 3},    {-1, 4, 1, 4},
      {-1, 3, 3, 3},   {2, 0, 0, 0},     {-2, 0, 0, 0},
  };
  for (const Case& c : cases)
    EXPECT_DOUBLE_EQ(privacyCost(c.w, c.length, c.violation), c.cost)
        << "w=" << c.w << " L=" << c.length << " V=" << c.violation;
}

TEST(PrivacyCost, AgnosticWeightReturnsTheLengthExactly) {
  const double length = 0.1 + 0.2;  // not a round number: any formula could round it
  for (const double w : {1.0, -1.0})
    for (const double v : {0.0, 0.1, length}) EXPECT_EQ(privacyCost(w, length, v), length);
}

TEST(PrivacyCost, PreservingAvoidsViolationAndViolatingSeeksIt) {
  // For w = 2 a fully seen edge costs 4x an unseen one of the same length; for w = -2, 1/4.
  EXPECT_DOUBLE_EQ(privacyCost(2, 3.0, 3.0), 4.0 * privacyCost(2, 3.0, 0.0));
  EXPECT_DOUBLE_EQ(privacyCost(-2, 3.0, 0.0), 4.0 * privacyCost(-2, 3.0, 3.0));
  for (const double w : {2.0, 5.0, 10.0, -2.0, -5.0, -10.0}) {
    const double ratio = privacyCost(w, 1.5, 1.5) / privacyCost(w, 1.5, 0.0);
    EXPECT_DOUBLE_EQ(ratio, w > 0 ? w * w : 1.0 / (w * w)) << "w=" << w;
    // Cost grows with the violating length when preserving, shrinks when violating.
    double previous = privacyCost(w, 2.0, 0.0);
    for (int k = 1; k <= 8; ++k) {
      const double cost = privacyCost(w, 2.0, 0.25 * k);
      if (w > 0)
        EXPECT_GT(cost, previous) << "w=" << w << " V=" << 0.25 * k;
      else
        EXPECT_LT(cost, previous) << "w=" << w << " V=" << 0.25 * k;
      previous = cost;
    }
  }
}

TEST(PrivacyCost, RejectsWeightsBelowOneInMagnitude) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (const double w : {1.0, -1.0, 1.0000001, 2.0, -10.0, 1e6}) {
    EXPECT_TRUE(isValidPrivacyWeight(w)) << w;
    EXPECT_NO_THROW(requireValidPrivacyWeight(w, "sweep.weights"));
  }
  for (const double w : {0.5, -0.99, 0.0, -0.0, 0.9999999, nan, inf, -inf})
    EXPECT_FALSE(isValidPrivacyWeight(w)) << w;
  test::expectInputError([] { requireValidPrivacyWeight(0.5, "sweep.weights"); },
                         {"sweep.weights: privacy weight 0.5 is not allowed",
                          "|w| must be at least 1", "w > 1 protects privacy", "w < -1 seeks it"});
  test::expectInputError([] { requireValidPrivacyWeight(-0.99, "--weights"); },
                         {"--weights", "-0.99"});
  test::expectInputError([] { requireValidPrivacyWeight(0.0, "--weights"); }, {"--weights", " 0 "});
  test::expectInputError([&] { requireValidPrivacyWeight(nan, "--weights"); },
                         {"--weights", "nan", "finite"});
  test::expectInputError([&] { requireValidPrivacyWeight(inf, "--weights"); },
                         {"--weights", "inf", "finite"});
}

TEST(PrivacyCost, ParsesWeightLists) {
  EXPECT_EQ(parsePrivacyWeights("1,2,5,10,-2,-5,-10", "--weights"),
            (std::vector<double>{1, 2, 5, 10, -2, -5, -10}));
  EXPECT_EQ(parsePrivacyWeights(" 2 , -2\t", "--weights"), (std::vector<double>{2, -2}));
  EXPECT_EQ(parsePrivacyWeights("-10,1", "--weights"), (std::vector<double>{-10, 1}));
  EXPECT_EQ(parsePrivacyWeights("1", "--weights"), (std::vector<double>{1}));
  EXPECT_EQ(parsePrivacyWeights("+2,1.5,1e1,-1", "--weights"),
            (std::vector<double>{2, 1.5, 10, -1}));
}

TEST(PrivacyCost, RejectsBadWeightLists) {
  const auto bad = [](const char* list, std::initializer_list<std::string> fragments) {
    SCOPED_TRACE(list);
    test::expectInputError([&] { parsePrivacyWeights(list, "sweep.weights"); }, fragments);
  };
  bad("", {"sweep.weights", "no weights"});
  bad("  ", {"sweep.weights", "no weights"});
  bad("1,,2", {"sweep.weights", "item 2", "empty"});
  bad("1,2,", {"sweep.weights", "item 3", "empty"});
  bad(",1", {"sweep.weights", "item 1", "empty"});
  bad("1, ,2", {"sweep.weights", "item 2", "empty"});
  bad("1,abc", {"sweep.weights", "'abc' is not a number"});
  bad("1,2x", {"sweep.weights", "'2x' is not a number"});
  bad("1 2", {"sweep.weights", "'1 2' is not a number"});
  bad("1;2", {"sweep.weights", "'1;2' is not a number"});
  bad("--2", {"sweep.weights", "'--2' is not a number"});
  bad("+-2", {"sweep.weights", "'+-2' is not a number"});
  bad("+", {"sweep.weights", "'+' is not a number"});
  bad("1e999", {"sweep.weights", "'1e999'", "out of range"});
  bad("2,5,2", {"sweep.weights", "'2' is repeated", "item 1"});
  bad("2,2.0", {"sweep.weights", "'2.0' is repeated"});
  bad("1,0.5", {"sweep.weights", "'0.5' is not allowed", "|w| must be at least 1"});
  bad("-0.99", {"sweep.weights", "'-0.99' is not allowed"});
  bad("0", {"sweep.weights", "'0' is not allowed"});
  bad("nan", {"sweep.weights", "'nan' is not allowed", "finite"});
  bad("2,inf", {"sweep.weights", "'inf' is not allowed", "finite"});
}

TEST(PrivacyCost, BulkMatchesScalar) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const std::size_t n = 1003;  // not a multiple of any vector width: the tail runs too
  std::vector<double> lengths(n), violations(n), out(n);
  for (std::size_t i = 0; i < n; ++i) {
    lengths[i] = 2.0 * unit(rng);
    const double r = unit(rng);
    violations[i] = r < 0.2 ? 0.0 : r < 0.4 ? lengths[i] : lengths[i] * unit(rng);
  }
  for (const double w : {1.0, -1.0, 1.5, 2.0, 5.0, 10.0, -2.0, -5.0, -10.0, -1.25}) {
    privacyCosts(w, lengths, violations, out);
    for (std::size_t i = 0; i < n; ++i)
      ASSERT_EQ(out[i], privacyCost(w, lengths[i], violations[i])) << "w=" << w << " i=" << i;
  }
  privacyCosts(2.0, {}, {}, {});  // empty input is fine
}

}  // namespace
}  // namespace privmap::batch
