// Config of the loop detector (ALGORITHM.md 4-6): plain data with inline defaults, filled from
// YAML by config/. Improved mode uses the *_s fields (seconds, from keyframe stamps); faithful
// and mono modes reproduce StereoLoopDetector / DLoopDetector and use the *_frames fields, counted
// in database entries (one entry per processed keyframe, as the released code counts frames).
// Each struct's YAML keys (key, unit, range, one-line doc) are declared once, by the *Fields()
// function after it, defined in loop/src/config_fields.cpp.
#pragma once

#include <cstdint>
#include <vector>

#include "furrow/core/config_fields.hpp"
#include "furrow/core/enum_names.hpp"

namespace furrow::loop {

enum class Mode {
  kImproved,  ///< seconds, RANSAC PnP with rectified intrinsics, SE(3) + information (default)
  kFaithful,  ///< released StereoLoopDetector: frame counts, plain iterative PnP, SLD quirks
  kMono,      ///< DLoopDetector's monocular check (fundamental-matrix RANSAC), frame counts
};
/// The modes' names in config files, reports and on the command line.
inline constexpr EnumName<Mode> kModeNames[] = {
    {Mode::kImproved, "improved"}, {Mode::kFaithful, "faithful"}, {Mode::kMono, "mono"}};
const char* ToString(Mode mode);  ///< its name in kModeNames

/// Stages 2-5: database query, normalised score, islands, temporal consistency.
struct RetrievalConfig {
  int max_results = 500;           ///< database results kept per query
  double min_gap_s = 20.0;         ///< candidates are older than query t_s - min_gap_s, seconds
  double alpha = 0.3;              ///< keep candidates with score >= alpha * normaliser
  double min_ns = 0.005;           ///< ns (score with the previous keyframe) below: LOW_NSS_FACTOR
  double ns_floor = 0.0;           ///< normaliser = max(ns, ns_floor); 0 = DLD (ALGORITHM.md 6.11)
  double max_island_gap_s = 3.0;   ///< consecutive island members less than this apart, seconds
  double min_island_span_s = 1.0;  ///< island kept when t_last - t_first >= this, seconds
  int k = 5;                       ///< temporal chain must be strictly longer than k islands
  double max_group_gap_s = 3.0;    ///< consistent islands overlap or are within this, seconds
  double max_query_gap_s = 2.0;    ///< chain resets when queries are further apart, seconds
  // Faithful and mono modes (DLD's frame counts, SLD demo at 10 Hz).
  int dislocal_frames = 200;           ///< candidates have entry id < query id - this
  int max_intragroup_gap_frames = 30;  ///< consecutive island ids differ by less than this
  int min_island_span_frames = 10;     ///< island kept when last - first + 1 >= this
  int max_group_gap_frames = 30;       ///< island-to-island gap for consistency, entries
  int max_query_gap_frames = 20;       ///< query-to-query gap before the chain resets, entries
};
/// Keys of section loop.retrieval.
std::vector<Field<RetrievalConfig>> RetrievalFields();

/// Stage 6: geometric verification.
struct GeometryConfig {
  double ratio = 0.6;         ///< nearest / second-nearest Hamming ratio of the 4-way matching
  int min_matches = 20;       ///< needed by M_L, M_R, their intersection and the depth band
  double min_depth_m = 0.4;   ///< candidate points kept with min_depth_m < Z < max_depth_m, m
  double max_depth_m = 50.0;  ///< far end of the depth band, metres
  double scale_factor = 1.2;  ///< ORB pyramid scale (frontend OrbConfig), for octave scaling
  // RANSAC PnP (improved mode).
  double ransac_threshold_px = 3.0;  ///< left-image reprojection inlier threshold, x s^octave, px
  int ransac_iterations = 300;       ///< maximum hypotheses (adaptive stop at the confidence)
  double ransac_confidence = 0.99;   ///< probability of one all-inlier sample
  std::uint64_t seed = 1;            ///< RANSAC sample generator seed (per-query seed derived)
  int min_inliers = 20;              ///< inliers after refinement
  double min_inlier_ratio = 0.3;     ///< inliers / points in the depth band
  // Refinement (stereo reprojection in the query pair, frontend RefineStereoPose).
  double pixel_sigma_px = 1.0;      ///< std. dev. of a keypoint position at octave 0 (x s^octave)
  double disparity_sigma_px = 0.3;  ///< std. dev. of a stored (sub-pixel) disparity, pixels
  double outlier_chi2 = 7.815;      ///< chi-square (3 DoF, 95 %) of an inlier after refinement
  double huber_delta = 2.796;       ///< Huber threshold on the whitened residual norm
  int refine_rounds = 4;            ///< outlier classification rounds
  int refine_iterations = 5;        ///< Gauss-Newton iterations per round
  int max_entries_tried = 3;        ///< best entries of the island verified before giving up
  /// After a loop, a query within max_query_gap_s of it also tries, right after the best, the
  /// database result nearest to where the loop predicts, if within this (the loop's match stamp
  /// plus the time since its query), seconds; 0 disables. A revisit is driven as a stretch: once
  /// closed, its next place is known better than an aliased score can say.
  double track_window_s = 1.0;
  // Mono mode (DLD GEOM_EXHAUSTIVE, DVision FSolver).
  // min_matches plays DLD's min_Fpoints (matches and F inliers; the SLD demo's 20).
  double f_threshold_px = 2.0;  ///< epipolar distance inlier threshold, pixels
  int f_iterations = 500;       ///< F-RANSAC maximum iterations
  double f_confidence = 0.99;   ///< F-RANSAC confidence
};
/// Keys of section loop.geometry (scale_factor and seed are the pipeline's, not keys).
std::vector<Field<GeometryConfig>> GeometryFields();

struct LoopConfig {
  Mode mode = Mode::kImproved;  ///< improved | faithful | mono
  RetrievalConfig retrieval;
  GeometryConfig geometry;
};
/// Keys of section loop: mode, retrieval.*, geometry.*.
std::vector<Field<LoopConfig>> LoopFields();

}  // namespace furrow::loop
