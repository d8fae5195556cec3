#include "furrow/eval/alignment.hpp"

#include <Eigen/SVD>
#include <cmath>

namespace furrow::eval {
namespace {

Eigen::Vector3d Mean(const std::vector<Eigen::Vector3d>& points) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : points)
    sum += p;
  return sum / static_cast<double>(points.size());
}

std::vector<Eigen::Vector3d> Positions(const Trajectory& trajectory) {
  std::vector<Eigen::Vector3d> positions;
  positions.reserve(trajectory.size());
  for (const StampedPose& p : trajectory)
    positions.push_back(p.pose.translation());
  return positions;
}

}  // namespace

std::string AlignmentModeName(AlignmentMode mode) {
  return NameOf(kAlignmentModeNames, mode);
}

// Umeyama, "Least-squares estimation of transformation parameters between two point patterns",
// PAMI 1991: with Sigma = 1/n sum (y - mu_y)(x - mu_x)^T = U D V^T, eq. (40)-(42) give
// R = U S V^T (S = diag(1, 1, -1) when det(U) det(V) < 0), c = tr(D S) / sigma_x^2,
// t = mu_y - c R mu_x. Here x are the estimate's points and y the reference's.
std::optional<Alignment> Umeyama(const std::vector<Eigen::Vector3d>& p_est,
                                 const std::vector<Eigen::Vector3d>& p_ref, bool with_scale) {
  const std::size_t n = p_est.size();
  if (n < 2 || p_ref.size() != n) return std::nullopt;
  const Eigen::Vector3d mu_x = Mean(p_est), mu_y = Mean(p_ref);
  double sigma2_x = 0.0;
  Eigen::Matrix3d sigma_xy = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d dx = p_est[i] - mu_x;
    sigma2_x += dx.squaredNorm();
    sigma_xy += (p_ref[i] - mu_y) * dx.transpose();
  }
  sigma2_x /= static_cast<double>(n);
  sigma_xy /= static_cast<double>(n);
  if (!(sigma2_x > 0.0)) return std::nullopt;
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(sigma_xy, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Vector3d s = Eigen::Vector3d::Ones();
  if (svd.matrixU().determinant() * svd.matrixV().determinant() < 0.0) s(2) = -1.0;
  const Eigen::Matrix3d R = svd.matrixU() * s.asDiagonal() * svd.matrixV().transpose();
  Alignment alignment;
  alignment.mode = with_scale ? AlignmentMode::kSim3 : AlignmentMode::kSe3;
  alignment.scale = with_scale ? svd.singularValues().dot(s) / sigma2_x : 1.0;
  alignment.T_ref_est = Pose(R, mu_y - alignment.scale * R * mu_x);
  return alignment;
}

// Rotation about the unit axis a by theta maximises sum dy . R(theta) dx for centred points:
// with dx_p the part of dx orthogonal to a, R dx = cos(theta) dx_p + sin(theta) a x dx_p + (a.dx)
// a, so theta = atan2(sum a . (dx x dy), sum dx_p . dy).
std::optional<Alignment> AlignPositionYaw(const std::vector<Eigen::Vector3d>& p_est,
                                          const std::vector<Eigen::Vector3d>& p_ref,
                                          const Eigen::Vector3d& up) {
  const std::size_t n = p_est.size();
  if (n < 2 || p_ref.size() != n || !(up.norm() > 0.0)) return std::nullopt;
  const Eigen::Vector3d a = up.normalized();
  const Eigen::Vector3d mu_x = Mean(p_est), mu_y = Mean(p_ref);
  double cos_sum = 0.0, sin_sum = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d dx = p_est[i] - mu_x, dy = p_ref[i] - mu_y;
    cos_sum += (dx - a * a.dot(dx)).dot(dy);
    sin_sum += a.dot(dx.cross(dy));
  }
  const Eigen::Matrix3d R = Eigen::AngleAxisd(std::atan2(sin_sum, cos_sum), a).toRotationMatrix();
  Alignment alignment;
  alignment.mode = AlignmentMode::kPosYaw;
  alignment.T_ref_est = Pose(R, mu_y - R * mu_x);
  return alignment;
}

std::optional<Alignment> Align(const Trajectory& ref, const Trajectory& est, AlignmentMode mode,
                               const Eigen::Vector3d& up) {
  if (ref.empty() || ref.size() != est.size()) return std::nullopt;
  switch (mode) {
    case AlignmentMode::kNone:
      return Alignment{};
    case AlignmentMode::kSe3:
    case AlignmentMode::kSim3:
      return Umeyama(Positions(est), Positions(ref), mode == AlignmentMode::kSim3);
    case AlignmentMode::kOrigin:
      return Alignment{mode, ref.front().pose * est.front().pose.Inverse(), 1.0};
    case AlignmentMode::kPosYaw:
      return AlignPositionYaw(Positions(est), Positions(ref), up);
  }
  return std::nullopt;
}

Pose ApplyAlignment(const Alignment& alignment, const Pose& T_est_c) {
  const Pose& T = alignment.T_ref_est;
  return Pose(T.quaternion() * T_est_c.quaternion(),
              alignment.scale * (T.quaternion() * T_est_c.translation()) + T.translation());
}

Trajectory ApplyAlignment(const Alignment& alignment, const Trajectory& est) {
  Trajectory aligned;
  aligned.reserve(est.size());
  for (const StampedPose& p : est)
    aligned.push_back({p.t_s, ApplyAlignment(alignment, p.pose)});
  return aligned;
}

}  // namespace furrow::eval
