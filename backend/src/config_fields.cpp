// The backend's config keys: YAML key, member, unit, valid range and one-line doc of each
// field of BackendConfig (furrow/backend/config.hpp; its defaults are the struct's own).
#include "furrow/backend/config.hpp"

namespace furrow::backend {

std::vector<Field<BackendConfig>> BackendFields() {
  using C = BackendConfig;
  return {
      ChoiceField("init", &C::init, kInitModeNames,
                  "initial estimate: chordal relaxation, or the graph's own poses"),
      ChoiceField("loop_loss", &C::loop_loss, kLossKindNames,
                  "robust loss on the loop edges that are kept"),
      NumberField("loop_loss_scale", &C::loop_loss_scale, "sigma", Range::Positive(),
                  "robust-loss scale in whitened residual units"),
      FlagField("reject_loops", &C::reject_loops,
                "decide per loop with GNC and a truncated quadratic"),
      NumberField("loop_chi2_3d", &C::loop_chi2_3d, "-", Range::Positive(),
                  "rejection threshold on a 3D loop's squared whitened residual"),
      NumberField("loop_chi2_2d", &C::loop_chi2_2d, "-", Range::Positive(),
                  "rejection threshold on a planar loop's squared whitened residual"),
      NumberField("gnc_mu_factor", &C::gnc_mu_factor, "-", Range::Closed(1.01, 100.0),
                  "GNC: growth of the non-convexity parameter per step"),
      NumberField("gnc_max_steps", &C::gnc_max_steps, "-", Range::Closed(1.0, 1e4),
                  "GNC: outer steps at most"),
      NumberField("gnc_step_iterations", &C::gnc_step_iterations, "-", Range::Closed(1.0, 1e4),
                  "GNC: Levenberg-Marquardt iterations per outer step at most"),
      NumberField("gnc_function_tolerance", &C::gnc_function_tolerance, "-", Range::Positive(),
                  "GNC: relative cost decrease that ends a step"),
      NumberField("readmit_chi2_factor", &C::readmit_chi2_factor, "-", Range::AtLeast(1.0),
                  "rejected loops below this times the threshold get a re-admission solve"),
      NumberField("readmit_max", &C::readmit_max, "-", Range::Closed(0.0, 1000.0),
                  "re-admission solves at most, nearest to the threshold first"),
      NumberField("max_iterations", &C::max_iterations, "-", Range::Closed(1.0, 1e5),
                  "Levenberg-Marquardt iterations of the final solve at most"),
      NumberField("initial_trust_region", &C::initial_trust_region, "-", Range::Positive(),
                  "Levenberg-Marquardt's first trust-region radius"),
      NumberField("function_tolerance", &C::function_tolerance, "-", Range::Positive(),
                  "stop when the relative cost decrease falls below this"),
      NumberField("gradient_tolerance", &C::gradient_tolerance, "-", Range::Positive(),
                  "stop when the largest gradient component falls below this"),
      NumberField("parameter_tolerance", &C::parameter_tolerance, "-", Range::Positive(),
                  "stop when the relative step falls below this"),
      NumberField("information_floor", &C::information_floor, "-", Range::Positive(),
                  "eigenvalue floor of repaired information, relative to the largest"),
      NumberField("num_threads", &C::num_threads, "-", Range::Closed(1.0, 256.0),
                  "Ceres threads for the Jacobian evaluation"),
  };
}

}  // namespace furrow::backend
