// Loop gating of the pipeline: a verified loop T_m_q between keyframes m and q of one tracking
// segment is checked against the odometry composed between them, with that odometry's
// covariance (propagated to first order from the edges' information), a drift allowance over the
// path (PipelineConfig) and the loop's own covariance: evidence for the loop decision of
// loop_consistency.hpp, never a veto on its own. Pure functions, no state.
#pragma once

#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include "furrow/core/pose.hpp"
#include "furrow/frontend/keyframe.hpp"
#include "furrow/slam/config.hpp"

namespace furrow::slam {

/// Inverse of a symmetric positive (semi-)definite information matrix; eigenvalues are floored
/// at 1e-12 of the largest so that a rank-deficient one gives a large, finite covariance.
Matrix6d CovarianceOf(const Matrix6d& information);

/// Covariance of the composed odometry T_m_q from keyframe m to keyframe q of one segment (the
/// edges' covariances propagated to first order in the tangent of frontend/keyframe.hpp).
/// `edges[k]` is the edge into keyframe k. Returns the composed pose and its covariance.
std::pair<Pose, Matrix6d> ComposeOdometry(
    const std::vector<std::optional<frontend::OdometryEdge>>& edges, std::int64_t m,
    std::int64_t q);

/// The odometry check of a loop T_m_q (with its information) between keyframes m < q of one
/// segment: the correction delta = TangentError(composed odometry, T_m_q) and its squared
/// Mahalanobis distance under the odometry covariance + drift allowance (PipelineConfig) + the
/// loop's covariance.
struct LoopCheck {
  double chi2 = 0.0;                       ///< with the config's minimum drift allowance
  Vector6d error = Vector6d::Zero();       ///< delta, the correction
  Matrix6d covariance = Matrix6d::Zero();  ///< odometry + loop, without the drift allowance
  double correction_m = 0.0, correction_deg = 0.0;
  double path_m = 0.0;  ///< odometry path length between the two keyframes
};
LoopCheck CheckLoopWithOdometry(const std::vector<std::optional<frontend::OdometryEdge>>& edges,
                                std::int64_t m, std::int64_t q, const Pose& T_m_q,
                                const Matrix6d& information, const PipelineConfig& config);

/// The check's chi-square with a drift allowance of sigma_t = pct % and sigma_r = deg_per_100m
/// over its path.
double DriftChi2(const LoopCheck& check, double pct, double deg_per_100m);

}  // namespace furrow::slam
