// Tests for furrow::Percentile and furrow::Summarise: known percentiles (numpy's linear
// interpolation), edge cases, every field of a summary.
#include "furrow/core/statistics.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace furrow {
namespace {

TEST(Percentile, KnownValues) {
  const std::vector<double> v = {5.0, 1.0, 4.0, 2.0, 3.0};  // unsorted on purpose
  EXPECT_DOUBLE_EQ(Percentile(v, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(Percentile(v, 25.0), 2.0);
  EXPECT_DOUBLE_EQ(Percentile(v, 50.0), 3.0);
  EXPECT_DOUBLE_EQ(Percentile(v, 95.0), 4.8);  // rank 3.8: 4 + 0.8 * (5 - 4)
  EXPECT_DOUBLE_EQ(Percentile(v, 100.0), 5.0);
  EXPECT_DOUBLE_EQ(Percentile({1.0, 2.0, 3.0, 4.0}, 50.0), 2.5);
  EXPECT_DOUBLE_EQ(Percentile({10.0, 20.0}, 10.0), 11.0);
}

TEST(Percentile, EdgeCases) {
  EXPECT_EQ(Percentile({}, 50.0), 0.0);
  EXPECT_EQ(Percentile({7.5}, 0.0), 7.5);
  EXPECT_EQ(Percentile({7.5}, 95.0), 7.5);
  EXPECT_EQ(Percentile({3.0, 1.0, 2.0}, -10.0), 1.0);  // clamped to [0, 100]
  EXPECT_EQ(Percentile({3.0, 1.0, 2.0}, 250.0), 3.0);
  EXPECT_EQ(Percentile({2.0, 2.0, 2.0}, 37.0), 2.0);
}

TEST(SortedPercentile, MatchesPercentileOnSortedInput) {
  const std::vector<double> sorted = {0.5, 1.0, 4.0, 9.0};
  for (double pct : {0.0, 25.0, 50.0, 75.0, 90.0, 95.0, 100.0})
    EXPECT_EQ(SortedPercentile(sorted, pct), Percentile(sorted, pct)) << pct;
}

TEST(Summarise, EveryField) {
  const SampleStats s = Summarise({4.0, 1.0, 3.0, 2.0});
  EXPECT_EQ(s.count, 4u);
  EXPECT_DOUBLE_EQ(s.median, 2.5);
  EXPECT_DOUBLE_EQ(s.mean, 2.5);
  EXPECT_DOUBLE_EQ(s.p90, 3.7);   // rank 2.7 between 3 and 4
  EXPECT_DOUBLE_EQ(s.p95, 3.85);  // rank 2.85
  EXPECT_DOUBLE_EQ(s.min, 1.0);
  EXPECT_DOUBLE_EQ(s.max, 4.0);
  EXPECT_DOUBLE_EQ(s.total, 10.0);
}

TEST(Summarise, EmptySampleIsAllZero) {
  const SampleStats empty = Summarise({});
  EXPECT_EQ(empty.count, 0u);
  EXPECT_EQ(empty.median, 0.0);
  EXPECT_EQ(empty.mean, 0.0);
  EXPECT_EQ(empty.max, 0.0);
  EXPECT_EQ(empty.total, 0.0);
}

}  // namespace
}  // namespace furrow
