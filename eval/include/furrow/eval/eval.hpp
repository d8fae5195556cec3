// furrow::eval: measures an estimated trajectory against a reference, as the field's tools do.
// In: two trajectories of stamped poses T_w_c (each in its own world frame) and an EvalConfig.
// Steps: associate (stamps, or index for KITTI files), align the estimate to the reference, then
// ATE and RPE (evo's definitions) and the KITTI devkit drift. Out: EvalResult, which records
// the alignment used. Nothing here reads files: callers read and validate them.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "furrow/eval/alignment.hpp"
#include "furrow/eval/association.hpp"
#include "furrow/eval/kitti_drift.hpp"
#include "furrow/eval/metrics.hpp"

namespace furrow::eval {

enum class AssociationMode { kTime, kIndex };

struct EvalConfig {
  AssociationMode association = AssociationMode::kTime;  ///< kIndex for files without stamps
  AssociationConfig time;                                ///< max_dt_s, offset_s (kTime only)
  AlignmentMode alignment = AlignmentMode::kSe3;         ///< applied before ATE and RPE
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();         ///< yaw axis of kPosYaw, ref world
  RpeConfig rpe;                                         ///< delta 1 frame, consecutive pairs
  KittiDriftConfig kitti;                                ///< devkit lengths and step
  /// The reference has positions only (GNSS; its rotations are placeholders): the rotation
  /// errors, RPE and KITTI drift, which need its orientation, are not computed (count 0, NaN,
  /// kitti absent), and origin alignment, which aligns by the first pose, is refused.
  bool position_only = false;
};

/// One associated pose's absolute error, for plots over time.
struct ErrorSample {
  double t_s = 0.0;      ///< reference stamp
  double trans_m = 0.0;  ///< |p_est - p_ref| after alignment
  double rot_deg = 0.0;  ///< rotation angle of T_ref^-1 T_est
};

struct EvalResult {
  bool valid = false;  ///< false: too few associated poses or degenerate alignment, see reason
  std::string reason;
  std::size_t matched = 0;
  std::size_t ref_dropped = 0, est_dropped = 0;
  Alignment alignment;
  ErrorStats ate;          ///< translation, m
  ErrorStats ate_rot_deg;  ///< rotation, deg
  RpeConfig rpe_config;
  RpeResult rpe;
  /// Devkit drift of est_aligned against ref_matched; absent when no segment fits. Equal to the
  /// devkit's on raw poses for every rigid alignment; with kSim3, of the scale-corrected estimate.
  std::optional<KittiDrift> kitti;
  double ref_length_m = 0.0, est_length_m = 0.0;  ///< over the associated poses (est aligned)
  double duration_s = 0.0;                        ///< reference stamps, first to last match
  std::vector<ErrorSample> errors;                ///< per associated pose, in reference time order
  Trajectory ref_matched;                         ///< associated reference poses
  Trajectory est_aligned;  ///< associated estimated poses in the reference world
};

EvalResult Evaluate(const Trajectory& ref, const Trajectory& est, const EvalConfig& config = {});

}  // namespace furrow::eval
