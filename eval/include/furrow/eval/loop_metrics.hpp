// Loop-detection metrics of `furrow loops` and of the run ledger, I/O free. In: the keyframes
// (stamp, ground truth T_w_c when known) and the detections (query, match, estimated T_m_q). Out:
// each detection judged against the ground truth, precision, recall over the keyframes that revisit
// an older place, the revisit stretches and the error distributions (median, mean, p90, max).
// A detection is correct when the ground-truth cameras are within gt_radius_m and, when it has a
// pose, ||t_est - t_gt|| of T_m_q is below max_translation_error_m (mono mode has no pose).
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "furrow/core/pose.hpp"
#include "furrow/core/statistics.hpp"

namespace furrow::eval {

struct LoopMetricsConfig {
  double gt_radius_m = 2.0;              ///< ground-truth camera distance of a true revisit, m
  double max_translation_error_m = 1.0;  ///< largest ||t_est - t_gt|| of a correct loop, m
  double min_gap_s = 20.0;   ///< a revisit is of a keyframe at least this much older, seconds
  double event_gap_s = 3.0;  ///< revisiting keyframes closer in time form one stretch, seconds
  double max_reference_jump_s = 5.0;  ///< a stretch ends where the older place jumps more, s
  double max_view_angle_deg = 30.0;   ///< revisit views within this of equal or opposite, deg
  /// Ground truth with positions only (GNSS): a loop is judged by its distance error (the
  /// paper's | ||t_est|| - ||t_gt|| |) against max_translation_error_m; its translation and
  /// rotation errors are NaN; every revisit counts as seen the same way.
  bool position_only = false;
};

struct MetricsKeyframe {
  std::int64_t id = 0;
  double t_s = 0.0;
  std::optional<Pose> T_w_c;  ///< ground truth of the left camera; none when not covered
};

struct LoopDetection {
  std::int64_t query_id = 0;
  std::int64_t match_id = 0;
  bool has_pose = false;  ///< T_m_q estimated (not in mono mode)
  Pose T_m_q;             ///< query camera in the match camera
};

/// One detection against the ground truth; the errors are set when evaluated and has_pose.
struct DetectionCheck {
  bool evaluated = false;            ///< both keyframes have ground truth
  bool correct = false;              ///< see the file comment
  double gt_distance_m = 0.0;        ///< ||t|| of the ground-truth T_m_q
  double distance_error_m = 0.0;     ///< | ||t_est|| - ||t_gt|| | (the paper's metric)
  double translation_error_m = 0.0;  ///< ||t_est - t_gt||
  double rotation_error_deg = 0.0;   ///< angle of T_gt^-1 T_est
};

/// A revisit: a stretch of keyframes that drive over an older stretch of the path the same way
/// (or the opposite way): consecutive ones are less than event_gap_s apart and revisit places of
/// the older path less than max_reference_jump_s apart. A place covered several times before,
/// the same way, is one stretch. Ids in time order.
struct RevisitEvent {
  std::int64_t first_id = 0, last_id = 0;
  double t_first = 0.0, t_last = 0.0;
  double ref_t_first = 0.0, ref_t_last = 0.0;  ///< span of the revisited keyframes' stamps
  int keyframes = 0;                           ///< revisiting keyframes in the stretch
  int correct = 0;             ///< correct detections from it into the revisited span
  bool same_direction = true;  ///< driven the same way as before (else the opposite way)
};

struct LoopMetrics {
  int keyframes = 0;
  int detections = 0;
  int evaluated = 0;  ///< detections whose two keyframes have ground truth
  int correct = 0, wrong = 0;
  std::optional<double> precision;  ///< correct / evaluated; none without evaluated detections
  std::optional<double> recall;     ///< revisiting keyframes with a correct detection / all
  int revisit_keyframes = 0;        ///< keyframes revisiting an older one (core/revisit.hpp)
  int recalled_keyframes = 0;
  /// The same over the keyframes that revisit an older one seen the same way (optical axes
  /// within max_view_angle_deg): the places a forward camera can recognise.
  std::optional<double> recall_same_way;
  int same_way_keyframes = 0, same_way_recalled = 0;
  std::vector<RevisitEvent> events;
  std::vector<DetectionCheck> checks;  ///< per detection, in input order
  SampleStats distance_error_m, translation_error_m, rotation_error_deg;  ///< evaluated, with pose
  SampleStats gt_distance_m;  ///< of every evaluated detection
};

/// Keyframes in time order; detections refer to their ids (unknown ids are not evaluated).
LoopMetrics EvaluateLoops(const std::vector<MetricsKeyframe>& keyframes,
                          const std::vector<LoopDetection>& detections,
                          const LoopMetricsConfig& config = {});

/// The ground-truth check of one pair (query and match ground truth given).
DetectionCheck CheckDetection(const Pose& T_w_q, const Pose& T_w_m, bool has_pose,
                              const Pose& T_m_q, const LoopMetricsConfig& config);

}  // namespace furrow::eval
