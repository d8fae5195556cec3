// Pose refinement by stereo reprojection error: Gauss-Newton with a Huber loss and rounds of
// chi-square outlier classification (as ORB-SLAM's PoseOptimization). Input: points p_m in a
// reference frame m, optionally uncertain (3x3 covariance, e.g. from the keyframe's stereo),
// measured as z = (u_left, v, u_right) by the current rectified pair; an initial T_m_c.
// Output: T_m_c, the inliers, and the 6x6 information J^T W J over the inliers, with
// W^-1 = Cov(z) + J_p Cov(p_m) J_p^T, in the tangent of keyframe.hpp (delta = (dp, dtheta),
// T = (R^ Exp(dtheta), t^ + dp)).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "furrow/core/pose.hpp"
#include "furrow/core/stereo_camera.hpp"

namespace furrow::frontend {

struct StereoObservation {
  Eigen::Vector3d p_m = Eigen::Vector3d::Zero();        ///< point in the reference frame, metres
  Eigen::Matrix3d cov_p_m = Eigen::Matrix3d::Zero();    ///< its covariance, m^2 (zero: exact)
  Eigen::Vector3d z = Eigen::Vector3d::Zero();          ///< measured (u_left, v, u_right), pixels
  Eigen::Matrix3d cov_z = Eigen::Matrix3d::Identity();  ///< covariance of z, pixels^2
};

/// The refinement's schedule (ORB-SLAM's PoseOptimization: 4 rounds of 10 iterations, 95 % cut).
/// Its callers fill it from their own config: the tracking from TrackingConfig, the loop
/// detector from loop::GeometryConfig.
struct RefineOptions {
  double outlier_chi2 = 7.815;  ///< chi-square (3 DoF, 95 %) above which a match is an outlier
  double huber_delta = 2.796;   ///< Huber threshold on the whitened residual norm (sqrt(chi2)),
                                ///< in every round but the last
  int rounds = 4;               ///< outlier classification rounds
  int iterations = 10;          ///< Gauss-Newton iterations per round at most
};

struct RefineResult {
  Pose T_m_c;                               ///< the current camera in the reference frame
  Matrix6d information = Matrix6d::Zero();  ///< of delta at T_m_c, inliers only
  std::vector<bool> inlier;                 ///< per observation
  int inliers = 0;
  double rms_px = 0.0;  ///< RMS of the inliers' residual components, pixels
  int iterations = 0;   ///< Gauss-Newton iterations over all rounds
};

RefineResult RefineStereoPose(const std::vector<StereoObservation>& observations,
                              const Pose& T_m_c_initial, const StereoCamera& camera,
                              const RefineOptions& options);

/// Stereo projection (u_left, v, u_right) of p_c; its 3x3 Jacobian d z / d p_c.
Eigen::Vector3d ProjectStereo(const StereoCamera& camera, const Eigen::Vector3d& p_c);
Eigen::Matrix3d ProjectStereoJacobian(const StereoCamera& camera, const Eigen::Vector3d& p_c);

/// Covariance of z = (u_left, v, u_right = u_left - d) when u_left and v have std. dev.
/// sigma_uv and the disparity d, measured independently, sigma_disparity (pixels).
Eigen::Matrix3d StereoMeasurementCovariance(double sigma_uv, double sigma_disparity);

/// Covariance of the triangulated point p_c = ProjectStereo^-1(z) for a measurement z with
/// covariance cov_z (first order).
Eigen::Matrix3d StereoPointCovariance(const StereoCamera& camera, const Eigen::Vector3d& p_c,
                                      const Eigen::Matrix3d& cov_z);

}  // namespace furrow::frontend
