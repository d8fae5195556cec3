#include "furrow/core/stereo_camera.hpp"

#include <cmath>

#include "furrow/core/format.hpp"

namespace furrow {

std::string StereoCamera::Validate() const {
  for (double v : {fx, fy, cx, cy, baseline_m}) {
    if (!std::isfinite(v)) return "calibration holds a NaN or infinite value";
  }
  if (fx <= 0.0 || fy <= 0.0) return "focal length must be positive";
  if (baseline_m <= 0.0)
    return "baseline must be positive (got " + std::to_string(baseline_m) + " m)";
  if (width <= 0 || height <= 0) return "image size must be positive";
  return Plausibility();
}

std::string StereoCamera::Plausibility() const {
  const auto num = [](double v) { return General(v, 6); };
  if (width > kMaxImageSidePx || height > kMaxImageSidePx) {
    return "image size " + std::to_string(width) + "x" + std::to_string(height) +
           " is implausible (at most " + std::to_string(kMaxImageSidePx) + " px a side)";
  }
  const double fov_deg = 2.0 * std::atan(0.5 * width / fx) * 180.0 / M_PI;
  if (fov_deg < kMinFovDeg || fov_deg > kMaxFovDeg) {
    return "focal length fx " + num(fx) + " px gives a " + num(fov_deg) +
           " deg field of view across " + std::to_string(width) +
           " px (plausible: " + num(kMinFovDeg) + " to " + num(kMaxFovDeg) + " deg)";
  }
  if (fy / fx < 1.0 / kMaxAspect || fy / fx > kMaxAspect) {
    return "focal lengths fx " + num(fx) + " and fy " + num(fy) + " px differ implausibly";
  }
  if (cx < -0.5 * width || cx > 1.5 * width || cy < -0.5 * height || cy > 1.5 * height) {
    return "principal point (" + num(cx) + ", " + num(cy) + ") px lies far outside the " +
           std::to_string(width) + "x" + std::to_string(height) + " image";
  }
  if (baseline_m < kMinBaselineM || baseline_m > kMaxBaselineM) {
    return "baseline " + num(baseline_m) + " m is implausible for a stereo rig (" +
           num(kMinBaselineM) + " to " + num(kMaxBaselineM) + " m)";
  }
  return "";
}

std::optional<Eigen::Vector2d> StereoCamera::Project(const Eigen::Vector3d& p_c) const {
  if (!(p_c.z() > 0.0)) return std::nullopt;
  return Eigen::Vector2d(fx * p_c.x() / p_c.z() + cx, fy * p_c.y() / p_c.z() + cy);
}

std::optional<Eigen::Vector2d> StereoCamera::ProjectRight(const Eigen::Vector3d& p_c) const {
  auto uv = Project(p_c);
  if (!uv) return std::nullopt;
  (*uv)(0) -= Bf() / p_c.z();
  return uv;
}

std::optional<Eigen::Vector3d> StereoCamera::BackProject(const Eigen::Vector2d& uv,
                                                         double disparity) const {
  const auto z = DepthFromDisparity(disparity);
  if (!z) return std::nullopt;
  return BackProjectDepth(uv, *z);
}

Eigen::Vector3d StereoCamera::BackProjectDepth(const Eigen::Vector2d& uv, double depth) const {
  return Eigen::Vector3d((uv.x() - cx) / fx * depth, (uv.y() - cy) / fy * depth, depth);
}

std::optional<double> StereoCamera::DepthFromDisparity(double disparity) const {
  if (!(disparity > 0.0)) return std::nullopt;
  return Bf() / disparity;
}

bool StereoCamera::InImage(const Eigen::Vector2d& uv, double border) const {
  return uv.x() >= border && uv.y() >= border && uv.x() <= width - 1 - border &&
         uv.y() <= height - 1 - border;
}

Eigen::Matrix3d StereoCamera::K() const {
  Eigen::Matrix3d k;
  k << fx, 0.0, cx, 0.0, fy, cy, 0.0, 0.0, 1.0;
  return k;
}

StereoCamera StereoCamera::Scaled(double s) const {
  StereoCamera c = *this;
  c.fx *= s;
  c.fy *= s;
  // Pixel centres: a pixel at u in the original maps to (u + 0.5) * s - 0.5.
  c.cx = (cx + 0.5) * s - 0.5;
  c.cy = (cy + 0.5) * s - 0.5;
  c.width = static_cast<int>(std::lround(width * s));
  c.height = static_cast<int>(std::lround(height * s));
  return c;
}

}  // namespace furrow
