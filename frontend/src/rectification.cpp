// Calibration health: the rectification residual of the right image, measured on keyframes and
// corrected online (rectification.hpp).
#include "furrow/frontend/rectification.hpp"
#include "furrow/core/angles.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "furrow/core/format.hpp"
#include "tracking_align.hpp"

namespace furrow::frontend {
namespace {

/// The 2x3 map from ideal right pixels to actual ones (p_actual = A p_ideal + t, the model of
/// rectification.hpp).
cv::Matx23d ForwardMap(const StereoCamera& camera, const RectificationResidual& r) {
  const double c = std::cos(r.roll_rad), s = std::sin(r.roll_rad);
  const double kx = 1.0 + r.scale_columns, ky = 1.0 + r.scale;
  const double tx = camera.cx - kx * (c * camera.cx - s * camera.cy);
  const double ty = camera.cy - ky * (s * camera.cx + c * camera.cy) + r.dy_px;
  return {kx * c, -kx * s, tx, ky * s, ky * c, ty};
}

double Median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

}  // namespace

double RectificationResidual::MaxDisplacementPx(const StereoCamera& camera) const {
  // The displacement is affine in p and its norm convex, so the largest is at a corner.
  double most = 0.0;
  for (const double u : {0.0, static_cast<double>(camera.width - 1)}) {
    for (const double v : {0.0, static_cast<double>(camera.height - 1)}) {
      const cv::Point2d p(u, v);
      const cv::Point2d d = Apply(camera, p) - p;
      most = std::max(most, std::hypot(d.x, d.y));
    }
  }
  return most;
}

cv::Point2d RectificationResidual::Apply(const StereoCamera& camera, cv::Point2d p) const {
  const cv::Matx23d m = ForwardMap(camera, *this);
  return {m(0, 0) * p.x + m(0, 1) * p.y + m(0, 2), m(1, 0) * p.x + m(1, 1) * p.y + m(1, 2)};
}

std::string RectificationHealth::Describe() const {
  if (keyframes == 0 || points == 0) return "not measured";
  std::string s =
      "dy " + Fixed(estimate.dy_px, 3) + " +- " + Fixed(stddev.dy_px, 3) + " px, roll " +
      Fixed(estimate.roll_rad * kRadToDeg, 4) + " +- " + Fixed(stddev.roll_rad * kRadToDeg, 4) +
      " deg, scale " + General(estimate.scale, 2) + " +- " + General(stddev.scale, 2) + " (" +
      std::to_string(points) + " vertical disparities, rms " + Fixed(rms_px, 3) + " px)";
  s += correcting ? "; corrected from frame " + std::to_string(first_corrected_frame)
                  : "; not corrected";
  return s;
}

RectificationMonitor::RectificationMonitor(const StereoCamera& camera,
                                           const RectificationConfig& config)
    : camera_(camera), config_(config) {}

cv::Mat RectificationMonitor::Correct(const cv::Mat& right) const {
  if (!health_.correcting || right.empty()) return right;
  cv::Mat out;
  cv::warpAffine(right, out, ForwardMap(camera_, health_.applied), right.size(),
                 cv::INTER_LINEAR | cv::WARP_INVERSE_MAP, cv::BORDER_REPLICATE);
  return out;
}

void RectificationMonitor::AddKeyframe(const cv::Mat& left, const cv::Mat& right_corrected,
                                       const StereoFeatures& features, long frame_index) {
  if (!config_.estimate) return;
  internal::AlignOptions options;
  options.half_window = config_.half_window_px;
  options.model = internal::WarpModel::kTranslation;
  options.max_shift = config_.max_shift_px;
  options.min_isotropy = config_.min_isotropy;
  options.min_ncc = 0.9;
  options.remove_ramp = true;
  options.min_update_px = 0.002;
  options.iterations = 20;
  internal::AlignScratch scratch;
  std::vector<Sample> samples;
  const std::size_t n = features.size();
  const std::size_t step =
      std::max<std::size_t>(1, n / static_cast<std::size_t>(std::max(1, config_.max_points)));
  for (std::size_t i = 0; i < n; i += step) {
    const Eigen::Vector2d uv(features.left[i].pt.x, features.left[i].pt.y);
    const Eigen::Vector2d start(uv.x() - features.disparity[i], uv.y());
    const auto q = internal::AlignPatch(left, uv, right_corrected, start, options, &scratch);
    if (!q) continue;
    // Where the corrected pixel lies in the original right image: the total residual.
    const cv::Point2d actual = health_.applied.Apply(camera_, {q->x(), q->y()});
    samples.push_back({actual.x - camera_.cx, uv.y() - camera_.cy, actual.y - uv.y()});
  }
  ++health_.keyframes;
  window_.push_back(std::move(samples));
  while (static_cast<int>(window_.size()) > config_.window_keyframes)
    window_.pop_front();
  Fit();
  health_.estimate.scale_columns = config_.correct_columns ? health_.estimate.scale : 0.0;
  const RectificationResidual& e = health_.estimate;
  const RectificationResidual& s = health_.stddev;
  const double k = config_.significance;
  const bool significant = std::abs(e.dy_px) > k * s.dy_px ||
                           std::abs(e.roll_rad) > k * s.roll_rad || std::abs(e.scale) > k * s.scale;
  const bool enough = health_.points >= config_.min_points;
  const double moved = e.MaxDisplacementPx(camera_);
  health_.warn = enough && significant && moved > config_.warn_px;
  if (!config_.correct || !enough) return;
  if (!health_.correcting && significant && moved > config_.apply_px) {
    health_.correcting = true;
    health_.first_corrected_frame = frame_index + 1;
  }
  if (health_.correcting) health_.applied = e;
}

void RectificationMonitor::Fit() {
  std::vector<const Sample*> all;
  for (const std::vector<Sample>& block : window_) {
    for (const Sample& s : block)
      all.push_back(&s);
  }
  health_.points = static_cast<int>(all.size());
  if (all.size() < 3) return;
  // Columns scaled to about [-1, 1] for conditioning: x = (1, u / L, v / L).
  const double L = 0.5 * std::max(camera_.width, camera_.height);
  Eigen::Vector3d beta(0.0, 0.0, 0.0);
  std::vector<double> residuals(all.size());
  double sigma = 0.0;
  Eigen::Matrix3d normal = Eigen::Matrix3d::Zero();
  for (int iteration = 0; iteration < 6; ++iteration) {
    for (std::size_t i = 0; i < all.size(); ++i) {
      const Eigen::Vector3d x(1.0, all[i]->u / L, all[i]->v / L);
      residuals[i] = all[i]->dv - x.dot(beta);
    }
    std::vector<double> absolute(residuals.size());
    for (std::size_t i = 0; i < residuals.size(); ++i)
      absolute[i] = std::abs(residuals[i]);
    sigma = std::max(1e-3, 1.4826 * Median(absolute));
    const double huber = 1.345 * sigma;
    normal.setZero();
    Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
    for (std::size_t i = 0; i < all.size(); ++i) {
      const Eigen::Vector3d x(1.0, all[i]->u / L, all[i]->v / L);
      const double w = absolute[i] <= huber ? 1.0 : huber / absolute[i];
      normal += w * x * x.transpose();
      rhs += w * x * all[i]->dv;
    }
    const Eigen::LDLT<Eigen::Matrix3d> ldlt(normal);
    if (ldlt.info() != Eigen::Success || !(ldlt.vectorD().minCoeff() > 1e-9)) return;
    beta = ldlt.solve(rhs);
  }
  const Eigen::Matrix3d covariance = sigma * sigma * normal.inverse();
  health_.rms_px = sigma;
  health_.estimate = {beta(0), beta(1) / L, beta(2) / L};
  health_.stddev = {std::sqrt(covariance(0, 0)), std::sqrt(covariance(1, 1)) / L,
                    std::sqrt(covariance(2, 2)) / L};
}

}  // namespace furrow::frontend
