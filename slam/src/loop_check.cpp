// The odometry check of a loop (loop_check.hpp).
#include "furrow/slam/loop_check.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <string>

#include "furrow/core/errors.hpp"

namespace furrow::slam {
Matrix6d CovarianceOf(const Matrix6d& information) {
  const Matrix6d sym = 0.5 * (information + information.transpose());
  Eigen::SelfAdjointEigenSolver<Matrix6d> eig(sym);
  Vector6d values = eig.eigenvalues();
  const double floor = std::max(1e-300, 1e-12 * values.maxCoeff());
  for (int i = 0; i < 6; ++i)
    values(i) = 1.0 / std::max(values(i), floor);
  return eig.eigenvectors() * values.asDiagonal() * eig.eigenvectors().transpose();
}

std::pair<Pose, Matrix6d> ComposeOdometry(
    const std::vector<std::optional<frontend::OdometryEdge>>& edges, std::int64_t m,
    std::int64_t q) {
  FURROW_CHECK(m >= 0 && m <= q && q < static_cast<std::int64_t>(edges.size()),
               "odometry chain out of range");
  Pose T = Pose::Identity();
  Matrix6d cov = Matrix6d::Zero();
  for (std::int64_t k = m + 1; k <= q; ++k) {
    const std::optional<frontend::OdometryEdge>& e = edges[static_cast<std::size_t>(k)];
    FURROW_CHECK(e.has_value(), "odometry chain broken at keyframe " + std::to_string(k));
    // T' = T * E with delta = (dp, dtheta) as in keyframe.hpp: dp' = dp + R dp_E - R [t_E]x
    // dtheta, dtheta' = R_E^T dtheta + dtheta_E.
    const Eigen::Matrix3d R = T.rotation();
    const Eigen::Matrix3d R_e = e->T_prev_cur.rotation();
    Matrix6d J1 = Matrix6d::Identity();
    J1.block<3, 3>(0, 3) = -R * Hat(e->T_prev_cur.translation());
    J1.block<3, 3>(3, 3) = R_e.transpose();
    Matrix6d J2 = Matrix6d::Identity();
    J2.block<3, 3>(0, 0) = R;
    cov = J1 * cov * J1.transpose() + J2 * CovarianceOf(e->information) * J2.transpose();
    T = T * e->T_prev_cur;
  }
  return {T, cov};
}

LoopCheck CheckLoopWithOdometry(const std::vector<std::optional<frontend::OdometryEdge>>& edges,
                                std::int64_t m, std::int64_t q, const Pose& T_m_q,
                                const Matrix6d& information, const PipelineConfig& config) {
  const auto [T_odo, cov_odo] = ComposeOdometry(edges, m, q);
  LoopCheck out;
  const Vector6d e = frontend::TangentError(T_odo, T_m_q);
  out.correction_m = e.head<3>().norm();
  out.correction_deg = e.tail<3>().norm() * 180.0 / M_PI;
  for (std::int64_t k = m + 1; k <= q; ++k)
    out.path_m += edges[static_cast<std::size_t>(k)]->T_prev_cur.translation().norm();
  out.error = e;
  out.covariance = cov_odo + CovarianceOf(information);
  out.chi2 = DriftChi2(out, config.drift_allowance_pct, config.drift_allowance_deg_per_100m);
  return out;
}

double DriftChi2(const LoopCheck& check, double pct, double deg_per_100m) {
  const double sigma_t = pct / 100.0 * check.path_m;
  const double sigma_r = deg_per_100m * M_PI / 180.0 * check.path_m / 100.0;
  Matrix6d S = check.covariance;
  S.diagonal().head<3>().array() += sigma_t * sigma_t;
  S.diagonal().tail<3>().array() += sigma_r * sigma_r;
  return check.error.dot(S.ldlt().solve(check.error));
}

}  // namespace furrow::slam
