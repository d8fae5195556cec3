#include "furrow/core/revisit.hpp"

#include <cmath>

namespace furrow {

Revisit ClassifyRevisit(double t_a_s, const Pose& T_w_a, double t_b_s, const Pose& T_w_b,
                        const RevisitCriteria& criteria) {
  if (t_a_s > t_b_s - criteria.min_gap_s) return Revisit::kNone;
  const Eigen::Vector3d d = T_w_a.translation() - T_w_b.translation();
  const double distance = criteria.horizontal ? d.head<2>().norm() : d.norm();
  if (distance >= criteria.radius_m) return Revisit::kNone;
  const double cos_max = std::cos(criteria.max_view_angle_deg * M_PI / 180.0);
  const Eigen::Vector2d z_a = T_w_a.rotation().col(2).head<2>().normalized();
  const Eigen::Vector2d z_b = T_w_b.rotation().col(2).head<2>().normalized();
  const double c = z_a.dot(z_b);
  if (c >= cos_max) return Revisit::kSameWay;
  if (c <= -cos_max) return Revisit::kOppositeWay;
  return Revisit::kAcross;
}

}  // namespace furrow
