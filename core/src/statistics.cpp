#include "furrow/core/statistics.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace furrow {

double SortedPercentile(const std::vector<double>& sorted, double pct) {
  if (sorted.empty()) return 0.0;
  const double rank = std::clamp(pct, 0.0, 100.0) / 100.0 * static_cast<double>(sorted.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(rank));
  const auto hi = static_cast<std::size_t>(std::ceil(rank));
  const double frac = rank - static_cast<double>(lo);
  return sorted[lo] + (sorted[hi] - sorted[lo]) * frac;
}

double Percentile(std::vector<double> values, double pct) {
  std::sort(values.begin(), values.end());
  return SortedPercentile(values, pct);
}

SampleStats Summarise(std::vector<double> values) {
  SampleStats s;
  if (values.empty()) return s;
  std::sort(values.begin(), values.end());
  s.count = values.size();
  s.total = std::accumulate(values.begin(), values.end(), 0.0);
  s.mean = s.total / static_cast<double>(s.count);
  s.median = SortedPercentile(values, 50.0);
  s.p90 = SortedPercentile(values, 90.0);
  s.p95 = SortedPercentile(values, 95.0);
  s.min = values.front();
  s.max = values.back();
  return s;
}

}  // namespace furrow
