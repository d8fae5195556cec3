// Statistics of a sample, one convention for every summary furrow prints (loop errors, stage
// timings, box plots): percentiles by linear interpolation between order statistics (numpy's
// default, percentile 0..100) and SampleStats: count, mean, median, p90, p95, min, max, total.
// eval's ATE/RPE statistics follow evo instead (eval/metrics.hpp).
#pragma once

#include <cstddef>
#include <vector>

namespace furrow {

/// Summary of a sample; every field 0 when count is 0.
struct SampleStats {
  std::size_t count = 0;
  double mean = 0.0, median = 0.0, p90 = 0.0, p95 = 0.0, min = 0.0, max = 0.0;
  double total = 0.0;  ///< sum of the values
};

/// Percentile pct (0..100, clamped) of `sorted` (ascending): linear interpolation between the
/// closest ranks, rank = pct / 100 * (n - 1); 0 for an empty input.
double SortedPercentile(const std::vector<double>& sorted, double pct);

/// SortedPercentile of `values` in any order.
double Percentile(std::vector<double> values, double pct);

/// Every field of SampleStats; the mean is the sum of the sorted values over the count.
SampleStats Summarise(std::vector<double> values);

}  // namespace furrow
