// The pipeline's config keys: YAML key, member, unit, valid range and one-line doc of each
// field of PipelineConfig (furrow/slam/config.hpp; its defaults are the struct's own).
#include "furrow/slam/config.hpp"

namespace furrow::slam {

std::vector<Field<PipelineConfig>> PipelineFields() {
  using C = PipelineConfig;
  return {
      FlagField("loops", &C::loops, "detect and close loops (false: odometry only, --no-loops)"),
      NumberField("consistency_chi2", &C::consistency_chi2, "-", Range::Positive(),
                  "two loops are consistent when their cycle with the odometry is within this "
                  "chi-square (6 dof)"),
      NumberField("consistency_drift_pct", &C::consistency_drift_pct, "%", Range::AtLeast(0.0),
                  "cycle test: translation drift sigma, % of each odometry stretch's path"),
      NumberField("consistency_drift_deg_per_100m", &C::consistency_drift_deg_per_100m, "deg/100 m",
                  Range::AtLeast(0.0),
                  "cycle test: rotation drift sigma per 100 m of each odometry stretch"),
      NumberField("odometry_chi2", &C::odometry_chi2, "-", Range::Positive(),
                  "odometry evidence: a kept loop's correction vs the odometry is an outlier above "
                  "this chi-square (6 dof), with the drift-adaptive allowance"),
      NumberField("drift_allowance_pct", &C::drift_allowance_pct, "%", Range::AtLeast(0.0),
                  "odometry evidence: minimum translation drift sigma, % of the path"),
      NumberField("drift_allowance_deg_per_100m", &C::drift_allowance_deg_per_100m, "deg/100 m",
                  Range::AtLeast(0.0),
                  "odometry evidence: minimum rotation drift sigma per 100 m of path"),
      NumberField("drift_inflation", &C::drift_inflation, "-", Range::AtLeast(1.0),
                  "odometry evidence: allowance = this times the drift rate the kept loops imply"),
      NumberField("max_clique_expansions", &C::max_clique_expansions, "-", Range::Closed(1, 1e7),
                  "consistent-set search: branch-and-bound nodes per new loop at most"),
      NumberField("inject_false_loops", &C::inject_false_loops, "-", Range::Closed(0.0, 1.0),
                  "experiment: fraction of verified loops given an aliased twin (0: off)"),
      NumberField("false_loop_offset_m", &C::false_loop_offset_m, "m", Range::Positive(),
                  "experiment: sideways displacement of an injected loop (one crop row)"),
      NumberField("revisit_gap_s", &C::revisit_gap_s, "s", Range::Positive(),
                  "a verified loop this much later than the previous one starts a revisit event"),
      NumberField("verdict_rel", &C::verdict_rel, "-", Range::AtLeast(0.0),
                  "ledger: helpful/harmful when the ATE changes by more than this fraction"),
      NumberField("verdict_abs_m", &C::verdict_abs_m, "m", Range::AtLeast(0.0),
                  "ledger: ... and by more than this"),
  };
}

}  // namespace furrow::slam
