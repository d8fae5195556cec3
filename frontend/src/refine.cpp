// Gauss-Newton on T_m_c = (R, t) with the update R <- R Exp(dtheta), t <- t + dp (keyframe.hpp).
// Residual of one observation: e = pi(p_c) - z with p_c = R^T (p_m - t) and pi the stereo
// projection. First-order effect of delta on p_c:  dp_c = -R^T dp + [p_c]x dtheta,  so
// J = J_pi [ -R^T | [p_c]x ]. Each residual is weighted by W = (Cov(z) + J_pi R^T Cov(p_m) R
// J_pi^T)^-1, fixed within a round; a Huber kernel on sqrt(e^T W e) in all rounds but the last.
#include "furrow/frontend/refine.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <cmath>

namespace furrow::frontend {
namespace {

using Matrix36 = Eigen::Matrix<double, 3, 6>;

struct Linearised {
  bool valid = false;  ///< point in front of the camera
  Eigen::Vector3d e = Eigen::Vector3d::Zero();
  Matrix36 J = Matrix36::Zero();
};

Linearised Linearise(const StereoCamera& camera, const Eigen::Matrix3d& R_c_m,
                     const Eigen::Vector3d& t_m_c, const StereoObservation& obs) {
  Linearised lin;
  const Eigen::Vector3d p_c = R_c_m * (obs.p_m - t_m_c);
  if (!(p_c.z() > 1e-6)) return lin;
  const Eigen::Matrix3d J_pi = ProjectStereoJacobian(camera, p_c);
  lin.valid = true;
  lin.e = ProjectStereo(camera, p_c) - obs.z;
  lin.J.leftCols<3>() = -J_pi * R_c_m;
  lin.J.rightCols<3>() = J_pi * Hat(p_c);
  return lin;
}

/// W of every observation at the pose T_m_c.
std::vector<Eigen::Matrix3d> Weights(const std::vector<StereoObservation>& observations,
                                     const Pose& T_m_c, const StereoCamera& camera) {
  const Eigen::Matrix3d R_c_m = T_m_c.rotation().transpose();
  std::vector<Eigen::Matrix3d> weights(observations.size(), Eigen::Matrix3d::Identity());
  for (std::size_t i = 0; i < observations.size(); ++i) {
    const StereoObservation& obs = observations[i];
    const Eigen::Vector3d p_c = R_c_m * (obs.p_m - T_m_c.translation());
    Eigen::Matrix3d cov = obs.cov_z;
    if (p_c.z() > 1e-6 && !obs.cov_p_m.isZero()) {
      const Eigen::Matrix3d A = ProjectStereoJacobian(camera, p_c) * R_c_m;
      cov += A * obs.cov_p_m * A.transpose();
    }
    weights[i] = cov.inverse();
  }
  return weights;
}

double Chi2(const Linearised& lin, const Eigen::Matrix3d& W) {
  return lin.e.dot(W * lin.e);
}

/// Gauss-Newton iterations on the inliers; returns the number done.
int GaussNewton(const std::vector<StereoObservation>& observations,
                const std::vector<Eigen::Matrix3d>& weights, const std::vector<bool>& inlier,
                const StereoCamera& camera, bool robust, const RefineOptions& options,
                Pose* T_m_c) {
  int done = 0;
  for (; done < options.iterations; ++done) {
    const Eigen::Matrix3d R_c_m = T_m_c->rotation().transpose();
    Matrix6d H = Matrix6d::Zero();
    Vector6d g = Vector6d::Zero();
    for (std::size_t i = 0; i < observations.size(); ++i) {
      if (!inlier[i]) continue;
      const Linearised lin = Linearise(camera, R_c_m, T_m_c->translation(), observations[i]);
      if (!lin.valid) continue;
      double w = 1.0;
      const double norm = std::sqrt(Chi2(lin, weights[i]));
      if (robust && norm > options.huber_delta) w = options.huber_delta / norm;
      const Eigen::Matrix<double, 6, 3> JtW = lin.J.transpose() * weights[i];
      H.noalias() += w * JtW * lin.J;
      g.noalias() += w * JtW * lin.e;
    }
    const Vector6d step = -H.ldlt().solve(g);
    if (!step.allFinite()) break;
    *T_m_c =
        Pose(T_m_c->quaternion() * ExpSO3(step.tail<3>()), T_m_c->translation() + step.head<3>());
    if (step.norm() < 1e-10) {
      ++done;
      break;
    }
  }
  return done;
}

/// Marks observations with chi2 <= max_chi2 as inliers; returns their count.
int Classify(const std::vector<StereoObservation>& observations,
             const std::vector<Eigen::Matrix3d>& weights, const StereoCamera& camera,
             const Pose& T_m_c, double max_chi2, std::vector<bool>* inlier) {
  const Eigen::Matrix3d R_c_m = T_m_c.rotation().transpose();
  int count = 0;
  for (std::size_t i = 0; i < observations.size(); ++i) {
    const Linearised lin = Linearise(camera, R_c_m, T_m_c.translation(), observations[i]);
    (*inlier)[i] = lin.valid && Chi2(lin, weights[i]) <= max_chi2;
    count += (*inlier)[i] ? 1 : 0;
  }
  return count;
}

/// Information and RMS over the inliers at the final pose.
void Summarise(const std::vector<StereoObservation>& observations, const StereoCamera& camera,
               RefineResult* result) {
  const std::vector<Eigen::Matrix3d> weights = Weights(observations, result->T_m_c, camera);
  const Eigen::Matrix3d R_c_m = result->T_m_c.rotation().transpose();
  double sum_sq = 0.0;
  result->information.setZero();
  for (std::size_t i = 0; i < observations.size(); ++i) {
    if (!result->inlier[i]) continue;
    const Linearised lin = Linearise(camera, R_c_m, result->T_m_c.translation(), observations[i]);
    result->information.noalias() += lin.J.transpose() * weights[i] * lin.J;
    sum_sq += lin.e.squaredNorm();
  }
  result->information = 0.5 * (result->information + result->information.transpose());
  if (result->inliers > 0) result->rms_px = std::sqrt(sum_sq / (3.0 * result->inliers));
}

}  // namespace

Eigen::Vector3d ProjectStereo(const StereoCamera& camera, const Eigen::Vector3d& p_c) {
  const double iz = 1.0 / p_c.z();
  const double u = camera.fx * p_c.x() * iz + camera.cx;
  return {u, camera.fy * p_c.y() * iz + camera.cy, u - camera.Bf() * iz};
}

Eigen::Matrix3d ProjectStereoJacobian(const StereoCamera& camera, const Eigen::Vector3d& p_c) {
  const double iz = 1.0 / p_c.z(), iz2 = iz * iz;
  Eigen::Matrix3d J;
  J << camera.fx * iz, 0.0, -camera.fx * p_c.x() * iz2,  //
      0.0, camera.fy * iz, -camera.fy * p_c.y() * iz2,   //
      camera.fx * iz, 0.0, -camera.fx * (p_c.x() - camera.baseline_m) * iz2;
  return J;
}

Eigen::Matrix3d StereoMeasurementCovariance(double sigma_uv, double sigma_disparity) {
  const double a = sigma_uv * sigma_uv;
  Eigen::Matrix3d cov;
  cov << a, 0.0, a,  //
      0.0, a, 0.0,   //
      a, 0.0, a + sigma_disparity * sigma_disparity;
  return cov;
}

Eigen::Matrix3d StereoPointCovariance(const StereoCamera& camera, const Eigen::Vector3d& p_c,
                                      const Eigen::Matrix3d& cov_z) {
  const Eigen::Matrix3d J_inv = ProjectStereoJacobian(camera, p_c).inverse();
  return J_inv * cov_z * J_inv.transpose();
}

RefineResult RefineStereoPose(const std::vector<StereoObservation>& observations,
                              const Pose& T_m_c_initial, const StereoCamera& camera,
                              const RefineOptions& options) {
  RefineResult result;
  result.T_m_c = T_m_c_initial;
  result.inlier.assign(observations.size(), true);
  result.inliers = static_cast<int>(observations.size());
  for (int round = 0; round < options.rounds && result.inliers >= 3; ++round) {
    const std::vector<Eigen::Matrix3d> weights = Weights(observations, result.T_m_c, camera);
    const bool robust = round + 1 < options.rounds;
    result.iterations +=
        GaussNewton(observations, weights, result.inlier, camera, robust, options, &result.T_m_c);
    result.inliers =
        Classify(observations, weights, camera, result.T_m_c, options.outlier_chi2, &result.inlier);
  }
  Summarise(observations, camera, &result);
  return result;
}

}  // namespace furrow::frontend
