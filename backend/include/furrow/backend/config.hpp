// Settings of the pose-graph backend (furrow::backend::Optimize and PoseGraphOptimizer).
// Every field has its default here; config/ fills this struct from YAML, apps from the CLI.
// Its YAML keys (key, unit, range, one-line doc) are declared once, by BackendFields(), defined
// in backend/src/config_fields.cpp.
#pragma once

#include <vector>

#include "furrow/core/config_fields.hpp"
#include "furrow/core/enum_names.hpp"

namespace furrow::backend {

enum class InitMode {
  kChordal,  ///< chordal relaxation: rotations, then translations, by linear least squares
  kAsGiven,  ///< start from the graph's poses (the file's, or the last solution)
};
/// Names in config files and on the command line (`furrow pgo --init`).
inline constexpr EnumName<InitMode> kInitModeNames[] = {{InitMode::kChordal, "chordal"},
                                                        {InitMode::kAsGiven, "file"}};

enum class LossKind { kNone, kHuber, kCauchy };
/// Names in config files and on the command line (`furrow pgo --robust`).
inline constexpr EnumName<LossKind> kLossKindNames[] = {
    {LossKind::kNone, "none"}, {LossKind::kHuber, "huber"}, {LossKind::kCauchy, "cauchy"}};

struct BackendConfig {
  InitMode init = InitMode::kChordal;    ///< initial estimate before Levenberg-Marquardt
  LossKind loop_loss = LossKind::kNone;  ///< robust loss on the loop edges that are kept
  double loop_loss_scale = 1.0;          ///< robust-loss scale, whitened residual units (sigmas)
  bool reject_loops = true;              ///< decide per loop: GNC with a truncated quadratic (TLS)
  double loop_chi2_3d = 16.81;           ///< TLS threshold on a 3D loop's squared whitened residual
                                         ///< (chi-square, 6 dof, 99 %)
  double loop_chi2_2d = 11.34;           ///< same for planar graphs (chi-square, 3 dof, 99 %)
  double gnc_mu_factor = 2.0;            ///< GNC: growth of the non-convexity parameter mu per step
  int gnc_max_steps = 100;               ///< GNC: outer steps at most
  int gnc_step_iterations = 100;         ///< GNC: LM iterations per outer step at most
  double gnc_function_tolerance = 1e-6;  ///< GNC: LM stop (relative cost decrease) per step
  double readmit_chi2_factor = 4.0;    ///< rejected loops with chi2 below this times the threshold
                                       ///< get a tentative re-admission solve each,
  int readmit_max = 10;                ///< nearest to the threshold first, this many at most
  int max_iterations = 100;            ///< Levenberg-Marquardt iterations of the final solve
  double initial_trust_region = 1e12;  ///< LM's first radius (1 / damping): near Gauss-Newton;
                                       ///< Ceres' 1e4 over-damps the soft modes of big graphs
  double function_tolerance = 1e-10;   ///< LM stops when |d cost| / cost falls below this
  double gradient_tolerance = 1e-14;   ///< LM stops when max |gradient| falls below this
  double parameter_tolerance = 1e-12;  ///< LM stops when |step| / |x| falls below this
  double information_floor = 1e-9;     ///< eigenvalue floor of repaired information matrices,
                                       ///< relative to the largest eigenvalue
  int num_threads = 1;                 ///< Ceres threads (Jacobian evaluation)
};
/// Keys of section backend.
std::vector<Field<BackendConfig>> BackendFields();

}  // namespace furrow::backend
