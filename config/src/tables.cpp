// One table per module config struct: key, member, unit, valid range, one-line doc. Defaults are
// the structs' inline initialisers; they are never repeated here.
#include "tables.hpp"

#include "furrow/backend/config.hpp"
#include "furrow/frontend/config.hpp"
#include "furrow/loop/config.hpp"

namespace furrow::config {
namespace {

std::vector<Field<datasets::DatasetConfig>> DatasetFields() {
  using C = datasets::DatasetConfig;
  return {
      NumberField("max_pair_dt_s", &C::max_pair_dt_s, "s", Range::AtLeast(0.0),
                  "EuRoC, bags: largest left/right stamp difference to pair two images"),
      NumberField("rectify_alpha", &C::rectify_alpha, "-", Range::Closed(0.0, 1.0),
                  "EuRoC: stereoRectify free scaling (0 crops to valid pixels, 1 keeps all)"),
      NumberField("gt_max_dt_s", &C::gt_max_dt_s, "s", Range::AtLeast(0.0),
                  "ground truth: largest gap to interpolate a pose at a frame stamp"),
      NumberField("bag_gt_max_dt_s", &C::bag_gt_max_dt_s, "s", Range::AtLeast(0.0),
                  "bags: the same for ground truth from a topic (GNSS gives 1-10 Hz)"),
      NumberField("gnss_min_status", &C::gnss_min_status, "-", Range::Closed(-1.0, 2.0),
                  "bags: NavSatFix fixes with a lower status are left out (-1 no fix, 0 fix, 1 "
                  "SBAS, 2 GBAS)"),
  };
}

std::vector<Field<slam::PipelineConfig>> PipelineFields() {
  using C = slam::PipelineConfig;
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

std::vector<Field<frontend::OrbConfig>> OrbFields() {
  using C = frontend::OrbConfig;
  return {
      NumberField("features", &C::features, "-", Range::AtLeast(1.0),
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

std::vector<Field<frontend::StereoMatchConfig>> StereoFields() {
  using C = frontend::StereoMatchConfig;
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

std::vector<Field<frontend::TrackingConfig>> TrackingFields() {
  using C = frontend::TrackingConfig;
  return {
      NumberField("search_radius_px", &C::search_radius_px, "px", Range::Positive(),
                  "guided-matching window half size at octave 0"),
      NumberField("wide_radius_px", &C::wide_radius_px, "px", Range::Positive(),
                  "retry window when the first finds too few matches"),
      NumberField("octave_tolerance", &C::octave_tolerance, "levels", Range::AtLeast(0.0),
                  "a match may differ from the keyframe's octave by this"),
      NumberField("max_hamming", &C::max_hamming, "bits", Range::Closed(0.0, 256.0),
                  "guided match accepted only at or below this distance"),
      NumberField("ratio", &C::ratio, "-", Range::Closed(0.0, 1.0),
                  "best / second-best distance ratio (1 disables)"),
      NumberField("ransac_threshold_px", &C::ransac_threshold_px, "px", Range::Positive(),
                  "PnP RANSAC inlier threshold in the left image"),
      NumberField("ransac_iterations", &C::ransac_iterations, "-", Range::AtLeast(1.0),
                  "PnP RANSAC iterations at most"),
      NumberField("ransac_confidence", &C::ransac_confidence, "-", Range::Closed(0.0, 1.0),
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
      NumberField("refine_rounds", &C::refine_rounds, "-", Range::AtLeast(1.0),
                  "outlier classification rounds of the pose refinement"),
      NumberField("refine_iterations", &C::refine_iterations, "-", Range::AtLeast(1.0),
                  "Gauss-Newton iterations per refinement round"),
      FlagField("point_covariance", &C::point_covariance,
                "include the keyframe points' stereo uncertainty"),
      NumberField("min_pnp_inliers", &C::min_pnp_inliers, "-", Range::AtLeast(4.0),
                  "the first pose (PnP and refinement) needs this many inliers"),
      NumberField("predicted_shift_px", &C::predicted_shift_px, "px", Range::Positive(),
                  "alignment range when tracking from the prediction alone"),
      NumberField("min_inliers", &C::min_inliers, "-", Range::AtLeast(4.0),
                  "fewer inliers after refinement: tracking lost"),
      NumberField("min_init_points", &C::min_init_points, "-", Range::AtLeast(4.0),
                  "stereo points a frame needs to start a segment"),
      NumberField("max_speed_mps", &C::max_speed_mps, "m/s", Range::Positive(),
                  "refinement jumping faster than this: tracking lost"),
  };
}

std::vector<Field<frontend::KeyframeConfig>> KeyframeFields() {
  using C = frontend::KeyframeConfig;
  return {
      NumberField("max_translation_m", &C::max_translation_m, "m", Range::Positive(),
                  "new keyframe after this translation from the last one"),
      NumberField("max_rotation_deg", &C::max_rotation_deg, "deg", Range::Positive(),
                  "new keyframe after this rotation from the last one"),
      NumberField("min_tracked_fraction", &C::min_tracked_fraction, "-", Range::Closed(0.0, 1.0),
                  "new keyframe when inliers fall below this fraction of the keyframe's points"),
  };
}

std::vector<Field<frontend::FrontendConfig>> FrontendFields() {
  using C = frontend::FrontendConfig;
  return Concat<C>({
      Section("orb", &C::orb, OrbFields()),
      Section("stereo", &C::stereo, StereoFields()),
      Section("tracking", &C::tracking, TrackingFields()),
      Section("keyframe", &C::keyframe, KeyframeFields()),
  });
}

std::vector<Field<backend::BackendConfig>> BackendFields() {
  using C = backend::BackendConfig;
  return {
      ChoiceField("init", &C::init,
                  {{backend::InitMode::kChordal, "chordal"}, {backend::InitMode::kAsGiven, "file"}},
                  "initial estimate: chordal relaxation, or the graph's own poses"),
      ChoiceField("loop_loss", &C::loop_loss,
                  {{backend::LossKind::kNone, "none"},
                   {backend::LossKind::kHuber, "huber"},
                   {backend::LossKind::kCauchy, "cauchy"}},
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
      NumberField("gnc_max_steps", &C::gnc_max_steps, "-", Range::AtLeast(1.0),
                  "GNC: outer steps at most"),
      NumberField("gnc_step_iterations", &C::gnc_step_iterations, "-", Range::AtLeast(1.0),
                  "GNC: Levenberg-Marquardt iterations per outer step at most"),
      NumberField("gnc_function_tolerance", &C::gnc_function_tolerance, "-", Range::Positive(),
                  "GNC: relative cost decrease that ends a step"),
      NumberField("readmit_chi2_factor", &C::readmit_chi2_factor, "-", Range::AtLeast(1.0),
                  "rejected loops below this times the threshold get a re-admission solve"),
      NumberField("readmit_max", &C::readmit_max, "-", Range::AtLeast(0.0),
                  "re-admission solves at most, nearest to the threshold first"),
      NumberField("max_iterations", &C::max_iterations, "-", Range::AtLeast(1.0),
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
      NumberField("num_threads", &C::num_threads, "-", Range::AtLeast(1.0),
                  "Ceres threads for the Jacobian evaluation"),
  };
}

std::vector<Field<loop::RetrievalConfig>> RetrievalFields() {
  using C = loop::RetrievalConfig;
  return {
      NumberField("max_results", &C::max_results, "-", Range::AtLeast(1.0),
                  "database results kept per query"),
      NumberField("min_gap_s", &C::min_gap_s, "s", Range::AtLeast(0.0),
                  "candidates are at least this much older than the query"),
      NumberField("alpha", &C::alpha, "-", Range::Closed(0.0, 1.0),
                  "keep candidates scoring at least alpha times the normaliser"),
      NumberField("min_ns", &C::min_ns, "-", Range::AtLeast(0.0),
                  "score with the previous keyframe below this: LOW_NSS_FACTOR"),
      NumberField("ns_floor", &C::ns_floor, "-", Range::AtLeast(0.0),
                  "normaliser = max(ns, ns_floor); 0 keeps DLoopDetector's rule"),
      NumberField("max_island_gap_s", &C::max_island_gap_s, "s", Range::Positive(),
                  "consecutive island members are less than this apart"),
      NumberField("min_island_span_s", &C::min_island_span_s, "s", Range::AtLeast(0.0),
                  "an island is kept when it spans at least this"),
      NumberField("k", &C::k, "-", Range::AtLeast(0.0),
                  "temporal consistency: the chain must be strictly longer than k islands"),
      NumberField("max_group_gap_s", &C::max_group_gap_s, "s", Range::AtLeast(0.0),
                  "consecutive islands of a chain overlap or are within this"),
      NumberField("max_query_gap_s", &C::max_query_gap_s, "s", Range::Positive(),
                  "the chain resets when queries are further apart than this"),
      NumberField("dislocal_frames", &C::dislocal_frames, "entries", Range::AtLeast(0.0),
                  "faithful/mono: candidates are this many entries older than the query"),
      NumberField("max_intragroup_gap_frames", &C::max_intragroup_gap_frames, "entries",
                  Range::AtLeast(1.0), "faithful/mono: island members differ by less than this"),
      NumberField("min_island_span_frames", &C::min_island_span_frames, "entries",
                  Range::AtLeast(1.0), "faithful/mono: an island spans at least this many"),
      NumberField("max_group_gap_frames", &C::max_group_gap_frames, "entries", Range::AtLeast(0.0),
                  "faithful/mono: island-to-island gap of a consistent chain"),
      NumberField("max_query_gap_frames", &C::max_query_gap_frames, "entries", Range::AtLeast(1.0),
                  "faithful/mono: query-to-query gap before the chain resets"),
  };
}

std::vector<Field<loop::GeometryConfig>> GeometryFields() {
  using C = loop::GeometryConfig;
  return {
      NumberField("ratio", &C::ratio, "-", Range::Closed(0.0, 1.0),
                  "nearest / second-nearest ratio of the 4-way matching"),
      NumberField("min_matches", &C::min_matches, "-", Range::AtLeast(4.0),
                  "matches needed at every stage (left, right, both, depth band)"),
      NumberField("min_depth_m", &C::min_depth_m, "m", Range::AtLeast(0.0),
                  "candidate points are kept beyond this depth"),
      NumberField("max_depth_m", &C::max_depth_m, "m", Range::Positive(),
                  "and nearer than this depth"),
      NumberField("ransac_threshold_px", &C::ransac_threshold_px, "px", Range::Positive(),
                  "PnP RANSAC inlier threshold (times the octave's scale)"),
      NumberField("ransac_iterations", &C::ransac_iterations, "-", Range::AtLeast(1.0),
                  "PnP RANSAC hypotheses at most"),
      NumberField("ransac_confidence", &C::ransac_confidence, "-", Range::Closed(0.0, 1.0),
                  "PnP RANSAC confidence of one all-inlier sample"),
      NumberField("min_inliers", &C::min_inliers, "-", Range::AtLeast(4.0),
                  "inliers a loop needs after refinement"),
      NumberField("min_inlier_ratio", &C::min_inlier_ratio, "-", Range::Closed(0.0, 1.0),
                  "inliers over the points in the depth band"),
      NumberField("pixel_sigma_px", &C::pixel_sigma_px, "px", Range::Positive(),
                  "std. dev. of a keypoint position at octave 0 (times the octave's scale)"),
      NumberField("disparity_sigma_px", &C::disparity_sigma_px, "px", Range::Positive(),
                  "std. dev. of a stored sub-pixel disparity"),
      NumberField("outlier_chi2", &C::outlier_chi2, "-", Range::Positive(),
                  "chi-square (3 dof) of an inlier after refinement"),
      NumberField("huber_delta", &C::huber_delta, "-", Range::Positive(),
                  "Huber threshold on the whitened residual norm"),
      NumberField("refine_rounds", &C::refine_rounds, "-", Range::AtLeast(1.0),
                  "outlier classification rounds of the refinement"),
      NumberField("refine_iterations", &C::refine_iterations, "-", Range::AtLeast(1.0),
                  "Gauss-Newton iterations per refinement round"),
      NumberField("max_entries_tried", &C::max_entries_tried, "-", Range::AtLeast(1.0),
                  "best entries of the island verified before giving up"),
      NumberField("f_threshold_px", &C::f_threshold_px, "px", Range::Positive(),
                  "mono: epipolar distance inlier threshold"),
      NumberField("f_iterations", &C::f_iterations, "-", Range::AtLeast(1.0),
                  "mono: fundamental-matrix RANSAC iterations at most"),
      NumberField("f_confidence", &C::f_confidence, "-", Range::Closed(0.0, 1.0),
                  "mono: fundamental-matrix RANSAC confidence"),
  };
}

std::vector<Field<loop::LoopConfig>> LoopFields() {
  using C = loop::LoopConfig;
  return Concat<C>({
      {ChoiceField("mode", &C::mode,
                   {{loop::Mode::kImproved, "improved"},
                    {loop::Mode::kFaithful, "faithful"},
                    {loop::Mode::kMono, "mono"}},
                   "improved (seconds, RANSAC PnP, SE(3) + information), faithful "
                   "(StereoLoopDetector as released) or mono (DLoopDetector)")},
      Section("retrieval", &C::retrieval, RetrievalFields()),
      Section("geometry", &C::geometry, GeometryFields()),
  });
}

}  // namespace

std::vector<Field<FurrowConfig>> FurrowTable() {
  return Concat<FurrowConfig>({
      Section("dataset", &FurrowConfig::dataset, DatasetFields()),
      Section("frontend", &FurrowConfig::frontend, FrontendFields()),
      Section("loop", &FurrowConfig::loop, LoopFields()),
      Section("backend", &FurrowConfig::backend, BackendFields()),
      Section("pipeline", &FurrowConfig::pipeline, PipelineFields()),
  });
}

}  // namespace furrow::config
