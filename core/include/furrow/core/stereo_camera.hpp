// furrow::StereoCamera: a rectified stereo pair as a pinhole model for the left camera plus a
// horizontal baseline in metres. Camera frame: x right, y down, z forward (rectified left camera).
// Disparity d = u_left - u_right = fx * baseline / Z.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>

namespace furrow {

struct StereoCamera {
  double fx = 0.0;          ///< focal length along x, pixels
  double fy = 0.0;          ///< focal length along y, pixels
  double cx = 0.0;          ///< principal point x, pixels
  double cy = 0.0;          ///< principal point y, pixels
  double baseline_m = 0.0;  ///< distance between the two optical centres, metres (> 0)
  int width = 0;            ///< image width, pixels
  int height = 0;           ///< image height, pixels

  /// Empty string when valid, else the reason (non-positive focal, baseline or size, NaN...,
  /// or an implausible calibration: see Plausibility()).
  std::string Validate() const;
  /// Empty string when the calibration is one a real rig could have: at most kMaxImageSidePx a
  /// side, a horizontal field of view of kMinFovDeg..kMaxFovDeg, fy/fx within kMaxAspect, the
  /// principal point at most half an image outside it, a baseline of kMinBaselineM..kMaxBaselineM.
  std::string Plausibility() const;
  static constexpr int kMaxImageSidePx = 20000;
  static constexpr double kMinFovDeg = 1.0, kMaxFovDeg = 175.0, kMaxAspect = 5.0;
  static constexpr double kMinBaselineM = 1e-3, kMaxBaselineM = 100.0;
  /// fx * baseline, pixel-metres.
  double Bf() const { return fx * baseline_m; }
  /// Pixel of a point in the left camera frame; nullopt when Z <= 0.
  std::optional<Eigen::Vector2d> Project(const Eigen::Vector3d& p_c) const;
  /// Pixel in the right image (same row in a rectified pair).
  std::optional<Eigen::Vector2d> ProjectRight(const Eigen::Vector3d& p_c) const;
  /// Point in the left camera frame from a left pixel and a disparity (> 0) in pixels.
  std::optional<Eigen::Vector3d> BackProject(const Eigen::Vector2d& uv, double disparity) const;
  /// Point at a known depth Z along the ray of pixel uv.
  Eigen::Vector3d BackProjectDepth(const Eigen::Vector2d& uv, double depth) const;
  /// Z = fx * b / d; nullopt for d <= 0.
  std::optional<double> DepthFromDisparity(double disparity) const;
  double DisparityFromDepth(double depth) const { return Bf() / depth; }
  bool InImage(const Eigen::Vector2d& uv, double border = 0.0) const;
  /// Intrinsic matrix K of the rectified left camera.
  Eigen::Matrix3d K() const;
  /// Same camera with every pixel quantity scaled by s (for image resizing).
  StereoCamera Scaled(double s) const;
};

}  // namespace furrow
