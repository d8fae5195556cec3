// Config structs of apps/ (dataset readers, the pipeline of `furrow run`). Plain data with inline
// defaults; filled from YAML by config/ only. Header-only so that config/ can fill it without
// depending on apps/.
#pragma once

#include <string>

namespace furrow::apps {

struct DatasetConfig {
  double max_pair_dt_s = 0.002;  ///< EuRoC, bags: largest left/right stamp difference to pair, s
  double rectify_alpha =
      0.0;  ///< EuRoC: stereoRectify free scaling (0 crops to valid pixels, 1 keeps all)
  double gt_max_dt_s =
      0.02;  ///< ground truth: largest gap to interpolate a pose at a frame stamp, seconds
  /// Bags: the same for ground truth from a topic (GNSS gives 1-10 Hz), seconds.
  double bag_gt_max_dt_s = 0.25;
  /// Bags: NavSatFix fixes with a lower status are left out (-1 no fix, 0 fix, 1 SBAS, 2 GBAS).
  int gnss_min_status = 0;
};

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

}  // namespace furrow::apps
