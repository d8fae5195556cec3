#include "furrow/eval/metrics.hpp"
#include "furrow/core/angles.hpp"

#include <algorithm>
#include <cmath>

namespace furrow::eval {
namespace {

double Median(std::vector<double> values) {
  const std::size_t mid = values.size() / 2;
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(mid), values.end());
  const double upper = values[mid];
  if (values.size() % 2 == 1) return upper;
  const double lower =
      *std::max_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(mid));
  return 0.5 * (lower + upper);
}

// evo's filter_pairs_by_index.
std::vector<std::pair<std::size_t, std::size_t>> PairsByIndex(std::size_t n, std::size_t delta,
                                                              bool all_pairs) {
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  if (delta == 0) return pairs;
  if (all_pairs) {
    for (std::size_t i = 0; i + delta < n; ++i)
      pairs.emplace_back(i, i + delta);
  } else {
    for (std::size_t i = 0; i + delta < n; i += delta)
      pairs.emplace_back(i, i + delta);
  }
  return pairs;
}

// evo's filter_pairs_by_path, all_pairs: from every i, the j > i whose path length from i is
// closest to delta (the earlier one on ties), kept when within delta * rel_tol.
std::vector<std::pair<std::size_t, std::size_t>> AllPairsByPath(const std::vector<double>& dist,
                                                                double delta, double tol) {
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  for (std::size_t i = 0; i + 1 < dist.size(); ++i) {
    const double target = dist[i] + delta;
    auto it =
        std::lower_bound(dist.begin() + static_cast<std::ptrdiff_t>(i) + 1, dist.end(), target);
    std::size_t j = static_cast<std::size_t>(it - dist.begin());
    if (j == dist.size() || (j > i + 1 && target - dist[j - 1] <= dist[j] - target)) --j;
    if (std::abs(dist[j] - dist[i] - delta) <= tol) pairs.emplace_back(i, j);
  }
  return pairs;
}

// evo's filter_pairs_by_path, consecutive: a new id each time the path since the last id (or
// since the start, for the first id) reaches delta; pairs are consecutive ids.
std::vector<std::pair<std::size_t, std::size_t>> ConsecutivePairsByPath(const Trajectory& poses,
                                                                        double delta) {
  std::vector<std::size_t> ids;
  double path = 0.0;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    if (i > 0) path += (poses[i].pose.translation() - poses[i - 1].pose.translation()).norm();
    if (path >= delta) {
      ids.push_back(i);
      path = 0.0;
    }
  }
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  for (std::size_t k = 0; k + 1 < ids.size(); ++k)
    pairs.emplace_back(ids[k], ids[k + 1]);
  return pairs;
}

}  // namespace

ErrorStats ComputeStats(const std::vector<double>& errors) {
  ErrorStats stats;
  stats.count = errors.size();
  if (errors.empty()) return stats;
  const double n = static_cast<double>(errors.size());
  double sum = 0.0, sum_sq = 0.0;
  for (double e : errors) {
    sum += e;
    sum_sq += e * e;
  }
  stats.mean = sum / n;
  stats.rmse = std::sqrt(sum_sq / n);
  double var = 0.0;
  for (double e : errors)
    var += (e - stats.mean) * (e - stats.mean);
  stats.std = std::sqrt(var / n);
  stats.median = Median(errors);
  const auto [lo, hi] = std::minmax_element(errors.begin(), errors.end());
  stats.min = *lo;
  stats.max = *hi;
  return stats;
}

std::vector<double> TranslationErrors(const Trajectory& ref, const Trajectory& est) {
  std::vector<double> errors(std::min(ref.size(), est.size()));
  for (std::size_t i = 0; i < errors.size(); ++i) {
    errors[i] = (est[i].pose.translation() - ref[i].pose.translation()).norm();
  }
  return errors;
}

std::vector<double> RotationErrorsDeg(const Trajectory& ref, const Trajectory& est) {
  std::vector<double> errors(std::min(ref.size(), est.size()));
  for (std::size_t i = 0; i < errors.size(); ++i) {
    errors[i] = (ref[i].pose.Inverse() * est[i].pose).AngleRad() * kRadToDeg;
  }
  return errors;
}

std::vector<std::pair<std::size_t, std::size_t>> RpePairs(const Trajectory& poses,
                                                          const RpeConfig& config) {
  if (config.unit == RpeUnit::kFrames) {
    const double delta = std::round(config.delta);
    // No pair when delta is below one frame or reaches past the last pose (also keeps the cast
    // to an index in range for any delta).
    if (!(delta >= 1.0 && delta < static_cast<double>(poses.size()))) return {};
    return PairsByIndex(poses.size(), static_cast<std::size_t>(delta), config.all_pairs);
  }
  if (!(config.delta > 0.0) || poses.size() < 2) return {};
  if (config.all_pairs) {
    return AllPairsByPath(CumulativeDistances(poses), config.delta, config.delta * config.rel_tol);
  }
  return ConsecutivePairsByPath(poses, config.delta);
}

RpeResult ComputeRpe(const Trajectory& ref, const Trajectory& est,
                     const std::vector<std::pair<std::size_t, std::size_t>>& pairs) {
  std::vector<double> trans, rot;
  trans.reserve(pairs.size());
  rot.reserve(pairs.size());
  for (const auto& [i, j] : pairs) {
    const Pose Q_ij = ref[i].pose.Inverse() * ref[j].pose;
    const Pose P_ij = est[i].pose.Inverse() * est[j].pose;
    const Pose E = Q_ij.Inverse() * P_ij;
    trans.push_back(E.translation().norm());
    rot.push_back(E.AngleRad() * kRadToDeg);
  }
  return {ComputeStats(trans), ComputeStats(rot)};
}

std::vector<double> CumulativeDistances(const Trajectory& trajectory) {
  std::vector<double> dist(trajectory.size(), 0.0);
  for (std::size_t i = 1; i < trajectory.size(); ++i) {
    dist[i] = dist[i - 1] +
              (trajectory[i].pose.translation() - trajectory[i - 1].pose.translation()).norm();
  }
  return dist;
}

double PathLength(const Trajectory& trajectory) {
  return trajectory.empty() ? 0.0 : CumulativeDistances(trajectory).back();
}

}  // namespace furrow::eval
