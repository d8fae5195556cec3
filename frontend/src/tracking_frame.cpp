// One frame against the keyframe: guided matches, sub-pixel alignment, RANSAC PnP, refinement.
#include <cmath>

#include "furrow/frontend/pnp.hpp"
#include "furrow/frontend/refine.hpp"
#include "tracking.hpp"
#include "tracking_measure.hpp"

namespace furrow::frontend::internal {
namespace {

/// Guided matches at the predicted pose, retried in the wide window when too few.
std::vector<GuidedMatch> GuidedMatches(const StereoFeatures& keyframe,
                                       const StereoFeatures& current, const Pose& T_c_kf,
                                       const StereoCamera& camera, const FrontendConfig& config) {
  const FeatureGrid grid(current, camera.width, camera.height);
  const TrackingConfig& tracking = config.tracking;
  std::vector<GuidedMatch> matches =
      MatchByProjection(keyframe, current, grid, T_c_kf, camera, tracking.search_radius_px,
                        config.orb.scale_factor, tracking);
  if (static_cast<int>(matches.size()) < tracking.min_inliers) {
    matches = MatchByProjection(keyframe, current, grid, T_c_kf, camera, tracking.wide_radius_px,
                                config.orb.scale_factor, tracking);
  }
  return matches;
}

TrackAttempt Fail(TrackAttempt attempt, const std::string& what, int count, int minimum) {
  attempt.ok = false;
  attempt.reason = what + " " + std::to_string(count) + " < " + std::to_string(minimum);
  return attempt;
}

std::vector<StereoObservation> Observations(const std::vector<Measured>& measured,
                                            const FrameView& keyframe, const FrameView& current,
                                            const StereoCamera& camera,
                                            const FrontendConfig& config) {
  std::vector<StereoObservation> observations;
  observations.reserve(measured.size());
  for (const Measured& x : measured) {
    observations.push_back(Observe(x, keyframe.features, current.features, camera, config));
  }
  return observations;
}

std::vector<Measured> Inliers(const std::vector<Measured>& measured,
                              const std::vector<bool>& inlier) {
  std::vector<Measured> kept;
  for (std::size_t i = 0; i < measured.size(); ++i) {
    if (inlier[i]) kept.push_back(measured[i]);
  }
  return kept;
}

TrackAttempt Finish(TrackAttempt attempt, const RefineResult& refined, int min_inliers) {
  attempt.inliers = refined.inliers;
  attempt.rms_px = refined.rms_px;
  if (refined.inliers < min_inliers) {
    return Fail(attempt, "refined inliers", refined.inliers, min_inliers);
  }
  if (!refined.T_m_c.IsFinite() || !refined.information.allFinite()) {
    attempt.reason = "refinement diverged";
    return attempt;
  }
  attempt.ok = true;
  attempt.T_kf_c = refined.T_m_c;
  attempt.information = refined.information;
  return attempt;
}

/// The refinement's schedule, from the tracking's own keys.
RefineOptions RefineOptionsOf(const TrackingConfig& tracking) {
  RefineOptions options;
  options.outlier_chi2 = tracking.outlier_chi2;
  options.huber_delta = tracking.huber_delta;
  options.rounds = tracking.refine_rounds;
  options.iterations = tracking.refine_iterations;
  return options;
}

/// RANSAC PnP on the measurements and refinement of its pose; nullopt when either keeps fewer
/// than min_pnp_inliers.
std::optional<RefineResult> FirstPose(const std::vector<Measured>& measured,
                                      const FrameView& keyframe, const FrameView& current,
                                      const StereoCamera& camera, const FrontendConfig& config) {
  const int min_inliers = config.tracking.min_pnp_inliers;
  if (static_cast<int>(measured.size()) < min_inliers) return std::nullopt;
  std::vector<Eigen::Vector3d> points_kf;
  std::vector<Eigen::Vector2d> pixels;
  for (const Measured& x : measured) {
    points_kf.push_back(keyframe.features.points_c[static_cast<std::size_t>(x.ref)]);
    pixels.push_back(x.uv);
  }
  const PnpResult pnp = SolvePnpRansac(points_kf, pixels, camera, config.tracking);
  if (!pnp.ok || static_cast<int>(pnp.inliers.size()) < min_inliers) return std::nullopt;
  RefineResult refined =
      RefineStereoPose(Observations(measured, keyframe, current, camera, config),
                       pnp.T_c_m.Inverse(), camera, RefineOptionsOf(config.tracking));
  if (refined.inliers < min_inliers) return std::nullopt;
  return refined;
}

}  // namespace

TrackAttempt TrackAgainstKeyframe(const FrameView& keyframe, const FrameView& current,
                                  const Pose& T_kf_c_predicted, const StereoCamera& camera,
                                  const FrontendConfig& config) {
  const TrackingConfig& tracking = config.tracking;
  const Pose T_c_kf_predicted = T_kf_c_predicted.Inverse();
  TrackAttempt attempt;
  std::vector<Measured> measured = MeasureMatches(
      keyframe, current,
      GuidedMatches(keyframe.features, current.features, T_c_kf_predicted, camera, config),
      T_c_kf_predicted, config);
  std::optional<RefineResult> refined = FirstPose(measured, keyframe, current, camera, config);
  if (!refined && tracking.subpixel_alignment && tracking.track_all_points) {
    measured = MeasureByProjection(keyframe, current, T_c_kf_predicted, {}, camera, config,
                                   tracking.predicted_shift_px / tracking.align_max_shift_px);
    refined = FirstPose(measured, keyframe, current, camera, config);
  }
  attempt.tracked = static_cast<int>(measured.size());
  if (!refined) {
    attempt.reason = "no first pose: under " + std::to_string(tracking.min_pnp_inliers) +
                     " PnP or refinement inliers among " + std::to_string(attempt.tracked) +
                     " matches";
    return attempt;
  }
  if (tracking.track_all_points && tracking.subpixel_alignment) {
    measured = Inliers(measured, refined->inlier);
    const std::vector<Measured> more =
        MeasureByProjection(keyframe, current, refined->T_m_c.Inverse(), measured, camera, config);
    measured.insert(measured.end(), more.begin(), more.end());
    attempt.tracked = static_cast<int>(measured.size());
    refined = RefineStereoPose(Observations(measured, keyframe, current, camera, config),
                               refined->T_m_c, camera, RefineOptionsOf(tracking));
  }
  return Finish(attempt, *refined, tracking.min_inliers);
}

}  // namespace furrow::frontend::internal
