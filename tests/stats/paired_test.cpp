// The Wilcoxon signed-rank test against scipy.stats.wilcoxon's numbers (scipy 1.10, computed
// once with /usr/bin/python3), paired differences and the roadmap/query variance split.

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "privmap/stats/paired_difference.hpp"
#include "privmap/stats/variance_split.hpp"
#include "privmap/stats/wilcoxon.hpp"

namespace privmap::stats {
namespace {

TEST(Wilcoxon, ExactForSmallUntiedSamples) {
  // wilcoxon([0.5, -1.2, 2.3, 0.7, 1.1, -0.3, 0.9, 1.8, -0.6, 2.2]) = (11.0, 0.10546875)
  const std::vector<double> d = {0.5, -1.2, 2.3, 0.7, 1.1, -0.3, 0.9, 1.8, -0.6, 2.2};
  const SignedRankTest t = wilcoxonSignedRank(d);
  EXPECT_TRUE(t.exact);
  EXPECT_EQ(t.n, 10u);
  EXPECT_DOUBLE_EQ(t.statistic, 11.0);
  EXPECT_DOUBLE_EQ(t.w_plus, 44.0);
  EXPECT_NEAR(t.p_value, 0.10546875, 1e-12);
}

TEST(Wilcoxon, NormalApproximationWithTiesAndZeros) {
  const std::vector<double> d = {1, 2, 2,  3, -1, -2, 3, 3, 4, 5, -1, 2, 2, 6,  7,
                                 1, 1, -3, 2, 2,  3,  4, 4, 1, 1, 2,  0, 0, -2, 5};
  const SignedRankTest t = wilcoxonSignedRank(d);
  EXPECT_FALSE(t.exact);
  EXPECT_EQ(t.n, 28u);  // the two zeros dropped
  EXPECT_DOUBLE_EQ(t.statistic, 51.0);
  EXPECT_NEAR(t.p_value, 0.0004939312032603749, 1e-12);
  // wilcoxon([0.25 i - 3 + (0.37 if i % 3 == 0 else 0) for i in range(40)], mode="approx")
  std::vector<double> e;
  for (int i = 0; i < 40; ++i) e.push_back(0.25 * i - 3.0 + (i % 3 == 0 ? 0.37 : 0.0));
  const SignedRankTest u = wilcoxonSignedRank(e);
  EXPECT_DOUBLE_EQ(u.statistic, 152.0);
  EXPECT_NEAR(u.p_value, 0.0005240195523529773, 1e-12);
}

TEST(Wilcoxon, LargeUntiedSample) {
  std::vector<double> d;
  for (int i = 0; i < 60; ++i) d.push_back(0.25 * i - 7.0 + 0.013 * i * i / 10.0);
  const SignedRankTest t = wilcoxonSignedRank(d);
  EXPECT_FALSE(t.exact);
  EXPECT_DOUBLE_EQ(t.statistic, 614.0);
  EXPECT_NEAR(t.p_value, 0.026702290402880455, 1e-12);
}

TEST(Wilcoxon, NoDifferencesMeansNoEvidence) {
  const std::vector<double> zeros(12, 0.0);
  const SignedRankTest t = wilcoxonSignedRank(zeros);
  EXPECT_EQ(t.n, 0u);
  EXPECT_EQ(t.p_value, 1.0);
}

TEST(PairedDifference, PairsOnlyRowsWithBothValues) {
  const double nan = std::nan("");
  const std::vector<double> a = {1.0, 2.0, nan, 4.0, 5.0, 1.0};
  const std::vector<double> b = {1.5, 2.5, 3.0, nan, 6.0, 1.5};
  const std::size_t one[] = {6};
  const PairedDifference p = pairedDifference(a, b, one, {}, 1);
  EXPECT_EQ(p.pairs, 4u);
  EXPECT_DOUBLE_EQ(p.mean, (0.5 + 0.5 + 1.0 + 0.5) / 4.0);
  EXPECT_TRUE(p.interval.contains(p.mean));
  EXPECT_GE(p.interval.low, 0.5);
  EXPECT_LE(p.interval.high, 1.0);
  EXPECT_EQ(p.test.n, 4u);
  EXPECT_DOUBLE_EQ(p.test.statistic, 0.0);
  EXPECT_THROW(pairedDifference(a, std::vector<double>(5, 0.0), one, {}, 1), std::invalid_argument);
}

TEST(PairedDifference, ASmallShiftOnTheSameQueriesIsDetected) {
  // Queries vary a lot (sd 1), the shift is small (0.05): unpaired it would be lost in the
  // spread, paired it is clear.
  std::mt19937_64 rng(3);
  std::normal_distribution<double> query(0.0, 1.0), noise(0.0, 0.05);
  std::vector<double> a, b;
  for (int i = 0; i < 200; ++i) {
    a.push_back(query(rng));
    b.push_back(a.back() + 0.05 + noise(rng));
  }
  const std::size_t one[] = {200};
  const PairedDifference p = pairedDifference(a, b, one, {}, 2);
  EXPECT_GT(p.interval.low, 0.0);
  EXPECT_TRUE(p.interval.contains(0.05));
  EXPECT_LT(p.test.p_value, 1e-6);
}

TEST(VarianceSplit, RecoversKnownComponents) {
  std::mt19937_64 rng(8);
  std::normal_distribution<double> roadmap(0.0, 2.0), query(0.0, 1.0);  // variances 4 and 1
  std::vector<double> values;
  std::vector<std::size_t> sizes;
  for (int i = 0; i < 60; ++i) {
    const double a = roadmap(rng);
    for (int j = 0; j < 40; ++j) values.push_back(a + query(rng));
    sizes.push_back(40);
  }
  const VarianceSplit s = splitVariance(values, sizes);
  EXPECT_EQ(s.clusters, 60u);
  EXPECT_NEAR(s.between, 4.0, 1.2);
  EXPECT_NEAR(s.within, 1.0, 0.1);
  EXPECT_NEAR(s.roadmap_share, 0.8, 0.06);
  EXPECT_GT(s.roadmap_share_of_mean, 0.98);
}

TEST(VarianceSplit, NoRoadmapEffectAndSingleRoadmap) {
  std::mt19937_64 rng(9);
  std::normal_distribution<double> query(0.0, 1.0);
  std::vector<double> values;
  std::vector<std::size_t> sizes;
  for (int i = 0; i < 20; ++i) {
    for (int j = 0; j < 50; ++j) values.push_back(query(rng));
    sizes.push_back(50);
  }
  const VarianceSplit s = splitVariance(values, sizes);
  EXPECT_LT(s.roadmap_share, 0.05);
  EXPECT_NEAR(s.within, 1.0, 0.1);
  const std::size_t one[] = {values.size()};
  const VarianceSplit single = splitVariance(values, one);
  EXPECT_EQ(single.between, 0.0);
  EXPECT_NEAR(single.within, s.within, 0.05);
}

}  // namespace
}  // namespace privmap::stats
