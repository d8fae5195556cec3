// Config of the system (YAML section `pipeline`): which loops reach the graph and how the ledger
// judges each. Plain data with inline defaults; config/ fills it from YAML. Its YAML keys (key,
// unit, range, one-line doc) are declared once, by PipelineFields(), defined in
// slam/src/config_fields.cpp.
#pragma once

#include <vector>

#include "furrow/core/config_fields.hpp"

namespace furrow::slam {

/// The pipeline (YAML section `pipeline`): which loops reach the graph and how each is judged.
struct PipelineConfig {
  bool loops = true;  ///< detect and close loops (false: odometry only, like --no-loops)
  /// A loop within one tracking segment is rejected when the correction it implies, compared
  /// with the odometry between its keyframes, has a squared Mahalanobis distance above this
  /// (chi-square, 6 dof: 22.46 is the 99.9 % quantile). Its covariance: the accumulated odometry
  /// covariance, plus the drift allowance below over the path between the two keyframes (the
  /// frontend's errors are correlated over time, so the propagated covariance alone is too
  /// small for long loops), plus the loop's own.
  double loop_chi2 = 22.46;
  double drift_allowance_pct = 0.5;  ///< translation sigma, % of the path between the keyframes
  double drift_allowance_deg_per_100m = 0.5;  ///< rotation sigma per 100 m of that path
  double verdict_rel = 0.02;     ///< ledger: a loop is helpful (harmful) when it lowers (raises)
                                 ///< the ATE by more than this fraction of the ATE without it
  double verdict_abs_m = 0.005;  ///< ... and by more than this, metres
};
/// Keys of section pipeline.
std::vector<Field<PipelineConfig>> PipelineFields();

}  // namespace furrow::slam
