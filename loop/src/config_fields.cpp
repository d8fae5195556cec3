// The loop detector's config keys: YAML key, member, unit, valid range and one-line doc of
// each field of the structs in furrow/loop/config.hpp (their defaults are the structs' own).
#include "furrow/loop/config.hpp"

namespace furrow::loop {

std::vector<Field<RetrievalConfig>> RetrievalFields() {
  using C = RetrievalConfig;
  return {
      NumberField("max_results", &C::max_results, "-", Range::Closed(1.0, 1e5),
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
      NumberField("k", &C::k, "-", Range::Closed(0.0, 1000.0),
                  "temporal consistency: the chain must be strictly longer than k islands"),
      NumberField("max_group_gap_s", &C::max_group_gap_s, "s", Range::AtLeast(0.0),
                  "consecutive islands of a chain overlap or are within this"),
      NumberField("max_query_gap_s", &C::max_query_gap_s, "s", Range::Positive(),
                  "the chain resets when queries are further apart than this"),
      NumberField("dislocal_frames", &C::dislocal_frames, "entries", Range::Closed(0.0, 1e6),
                  "faithful/mono: candidates are this many entries older than the query"),
      NumberField("max_intragroup_gap_frames", &C::max_intragroup_gap_frames, "entries",
                  Range::Closed(1.0, 1e6),
                  "faithful/mono: island members differ by less than this"),
      NumberField("min_island_span_frames", &C::min_island_span_frames, "entries",
                  Range::Closed(1.0, 1e6), "faithful/mono: an island spans at least this many"),
      NumberField("max_group_gap_frames", &C::max_group_gap_frames, "entries",
                  Range::Closed(0.0, 1e6),
                  "faithful/mono: island-to-island gap of a consistent chain"),
      NumberField("max_query_gap_frames", &C::max_query_gap_frames, "entries",
                  Range::Closed(1.0, 1e6),
                  "faithful/mono: query-to-query gap before the chain resets"),
  };
}

std::vector<Field<GeometryConfig>> GeometryFields() {
  using C = GeometryConfig;
  return {
      NumberField("ratio", &C::ratio, "-", Range::Closed(0.0, 1.0),
                  "nearest / second-nearest ratio of the 4-way matching"),
      NumberField("min_matches", &C::min_matches, "-", Range::Closed(4.0, 1e5),
                  "matches needed at every stage (left, right, both, depth band)"),
      NumberField("min_depth_m", &C::min_depth_m, "m", Range::AtLeast(0.0),
                  "candidate points are kept beyond this depth"),
      NumberField("max_depth_m", &C::max_depth_m, "m", Range::Positive(),
                  "and nearer than this depth"),
      NumberField("ransac_threshold_px", &C::ransac_threshold_px, "px", Range::Positive(),
                  "PnP RANSAC inlier threshold (times the octave's scale)"),
      NumberField("ransac_iterations", &C::ransac_iterations, "-", Range::Closed(1.0, 1e5),
                  "PnP RANSAC hypotheses at most"),
      NumberField("ransac_confidence", &C::ransac_confidence, "-", Range::Open(0.0, 1.0),
                  "PnP RANSAC confidence of one all-inlier sample"),
      NumberField("min_inliers", &C::min_inliers, "-", Range::Closed(4.0, 1e5),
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
      NumberField("refine_rounds", &C::refine_rounds, "-", Range::Closed(1.0, 100.0),
                  "outlier classification rounds of the refinement"),
      NumberField("refine_iterations", &C::refine_iterations, "-", Range::Closed(1.0, 1000.0),
                  "Gauss-Newton iterations per refinement round"),
      NumberField("max_entries_tried", &C::max_entries_tried, "-", Range::Closed(1.0, 100.0),
                  "best entries of the island verified before giving up"),
      NumberField("track_window_s", &C::track_window_s, "s", Range::AtLeast(0.0),
                  "after a loop, also try the entry within this of where it predicts (0: off)"),
      NumberField("f_threshold_px", &C::f_threshold_px, "px", Range::Positive(),
                  "mono: epipolar distance inlier threshold"),
      NumberField("f_iterations", &C::f_iterations, "-", Range::Closed(1.0, 1e5),
                  "mono: fundamental-matrix RANSAC iterations at most"),
      NumberField("f_confidence", &C::f_confidence, "-", Range::Open(0.0, 1.0),
                  "mono: fundamental-matrix RANSAC confidence"),
  };
}

std::vector<Field<LoopConfig>> LoopFields() {
  using C = LoopConfig;
  return Concat<C>({
      {ChoiceField("mode", &C::mode, kModeNames,
                   "improved (seconds, RANSAC PnP, SE(3) + information), faithful "
                   "(StereoLoopDetector as released) or mono (DLoopDetector)")},
      Section("retrieval", &C::retrieval, RetrievalFields()),
      Section("geometry", &C::geometry, GeometryFields()),
  });
}

}  // namespace furrow::loop
