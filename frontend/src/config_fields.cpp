// The frontend's config keys: YAML key, member, unit, valid range and one-line doc of each
// field of the structs in furrow/frontend/config.hpp (their defaults are the structs' own).
#include "furrow/frontend/config.hpp"

namespace furrow::frontend {

std::vector<Field<OrbConfig>> OrbFields() {
  using C = OrbConfig;
  return {
      NumberField("features", &C::features, "-", Range::Closed(1.0, 1e5),
                  "ORB keypoints per image, all pyramid levels together"),
      NumberField("levels", &C::levels, "-", Range::Closed(1.0, 16.0), "pyramid levels"),
      NumberField("scale_factor", &C::scale_factor, "-", Range::Closed(1.01, 4.0),
                  "scale between consecutive pyramid levels"),
      NumberField("ini_fast", &C::ini_fast, "gray levels", Range::Closed(1.0, 254.0),
                  "FAST threshold tried first in each grid cell"),
      NumberField("min_fast", &C::min_fast, "gray levels", Range::Closed(1.0, 254.0),
                  "FAST threshold of the fallback in cells without a corner"),
      NumberField("cell_px", &C::cell_px, "px", Range::Closed(8.0, 1000.0),
                  "grid cell size for FAST detection"),
  };
}

std::vector<Field<StereoMatchConfig>> StereoMatchFields() {
  using C = StereoMatchConfig;
  return {
      NumberField("min_depth_m", &C::min_depth_m, "m", Range::Positive(),
                  "nearest accepted depth (largest disparity f b / near)"),
      NumberField("max_depth_m", &C::max_depth_m, "m", Range::Positive(),
                  "farthest accepted depth (smallest disparity f b / far)"),
      NumberField("max_hamming", &C::max_hamming, "bits", Range::Closed(0.0, 256.0),
                  "accept a left/right match only below this Hamming distance"),
      NumberField("ratio", &C::ratio, "-", Range::Closed(0.0, 1.0),
                  "best / second-best distance ratio test (1 disables)"),
      NumberField("row_band_px", &C::row_band_px, "px", Range::AtLeast(0.0),
                  "row band half-width at octave 0 (times the octave's scale)"),
      NumberField("sad_window", &C::sad_window, "px", Range::Closed(1.0, 50.0),
                  "half size of the SAD patch at the keypoint's level"),
      NumberField("sad_search", &C::sad_search, "px", Range::Closed(1.0, 50.0),
                  "SAD search half range at the keypoint's level"),
      NumberField("sad_outlier_factor", &C::sad_outlier_factor, "-", Range::Positive(),
                  "drop matches whose SAD is at least this times the median SAD"),
      FlagField("refine_on_level0", &C::refine_on_level0,
                "re-refine matches of octave > 0 on level 0 (finer disparity)"),
  };
}

std::vector<Field<TrackingConfig>> TrackingFields() {
  using C = TrackingConfig;
  return {
      NumberField("search_radius_px", &C::search_radius_px, "px", Range::Positive(),
                  "guided-matching window half size at octave 0"),
      NumberField("wide_radius_px", &C::wide_radius_px, "px", Range::Positive(),
                  "retry window when the first finds too few matches"),
      NumberField("octave_tolerance", &C::octave_tolerance, "levels", Range::Closed(0.0, 16.0),
                  "a match may differ from the keyframe's octave by this"),
      NumberField("max_hamming", &C::max_hamming, "bits", Range::Closed(0.0, 256.0),
                  "guided match accepted only at or below this distance"),
      NumberField("ratio", &C::ratio, "-", Range::Closed(0.0, 1.0),
                  "best / second-best distance ratio (1 disables)"),
      NumberField("ransac_threshold_px", &C::ransac_threshold_px, "px", Range::Positive(),
                  "PnP RANSAC inlier threshold in the left image"),
      NumberField("ransac_iterations", &C::ransac_iterations, "-", Range::Closed(1.0, 1e5),
                  "PnP RANSAC iterations at most"),
      NumberField("ransac_confidence", &C::ransac_confidence, "-", Range::Open(0.0, 1.0),
                  "PnP RANSAC confidence"),
      FlagField("subpixel_alignment", &C::subpixel_alignment,
                "align each match's patch to the keyframe image (Lucas-Kanade)"),
      FlagField("track_all_points", &C::track_all_points,
                "then align every keyframe point projected with the pose"),
      FlagField("align_remove_ramp", &C::align_remove_ramp,
                "alignment ignores linear brightness gradients (haze)"),
      FlagField("align_homography", &C::align_homography,
                "keyframe-to-frame warp is a homography (else affine)"),
      NumberField("align_half_window_px", &C::align_half_window_px, "px", Range::Closed(1.0, 50.0),
                  "frame-to-keyframe alignment patch half size"),
      NumberField("stereo_half_window_px", &C::stereo_half_window_px, "px",
                  Range::Closed(1.0, 50.0), "left-to-right alignment patch half size"),
      NumberField("align_min_ncc", &C::align_min_ncc, "-", Range::Closed(-1.0, 1.0),
                  "aligned patches must correlate at least this much"),
      NumberField("align_max_shift_px", &C::align_max_shift_px, "px", Range::Positive(),
                  "alignment may move a match this far (times the octave's scale)"),
      NumberField("align_sigma_px", &C::align_sigma_px, "px", Range::Positive(),
                  "std. dev. of an aligned position"),
      NumberField("align_iterations", &C::align_iterations, "-", Range::Closed(1.0, 100.0),
                  "Gauss-Newton steps of a frame-to-keyframe alignment at most"),
      NumberField("align_min_update_px", &C::align_min_update_px, "px", Range::AtLeast(0.0),
                  "alignment stops once a step moves the patch less than this"),
      NumberField("pixel_sigma_px", &C::pixel_sigma_px, "px", Range::Positive(),
                  "std. dev. of a keypoint position at octave 0 (times the octave's scale)"),
      NumberField("disparity_sigma_px", &C::disparity_sigma_px, "px", Range::Positive(),
                  "std. dev. of an aligned stereo disparity"),
      NumberField("outlier_chi2", &C::outlier_chi2, "-", Range::Positive(),
                  "chi-square (3 dof) above which a match is an outlier"),
      NumberField("huber_delta", &C::huber_delta, "-", Range::Positive(),
                  "Huber threshold on the whitened residual norm"),
      NumberField("refine_rounds", &C::refine_rounds, "-", Range::Closed(1.0, 100.0),
                  "outlier classification rounds of the pose refinement"),
      NumberField("refine_iterations", &C::refine_iterations, "-", Range::Closed(1.0, 1000.0),
                  "Gauss-Newton iterations per refinement round"),
      FlagField("point_covariance", &C::point_covariance,
                "include the keyframe points' stereo uncertainty"),
      NumberField("min_pnp_inliers", &C::min_pnp_inliers, "-", Range::Closed(4.0, 1e5),
                  "the first pose (PnP and refinement) needs this many inliers"),
      NumberField("predicted_shift_px", &C::predicted_shift_px, "px", Range::Positive(),
                  "alignment range when tracking from the prediction alone"),
      NumberField("min_inliers", &C::min_inliers, "-", Range::Closed(4.0, 1e5),
                  "fewer inliers after refinement: tracking lost"),
      NumberField("min_init_points", &C::min_init_points, "-", Range::Closed(4.0, 1e5),
                  "stereo points a frame needs to start a segment"),
      NumberField("max_speed_mps", &C::max_speed_mps, "m/s", Range::Positive(),
                  "refinement jumping faster than this: tracking lost"),
  };
}

std::vector<Field<KeyframeConfig>> KeyframeFields() {
  using C = KeyframeConfig;
  return {
      NumberField("max_translation_m", &C::max_translation_m, "m", Range::Positive(),
                  "new keyframe after this translation from the last one"),
      NumberField("max_rotation_deg", &C::max_rotation_deg, "deg", Range::Positive(),
                  "new keyframe after this rotation from the last one"),
      NumberField("min_tracked_fraction", &C::min_tracked_fraction, "-", Range::Closed(0.0, 1.0),
                  "new reference keyframe when inliers fall below this fraction of its points"),
      NumberField("reference_max_translation_m", &C::reference_max_translation_m, "m",
                  Range::Positive(),
                  "new reference keyframe (tracked against) after this translation from it"),
      NumberField("reference_min_inliers", &C::reference_min_inliers, "-", Range::Closed(0.0, 1e5),
                  "a keyframe tracked with fewer inliers becomes the new reference"),
  };
}

std::vector<Field<RectificationConfig>> RectificationFields() {
  using C = RectificationConfig;
  return {
      FlagField("estimate", &C::estimate,
                "measure the right image's rectification residual on keyframes"),
      FlagField("correct", &C::correct,
                "resample the right images by the estimate once it is significant"),
      FlagField("correct_columns", &C::correct_columns,
                "also scale the columns by the focal mismatch (taken as isotropic)"),
      NumberField("window_keyframes", &C::window_keyframes, "-", Range::Closed(1.0, 10000.0),
                  "keyframes whose measurements the fit uses (the newest)"),
      NumberField("max_points", &C::max_points, "-", Range::Closed(1.0, 100000.0),
                  "vertical disparities measured per keyframe at most"),
      NumberField("min_points", &C::min_points, "-", Range::Closed(3.0, 10000000.0),
                  "no estimate before the window holds this many measurements"),
      NumberField("half_window_px", &C::half_window_px, "px", Range::Closed(1.0, 50.0),
                  "alignment patch half size"),
      NumberField("min_isotropy", &C::min_isotropy, "-", Range::Closed(0.0, 1.0),
                  "patches need gradient eigenvalues min / max at least this"),
      NumberField("max_shift_px", &C::max_shift_px, "px", Range::Closed(0.1, 10.0),
                  "vertical disparities larger than this are not measured"),
      NumberField("apply_px", &C::apply_px, "px", Range::AtLeast(0.0),
                  "correct once the estimate moves some pixel by more than this"),
      NumberField("significance", &C::significance, "-", Range::AtLeast(0.0),
                  "... and a parameter is this many standard errors from zero"),
      NumberField("warn_px", &C::warn_px, "px", Range::AtLeast(0.0),
                  "warn (recalibrate) when the residual moves some pixel by more than this"),
  };
}

std::vector<Field<FrontendConfig>> FrontendFields() {
  using C = FrontendConfig;
  return Concat<C>({
      Section("orb", &C::orb, OrbFields()),
      Section("stereo", &C::stereo, StereoMatchFields()),
      Section("tracking", &C::tracking, TrackingFields()),
      Section("keyframe", &C::keyframe, KeyframeFields()),
      Section("rectification", &C::rectification, RectificationFields()),
  });
}

}  // namespace furrow::frontend
