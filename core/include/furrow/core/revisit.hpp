// When a camera revisits a place: the one predicate behind the simulator's revisit count
// (sim::CountRevisits) and the loop metrics' revisiting keyframes (eval::EvaluateLoops). A later
// pose b revisits an earlier pose a when their camera centres are closer than a radius and a is
// at least a gap older; the horizontal optical axes (camera z in the world x-y plane) then say
// whether the place is seen the same way, the opposite way, or across.
#pragma once

#include "furrow/core/pose.hpp"

namespace furrow {

struct RevisitCriteria {
  double radius_m = 2.0;             ///< camera centres closer than this, m
  double min_gap_s = 20.0;           ///< the earlier pose at least this much older, s
  double max_view_angle_deg = 30.0;  ///< optical axes within this of equal or of opposite, deg
  /// Distance in the world x-y plane only (the simulator's ground vehicle); else in 3D.
  bool horizontal = false;
};

enum class Revisit {
  kNone,         ///< too far apart, or too close in time
  kSameWay,      ///< optical axes within max_view_angle_deg
  kOppositeWay,  ///< within max_view_angle_deg of opposite
  kAcross,       ///< near and old enough, but seen from another direction (a crossing)
};

/// How the pose T_w_b at t_b_s revisits the pose T_w_a at t_a_s (a the earlier one).
Revisit ClassifyRevisit(double t_a_s, const Pose& T_w_a, double t_b_s, const Pose& T_w_b,
                        const RevisitCriteria& criteria);

}  // namespace furrow
