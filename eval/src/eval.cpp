#include "furrow/eval/eval.hpp"

#include <cmath>
#include <limits>
#include <string>

namespace furrow::eval {
namespace {

EvalResult Invalid(EvalResult result, const std::string& reason) {
  result.valid = false;
  result.reason = reason;
  return result;
}

Association Associate(const Trajectory& ref, const Trajectory& est, const EvalConfig& config) {
  if (config.association == AssociationMode::kIndex) {
    return AssociateByIndex(ref.size(), est.size());
  }
  return AssociateByTime(ref, est, config.time);
}

void Split(const Trajectory& ref, const Trajectory& est, const Association& association,
           Trajectory* ref_matched, Trajectory* est_matched) {
  ref_matched->reserve(association.pairs.size());
  est_matched->reserve(association.pairs.size());
  for (const auto& [r, e] : association.pairs) {
    ref_matched->push_back(ref[r]);
    est_matched->push_back(est[e]);
  }
}

void ComputeAbsoluteErrors(EvalResult* result) {
  const std::vector<double> trans = TranslationErrors(result->ref_matched, result->est_aligned);
  const std::vector<double> rot = RotationErrorsDeg(result->ref_matched, result->est_aligned);
  result->ate = ComputeStats(trans);
  result->ate_rot_deg = ComputeStats(rot);
  result->errors.resize(trans.size());
  for (std::size_t i = 0; i < trans.size(); ++i) {
    result->errors[i] = {result->ref_matched[i].t_s, trans[i], rot[i]};
  }
}

bool StatsFinite(const ErrorStats& s) {
  return s.count == 0 ||
         (std::isfinite(s.rmse) && std::isfinite(s.mean) && std::isfinite(s.median) &&
          std::isfinite(s.std) && std::isfinite(s.min) && std::isfinite(s.max));
}

// Every figure a valid result reports (statistics without samples are not reported).
bool FiguresFinite(const EvalResult& r) {
  const bool kitti =
      !r.kitti || (std::isfinite(r.kitti->t_err_pct) && std::isfinite(r.kitti->r_err_deg_per_100m));
  return std::isfinite(r.alignment.scale) && r.alignment.T_ref_est.IsFinite() &&
         StatsFinite(r.ate) && StatsFinite(r.ate_rot_deg) && StatsFinite(r.rpe.trans) &&
         StatsFinite(r.rpe.rot_deg) && kitti && std::isfinite(r.ref_length_m) &&
         std::isfinite(r.est_length_m) && std::isfinite(r.duration_s);
}

}  // namespace

EvalResult Evaluate(const Trajectory& ref, const Trajectory& est, const EvalConfig& config) {
  EvalResult result;
  result.alignment.mode = config.alignment;
  result.rpe_config = config.rpe;
  const Association association = Associate(ref, est, config);
  result.matched = association.pairs.size();
  result.ref_dropped = association.ref_dropped;
  result.est_dropped = association.est_dropped;
  if (result.matched < 2) {
    return Invalid(result, std::to_string(result.matched) +
                               " poses associated with the reference; evaluation needs at least 2");
  }
  if (config.position_only && config.alignment == AlignmentMode::kOrigin) {
    return Invalid(result,
                   "origin alignment needs the reference's orientation, and it has positions "
                   "only; use se3, sim3 or posyaw");
  }
  Trajectory est_matched;
  Split(ref, est, association, &result.ref_matched, &est_matched);

  const std::optional<Alignment> alignment =
      Align(result.ref_matched, est_matched, config.alignment, config.up);
  if (!alignment) {
    return Invalid(result, AlignmentModeName(config.alignment) +
                               " alignment is degenerate: the estimated positions all coincide");
  }
  result.alignment = *alignment;
  result.est_aligned = ApplyAlignment(result.alignment, est_matched);

  ComputeAbsoluteErrors(&result);
  if (config.position_only) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const ErrorStats none{0, nan, nan, nan, nan, nan, nan};
    result.ate_rot_deg = none;
    result.rpe.trans = none;
    result.rpe.rot_deg = none;
    for (ErrorSample& e : result.errors)
      e.rot_deg = nan;
  } else {
    const Trajectory& pair_source =
        config.rpe.pairs_from_reference ? result.ref_matched : result.est_aligned;
    result.rpe =
        ComputeRpe(result.ref_matched, result.est_aligned, RpePairs(pair_source, config.rpe));
    const KittiDrift drift =
        ComputeKittiDrift(result.ref_matched, result.est_aligned, config.kitti);
    if (drift.segments > 0) result.kitti = drift;
  }

  result.ref_length_m = PathLength(result.ref_matched);
  result.est_length_m = PathLength(result.est_aligned);
  result.duration_s = result.ref_matched.back().t_s - result.ref_matched.front().t_s;
  if (!FiguresFinite(result)) {
    return Invalid(result,
                   "the errors overflow (a figure is not finite): positions or stamps too large "
                   "to compare");
  }
  result.valid = true;
  return result;
}

}  // namespace furrow::eval
