// The bootstrap intervals: nominal coverage on data with a known mean, the two-level
// bootstrap wider than the flat one when clusters differ, and the same bytes on any thread
// count.

#include "privmap/stats/bootstrap.hpp"

#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include <cstdio>
#include <cstring>
#include <random>
#include <vector>

namespace privmap::stats {
namespace {

std::vector<double> normalSample(std::mt19937_64& rng, std::size_t n, double mean, double sd) {
  std::normal_distribution<double> normal(mean, sd);
  std::vector<double> v(n);
  for (double& x : v) x = normal(rng);
  return v;
}

TEST(Bootstrap, CoversTheTrueMeanAtAboutTheNominalRate) {
  std::mt19937_64 rng(2026);
  BootstrapSettings settings;
  settings.resamples = 1000;
  std::size_t covered = 0;
  const std::size_t trials = 500;
  for (std::size_t t = 0; t < trials; ++t) {
    // Skewed data (exponential, mean 2) is harder for the percentile interval than a normal.
    std::exponential_distribution<double> exponential(0.5);
    std::vector<double> v(200);
    for (double& x : v) x = exponential(rng);
    settings.seed = t + 1;
    covered += bootstrapMeanInterval(v, settings, 7).contains(2.0);
  }
  const double rate = static_cast<double>(covered) / trials;
  std::printf("coverage of the 95%% interval: %zu of %zu trials\n", covered, trials);
  EXPECT_GE(rate, 0.93);
  EXPECT_LE(rate, 0.98);  // not trivially wide either
}

TEST(Bootstrap, IntervalHoldsTheSampleMeanAndShrinksWithMoreData) {
  std::mt19937_64 rng(5);
  const std::vector<double> small = normalSample(rng, 50, 1.0, 1.0);
  const std::vector<double> large = normalSample(rng, 5000, 1.0, 1.0);
  const Interval a = bootstrapMeanInterval(small, {}, 1), b = bootstrapMeanInterval(large, {}, 1);
  double mean = 0.0;
  for (const double x : small) mean += x / 50.0;
  EXPECT_TRUE(a.contains(mean));
  EXPECT_LT(b.high - b.low, 0.2 * (a.high - a.low));  // about sqrt(50/5000) = 0.1
}

/// k clusters of n rows: each cluster's mean offset drawn with sd `between`, rows with sd 1.
struct Clustered {
  std::vector<double> values;
  std::vector<std::size_t> sizes;
};
Clustered clustered(std::mt19937_64& rng, std::size_t k, std::size_t n, double between) {
  Clustered c;
  std::normal_distribution<double> offset(0.0, between), noise(0.0, 1.0);
  for (std::size_t i = 0; i < k; ++i) {
    const double a = offset(rng);
    for (std::size_t j = 0; j < n; ++j) c.values.push_back(a + noise(rng));
    c.sizes.push_back(n);
  }
  return c;
}

TEST(Bootstrap, TwoLevelIsWiderThanFlatWhenRoadmapsDiffer) {
  std::mt19937_64 rng(11);
  const Clustered c = clustered(rng, 8, 100, 1.0);
  const std::span<const double> columns[] = {c.values};
  const std::size_t one[] = {c.values.size()};
  const Interval flat = bootstrapMeanIntervals(columns, one, {}, 3)[0];
  const Interval two = bootstrapMeanIntervals(columns, c.sizes, {}, 3)[0];
  // sd of the mean: flat sqrt(2 / 800) = 0.05; two-level about sqrt(1 / 8) = 0.35.
  EXPECT_GT(two.high - two.low, 3.0 * (flat.high - flat.low));
}

TEST(Bootstrap, TwoLevelMatchesFlatWhenRoadmapsAgree) {
  std::mt19937_64 rng(12);
  const Clustered c = clustered(rng, 10, 100, 0.0);
  const std::span<const double> columns[] = {c.values};
  const std::size_t one[] = {c.values.size()};
  const Interval flat = bootstrapMeanIntervals(columns, one, {}, 3)[0];
  const Interval two = bootstrapMeanIntervals(columns, c.sizes, {}, 3)[0];
  const double ratio = (two.high - two.low) / (flat.high - flat.low);
  EXPECT_GT(ratio, 0.7);
  EXPECT_LT(ratio, 1.5);
}

TEST(Bootstrap, TwoLevelCoversBetterThanFlatAcrossRoadmaps) {
  // The true mean is 0; each trial's roadmaps scatter around it. The flat interval ignores
  // that scatter and misses often; the two-level one covers far more (10 clusters: below the
  // nominal 95%, as the percentile bootstrap is with few clusters).
  std::mt19937_64 rng(13);
  std::size_t flat_hits = 0, two_hits = 0;
  BootstrapSettings settings;
  settings.resamples = 500;
  for (std::size_t t = 0; t < 200; ++t) {
    const Clustered c = clustered(rng, 10, 30, 0.5);
    const std::span<const double> columns[] = {c.values};
    const std::size_t one[] = {c.values.size()};
    settings.seed = t;
    flat_hits += bootstrapMeanIntervals(columns, one, settings, 1)[0].contains(0.0);
    two_hits += bootstrapMeanIntervals(columns, c.sizes, settings, 1)[0].contains(0.0);
  }
  std::printf("covered: flat %zu, two-level %zu of 200 trials\n", flat_hits, two_hits);
  EXPECT_LT(flat_hits, 140u);
  EXPECT_GT(two_hits, 160u);
}

TEST(Bootstrap, SameBytesOnAnyThreadCountAndRun) {
  std::mt19937_64 rng(21);
  const Clustered c = clustered(rng, 5, 80, 0.3);
  std::vector<double> second(c.values.size());
  for (std::size_t i = 0; i < second.size(); ++i)
    second[i] = i % 7 == 0 ? std::nan("") : c.values[i] * 2.0;
  const std::span<const double> columns[] = {c.values, second};
  const auto run = [&](int threads) {
    tbb::task_arena arena(threads);
    return arena.execute([&] { return bootstrapMeanIntervals(columns, c.sizes, {}, 9); });
  };
  const std::vector<Interval> one = run(1), two = run(2), again = run(2);
  ASSERT_EQ(one.size(), 2u);
  for (std::size_t i = 0; i < one.size(); ++i) {
    EXPECT_EQ(std::memcmp(&one[i], &two[i], sizeof(Interval)), 0);
    EXPECT_EQ(std::memcmp(&one[i], &again[i], sizeof(Interval)), 0);
    EXPECT_TRUE(one[i].valid());
  }
  // Another stream is another set of draws.
  const std::vector<Interval> other = bootstrapMeanIntervals(columns, c.sizes, {}, 10);
  EXPECT_NE(other[0].low, one[0].low);
}

TEST(Bootstrap, MissingValuesAndBadInput) {
  const std::vector<double> none = {std::nan(""), std::nan("")};
  EXPECT_FALSE(bootstrapMeanInterval(none, {}, 1).valid());
  EXPECT_FALSE(bootstrapMeanInterval({}, {}, 1).valid());
  const std::vector<double> constant(30, 0.25);
  const Interval c = bootstrapMeanInterval(constant, {}, 1);
  EXPECT_EQ(c.low, 0.25);
  EXPECT_EQ(c.high, 0.25);
  const std::span<const double> columns[] = {constant};
  const std::size_t wrong[] = {10, 10};
  EXPECT_THROW(bootstrapMeanIntervals(columns, wrong, {}, 1), std::invalid_argument);
  const std::size_t empty_cluster[] = {30, 0};
  EXPECT_THROW(bootstrapMeanIntervals(columns, empty_cluster, {}, 1), std::invalid_argument);
}

TEST(Bootstrap, QuantilesInterpolateLikeNumpy) {
  const std::vector<double> v = {1.0, 2.0, 4.0, 8.0};
  EXPECT_DOUBLE_EQ(sortedQuantile(v, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(sortedQuantile(v, 1.0), 8.0);
  EXPECT_DOUBLE_EQ(sortedQuantile(v, 0.5), 3.0);      // numpy.quantile([1,2,4,8], 0.5)
  EXPECT_DOUBLE_EQ(sortedQuantile(v, 0.025), 1.075);  // numpy.quantile(..., 0.025)
}

}  // namespace
}  // namespace privmap::stats
