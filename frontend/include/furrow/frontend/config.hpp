// Config structs of the frontend (plain data with inline defaults; filled from YAML by config/).
// Each struct's YAML keys (key, unit, range, one-line doc) are declared once, by the *Fields()
// function after it, defined in frontend/src/config_fields.cpp.
#pragma once

#include <vector>

#include "furrow/core/config_fields.hpp"

namespace furrow::frontend {

struct OrbConfig {
  int features = 2000;        ///< keypoints per image (all levels together)
  int levels = 8;             ///< pyramid levels
  double scale_factor = 1.2;  ///< scale between consecutive levels
  int ini_fast = 20;          ///< FAST threshold tried first in each cell, intensity levels
  int min_fast = 7;           ///< FAST threshold of the fallback for cells with no corner
  int cell_px = 35;           ///< grid cell size for FAST, pixels
};
/// Keys of section frontend.orb.
std::vector<Field<OrbConfig>> OrbFields();

struct StereoMatchConfig {
  double min_depth_m = 0.4;         ///< nearest accepted depth, metres (largest disparity fB/near)
  double max_depth_m = 50.0;        ///< farthest accepted depth, metres (smallest disparity fB/far)
  int max_hamming = 75;             ///< accept a match only below this Hamming distance, bits
  double ratio = 0.8;               ///< best/second-best ratio test (1 disables), see MatchStereo
  double row_band_px = 2.0;         ///< row band half-width at octave 0, pixels (x s_octave)
  int sad_window = 5;               ///< half size of the SAD patch, pixels at the keypoint's level
  int sad_search = 5;               ///< SAD search half range, pixels at the keypoint's level
  double sad_outlier_factor = 2.1;  ///< drop matches with SAD >= factor * median SAD
  bool refine_on_level0 = true;  ///< re-refine matches of octave > 0 on level 0 (finer disparity)
};
/// Keys of section frontend.stereo.
std::vector<Field<StereoMatchConfig>> StereoMatchFields();

/// Frame-to-keyframe tracking: guided matching, RANSAC PnP, robust stereo refinement.
struct TrackingConfig {
  double search_radius_px = 15.0;    ///< guided-matching window half size at octave 0, pixels
  double wide_radius_px = 60.0;      ///< retry window when the first finds too few, pixels
  int octave_tolerance = 1;          ///< a match may differ from the keyframe's octave by this
  int max_hamming = 64;              ///< guided match accepted only at or below this distance, bits
  double ratio = 0.9;                ///< best / second-best distance ratio (1 disables)
  double ransac_threshold_px = 3.0;  ///< PnP RANSAC inlier threshold (left image), pixels
  int ransac_iterations = 200;       ///< PnP RANSAC maximum iterations
  double ransac_confidence = 0.999;  ///< PnP RANSAC confidence, 0..1
  bool subpixel_alignment = true;    ///< align each match's patch to the keyframe image (KLT)
  bool track_all_points = true;      ///< then align every keyframe point projected with the pose
  bool align_remove_ramp = true;     ///< alignment ignores linear brightness gradients (haze)
  bool align_homography = true;      ///< keyframe-to-frame warp: homography (else affine)
  int align_half_window_px = 6;      ///< frame-to-keyframe alignment patch half size, pixels
  int stereo_half_window_px = 5;     ///< left-to-right alignment patch half size, pixels
  double align_min_ncc = 0.8;        ///< aligned patches must correlate at least this much
  double align_max_shift_px = 2.0;   ///< alignment may move a match this far (x scale^octave)
  double align_sigma_px = 0.3;       ///< std. dev. of an aligned position, pixels
  int align_iterations = 5;          ///< Gauss-Newton steps of a frame-to-keyframe alignment at
                                     ///< most (the homography's shape converges slowly: 5 give
                                     ///< the simulator the same drift as 10, at half the cost)
  double align_min_update_px = 0.01;  ///< an alignment stops once a step moves the patch centre
                                      ///< less than this, pixels (0: always run every step)
  double pixel_sigma_px = 1.0;  ///< std. dev. of a keypoint position at octave 0 (x scale^octave)
  double disparity_sigma_px = 0.3;  ///< std. dev. of an aligned stereo disparity, pixels
  double outlier_chi2 = 7.815;      ///< chi-square (3 DoF, 95 %) above which a match is an outlier
  double huber_delta = 2.796;       ///< Huber threshold on the whitened residual norm (sqrt(chi2))
  int refine_rounds = 4;            ///< outlier classification rounds of the refinement
  int refine_iterations = 10;       ///< Gauss-Newton iterations per round
  bool point_covariance = true;     ///< include the keyframe points' stereo uncertainty
  int min_pnp_inliers = 15;         ///< first pose (PnP and refinement) needs this many inliers
  double predicted_shift_px = 6.0;  ///< alignment range when tracking from the prediction alone
  int min_inliers = 30;             ///< fewer inliers after refinement: tracking lost
  int min_init_points = 80;         ///< stereo points a frame needs to start a segment
  double max_speed_mps = 30.0;      ///< refinement jumping faster than this: tracking lost, m/s
};
/// Keys of section frontend.tracking.
std::vector<Field<TrackingConfig>> TrackingFields();

/// Keyframe selection (ALGORITHM.md section 7), on the pose relative to the last keyframe.
/// Keyframes (the graph's nodes, the loop detector's places) and the tracking reference (the
/// keyframe whose points frames are tracked against) may be chosen apart: a keyframe every
/// max_translation_m / max_rotation_deg, the reference kept up to reference_max_translation_m
/// for as long as it tracks well (and given up for the newest keyframe when a frame no longer
/// tracks against it), so that the odometry composes fewer reference-to-reference poses, each
/// of which adds its own error. By default every keyframe is the reference: apart (5 m), the
/// KITTI raw drive's drift falls from 0.75 % / 0.61 deg/100 m to 0.62 % / 0.30, but the
/// odometry's scale bias grows on the simulated field and its loop-corrected trajectory gets
/// worse, although the pose graph takes the edges as measured from the reference
/// (TrackResult::measured; README, "Keyframes and the tracking reference").
struct KeyframeConfig {
  double max_translation_m = 0.5;     ///< new keyframe after this translation, metres
  double max_rotation_deg = 10.0;     ///< new keyframe (and reference) after this rotation, deg
  double min_tracked_fraction = 0.5;  ///< new reference when inliers < fraction * its points
  double reference_max_translation_m = 0.5;  ///< new reference after this translation, metres
  int reference_min_inliers = 100;           ///< a keyframe tracked with fewer is the new reference
};
/// Keys of section frontend.keyframe.
std::vector<Field<KeyframeConfig>> KeyframeFields();

/// Calibration health (rectification.hpp): the right image's rectification residual, measured
/// on keyframes and corrected online.
struct RectificationConfig {
  bool estimate = true;  ///< measure the residual from the keyframes' stereo matches
  bool correct = true;   ///< resample the right images by the estimate once significant
  /// Also scale the right image's columns by the (vertically) estimated focal mismatch, as if
  /// it were isotropic. Off by default: vertical disparities cannot tell a horizontal mismatch,
  /// and on the KITTI raw drive scaling the columns doubled the drift (rectification.hpp).
  bool correct_columns = false;
  int window_keyframes = 40;   ///< keyframes whose measurements the fit uses (the newest)
  int max_points = 150;        ///< vertical disparities measured per keyframe at most
  int min_points = 400;        ///< no estimate before the window holds this many
  int half_window_px = 5;      ///< alignment patch half size, pixels
  double min_isotropy = 0.15;  ///< patches need gradient eigenvalues min / max at least this
                               ///< (edges leave the along-edge position undetermined)
  double max_shift_px = 1.5;   ///< a vertical disparity larger than this is not measured
  double apply_px = 0.05;      ///< correct once the estimate moves some pixel by more than this,
  double significance = 5.0;   ///< ... with dy, roll or scale this many standard errors from 0
  double warn_px = 0.3;        ///< warn (recalibrate) when it moves some pixel by more than this
};
/// Keys of section frontend.rectification.
std::vector<Field<RectificationConfig>> RectificationFields();

/// Everything frontend::Odometry needs.
struct FrontendConfig {
  OrbConfig orb;                      ///< extraction, both images
  StereoMatchConfig stereo;           ///< left/right matching
  TrackingConfig tracking;            ///< frame-to-keyframe tracking
  KeyframeConfig keyframe;            ///< keyframe policy
  RectificationConfig rectification;  ///< calibration health of the stereo pair
};
/// Keys of section frontend: the five above, as orb.*, stereo.*, tracking.*, keyframe.*,
/// rectification.*.
std::vector<Field<FrontendConfig>> FrontendFields();

}  // namespace furrow::frontend
