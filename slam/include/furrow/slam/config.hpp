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
  // Loop acceptance (loop_consistency.hpp has the decision rule). Two loops are consistent when
  // the cycle they form with the odometry between their match keyframes and between their query
  // keyframes closes: squared Mahalanobis distance under both loops' covariances, the odometry
  // stretches' propagated covariance and the drift allowance below over each stretch's path.
  double consistency_chi2 = 22.46;     ///< pairwise cycle bound (chi-square, 6 dof, 99.9 %)
  double consistency_drift_pct = 3.0;  ///< cycle: translation sigma, % of each stretch's path
  double consistency_drift_deg_per_100m = 8.0;  ///< cycle: rotation sigma per 100 m of stretch
  // Odometry evidence: the correction a kept loop implies vs the odometry composed between its
  // keyframes (one segment only), under the odometry + loop covariance and a drift allowance of
  // max(the minimum below, drift_inflation x the drift rate the kept loops imply) over the path.
  // It breaks ties between competing consistent sets and rejects a kept loop far off the drift
  // its own set shows; it never rejects a set for disagreeing with drifted odometry.
  double odometry_chi2 = 22.46;               ///< evidence bound (chi-square, 6 dof, 99.9 %)
  double drift_allowance_pct = 0.5;           ///< minimum translation sigma, % of the path
  double drift_allowance_deg_per_100m = 0.5;  ///< minimum rotation sigma per 100 m of path
  double drift_inflation = 3.0;  ///< the observed drift rate (median of the kept loops) times this
  int max_clique_expansions = 100;  ///< clique search budget per new loop (branch-and-bound nodes)
  // Robustness experiment (`furrow run --inject-false-loops`): for this fraction of the verified
  // loops, the pipeline also receives an aliased copy, the same keyframes with T_m_q displaced
  // false_loop_offset_m along the match camera's x axis (one crop row), the side chosen per
  // revisit event (alternating), so that the false loops of one event agree with each other.
  double inject_false_loops = 0.0;    ///< fraction of verified loops given an aliased twin, 0..1
  double false_loop_offset_m = 0.75;  ///< sideways displacement of an injected loop, m
  double revisit_gap_s = 5.0;    ///< a verified loop this much later than the last starts an event
  double verdict_rel = 0.02;     ///< ledger: a loop is helpful (harmful) when it lowers (raises)
                                 ///< the ATE by more than this fraction of the ATE without it
  double verdict_abs_m = 0.005;  ///< ... and by more than this, metres
};
/// Keys of section pipeline.
std::vector<Field<PipelineConfig>> PipelineFields();

}  // namespace furrow::slam
