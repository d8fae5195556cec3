// Aligns an estimated trajectory to its reference before absolute errors are measured:
// p_ref = scale * R * p_est + t, applied to whole poses as T_ref_est * T_est_c with the
// translation scaled. Umeyama's closed form (1991) on positions gives SE(3) and Sim(3); "origin"
// maps the first estimated pose onto the first reference pose; "posyaw" is the 4-DoF alignment
// of ground vehicles (translation + rotation about the up axis).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "furrow/core/enum_names.hpp"
#include "furrow/core/trajectory.hpp"

namespace furrow::eval {

enum class AlignmentMode { kNone, kSe3, kSim3, kOrigin, kPosYaw };
/// The modes' names in reports and on the command line (--align).
inline constexpr EnumName<AlignmentMode> kAlignmentModeNames[] = {
    {AlignmentMode::kNone, "none"},
    {AlignmentMode::kSe3, "se3"},
    {AlignmentMode::kSim3, "sim3"},
    {AlignmentMode::kOrigin, "origin"},
    {AlignmentMode::kPosYaw, "posyaw"}};
std::string AlignmentModeName(AlignmentMode mode);  ///< its name in kAlignmentModeNames

/// A similarity transform from the estimate's world to the reference's world.
struct Alignment {
  AlignmentMode mode = AlignmentMode::kNone;
  Pose T_ref_est;      ///< rotation and translation
  double scale = 1.0;  ///< 1 unless mode is kSim3
};

/// Umeyama's least-squares similarity p_ref ~ scale * R * p_est + t (scale fixed to 1 unless
/// with_scale). std::nullopt when fewer than 2 points or the estimate's points all coincide.
std::optional<Alignment> Umeyama(const std::vector<Eigen::Vector3d>& p_est,
                                 const std::vector<Eigen::Vector3d>& p_ref, bool with_scale);
/// Least-squares rotation about `up` (unit) plus translation; std::nullopt when fewer than 2
/// points.
std::optional<Alignment> AlignPositionYaw(const std::vector<Eigen::Vector3d>& p_est,
                                          const std::vector<Eigen::Vector3d>& p_ref,
                                          const Eigen::Vector3d& up);

/// Computes the alignment of `mode` between associated poses (ref[i] <-> est[i]).
std::optional<Alignment> Align(const Trajectory& ref, const Trajectory& est, AlignmentMode mode,
                               const Eigen::Vector3d& up = Eigen::Vector3d::UnitZ());
/// The pose T_w_c of the estimate expressed in the reference world.
Pose ApplyAlignment(const Alignment& alignment, const Pose& T_est_c);
Trajectory ApplyAlignment(const Alignment& alignment, const Trajectory& est);

}  // namespace furrow::eval
