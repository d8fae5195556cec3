#include "furrow/eval/kitti_drift.hpp"
#include "furrow/core/angles.hpp"

#include <algorithm>
#include <cmath>

#include "furrow/eval/metrics.hpp"

namespace furrow::eval {
namespace {

// The devkit's rotationError: acos of (trace - 1) / 2, clamped to [-1, 1].
double RotationAngle(const Pose& error) {
  const double d = 0.5 * (error.rotation().trace() - 1.0);
  return std::acos(std::max(std::min(d, 1.0), -1.0));
}

struct Sums {
  std::size_t segments = 0;
  double t_err = 0.0;  // sum of |t| / length
  double r_err = 0.0;  // sum of angle / length, rad per m
};

// The devkit's lastFrameFromSegmentLength: the first frame whose distance exceeds
// dist[first] + length; dist is non-decreasing, so a binary search finds it.
std::ptrdiff_t LastFrame(const std::vector<double>& dist, std::size_t first, double length) {
  const auto it = std::upper_bound(dist.begin() + static_cast<std::ptrdiff_t>(first), dist.end(),
                                   dist[first] + length);
  return it == dist.end() ? -1 : it - dist.begin();
}

KittiLengthDrift ToDrift(double length_m, const Sums& sums) {
  const double n = static_cast<double>(sums.segments);
  return {length_m, sums.segments, 100.0 * sums.t_err / n, 100.0 * kRadToDeg * sums.r_err / n};
}

}  // namespace

KittiDrift ComputeKittiDrift(const Trajectory& ref, const Trajectory& est,
                             const KittiDriftConfig& config) {
  KittiDrift drift;
  if (ref.size() != est.size() || ref.empty()) return drift;
  const std::vector<double> dist = CumulativeDistances(ref);
  std::vector<Sums> per_length(config.lengths_m.size());
  const std::size_t step = std::max<std::size_t>(config.step_frames, 1);
  for (std::size_t first = 0; first < ref.size(); first += step) {
    const Pose Q_inv = ref[first].pose.Inverse(), P_inv = est[first].pose.Inverse();
    for (std::size_t k = 0; k < config.lengths_m.size(); ++k) {
      const double length = config.lengths_m[k];
      const std::ptrdiff_t last = LastFrame(dist, first, length);
      if (last < 0) continue;
      const std::size_t l = static_cast<std::size_t>(last);
      const Pose error = (Q_inv * ref[l].pose).Inverse() * (P_inv * est[l].pose);
      per_length[k].segments += 1;
      per_length[k].t_err += error.translation().norm() / length;
      per_length[k].r_err += RotationAngle(error) / length;
    }
  }
  Sums total;
  for (std::size_t k = 0; k < per_length.size(); ++k) {
    if (per_length[k].segments == 0) continue;
    drift.per_length.push_back(ToDrift(config.lengths_m[k], per_length[k]));
    total.segments += per_length[k].segments;
    total.t_err += per_length[k].t_err;
    total.r_err += per_length[k].r_err;
  }
  if (total.segments == 0) return drift;
  const KittiLengthDrift all = ToDrift(0.0, total);
  drift.segments = total.segments;
  drift.t_err_pct = all.t_err_pct;
  drift.r_err_deg_per_100m = all.r_err_deg_per_100m;
  return drift;
}

}  // namespace furrow::eval
