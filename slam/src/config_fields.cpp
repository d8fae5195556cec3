// The pipeline's config keys: YAML key, member, unit, valid range and one-line doc of each
// field of PipelineConfig (furrow/slam/config.hpp; its defaults are the struct's own).
#include "furrow/slam/config.hpp"

namespace furrow::slam {

std::vector<Field<PipelineConfig>> PipelineFields() {
  using C = PipelineConfig;
  return {
      FlagField("loops", &C::loops, "detect and close loops (false: odometry only, --no-loops)"),
      NumberField("loop_chi2", &C::loop_chi2, "-", Range::Positive(),
                  "reject a loop whose correction vs the odometry exceeds this chi-square (6 dof)"),
      NumberField("drift_allowance_pct", &C::drift_allowance_pct, "%", Range::AtLeast(0.0),
                  "odometry check: translation drift sigma, % of the path between the keyframes"),
      NumberField("drift_allowance_deg_per_100m", &C::drift_allowance_deg_per_100m, "deg/100 m",
                  Range::AtLeast(0.0), "odometry check: rotation drift sigma per 100 m of path"),
      NumberField("verdict_rel", &C::verdict_rel, "-", Range::AtLeast(0.0),
                  "ledger: helpful/harmful when the ATE changes by more than this fraction"),
      NumberField("verdict_abs_m", &C::verdict_abs_m, "m", Range::AtLeast(0.0),
                  "ledger: ... and by more than this"),
  };
}

}  // namespace furrow::slam
