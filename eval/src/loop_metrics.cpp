// Loop-detection metrics against ground truth (loop_metrics.hpp).
#include "furrow/eval/loop_metrics.hpp"
#include "furrow/core/angles.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>

#include "furrow/core/revisit.hpp"

namespace furrow::eval {
namespace {

/// What a keyframe revisits (furrow::ClassifyRevisit, 3D distances): whether it revisits any
/// older keyframe with ground truth, and the stamps of those seen the same way and the opposite
/// way.
struct KeyframeRevisits {
  bool any = false;
  std::vector<double> ref_t[2];  ///< [1]: same way, [0]: opposite
};

std::vector<KeyframeRevisits> Revisits(const std::vector<MetricsKeyframe>& keyframes,
                                       const LoopMetricsConfig& config) {
  const RevisitCriteria criteria{config.gt_radius_m, config.min_gap_s, config.max_view_angle_deg,
                                 /*horizontal=*/false};
  std::vector<KeyframeRevisits> out(keyframes.size());
  for (std::size_t i = 0; i < keyframes.size(); ++i) {
    if (!keyframes[i].T_w_c) continue;
    for (std::size_t j = 0; j < i; ++j) {
      if (!keyframes[j].T_w_c) continue;
      const Revisit r = ClassifyRevisit(keyframes[j].t_s, *keyframes[j].T_w_c, keyframes[i].t_s,
                                        *keyframes[i].T_w_c, criteria);
      if (r == Revisit::kNone) continue;
      out[i].any = true;
      if (r == Revisit::kSameWay) out[i].ref_t[1].push_back(keyframes[j].t_s);
      if (r == Revisit::kOppositeWay) out[i].ref_t[0].push_back(keyframes[j].t_s);
    }
  }
  return out;
}

/// Two consecutive revisiting keyframes continue one stretch when they revisit places of the
/// older path at most max_reference_jump_s apart.
bool Continues(const std::vector<double>& previous, const std::vector<double>& current,
               const LoopMetricsConfig& config) {
  for (double r : current)
    for (double p : previous)
      if (std::abs(r - p) <= config.max_reference_jump_s) return true;
  return false;
}

/// Runs of keyframes revisiting the same (or the opposite) way; a run ends at a gap of
/// event_gap_s or more in time, or where the older place revisited jumps (Continues).
void GroupEvents(const std::vector<MetricsKeyframe>& keyframes,
                 const std::vector<KeyframeRevisits>& revisits, bool same,
                 const LoopMetricsConfig& config, std::vector<RevisitEvent>* events) {
  const std::vector<double>* previous = nullptr;
  RevisitEvent* e = nullptr;
  for (std::size_t i = 0; i < keyframes.size(); ++i) {
    const std::vector<double>& refs = revisits[i].ref_t[same ? 1 : 0];
    if (refs.empty()) continue;
    const MetricsKeyframe& kf = keyframes[i];
    const auto [lo, hi] = std::minmax_element(refs.begin(), refs.end());
    if (e == nullptr || kf.t_s - e->t_last >= config.event_gap_s ||
        !Continues(*previous, refs, config)) {
      events->push_back({kf.id, kf.id, kf.t_s, kf.t_s, *lo, *hi, 0, 0, same});
      e = &events->back();
    }
    e->last_id = kf.id;
    e->t_last = kf.t_s;
    e->ref_t_first = std::min(e->ref_t_first, *lo);
    e->ref_t_last = std::max(e->ref_t_last, *hi);
    ++e->keyframes;
    previous = &refs;
  }
}

/// Credits a correct detection (query, match stamp) to the stretches it lies in.
void Credit(std::int64_t query_id, double match_t_s, const LoopMetricsConfig& config,
            std::vector<RevisitEvent>* events) {
  for (RevisitEvent& e : *events) {
    if (query_id < e.first_id || query_id > e.last_id) continue;
    if (match_t_s < e.ref_t_first - config.max_reference_jump_s ||
        match_t_s > e.ref_t_last + config.max_reference_jump_s) {
      continue;
    }
    ++e.correct;
  }
}

}  // namespace

DetectionCheck CheckDetection(const Pose& T_w_q, const Pose& T_w_m, bool has_pose,
                              const Pose& T_m_q, const LoopMetricsConfig& config) {
  DetectionCheck c;
  c.evaluated = true;
  const Pose T_m_q_gt = T_w_m.Inverse() * T_w_q;
  c.gt_distance_m = T_m_q_gt.translation().norm();
  bool pose_ok = true;
  if (has_pose) {
    c.distance_error_m = std::abs(T_m_q.translation().norm() - c.gt_distance_m);
    if (config.position_only) {
      c.translation_error_m = c.rotation_error_deg = std::numeric_limits<double>::quiet_NaN();
      pose_ok = c.distance_error_m < config.max_translation_error_m;
    } else {
      c.translation_error_m = (T_m_q.translation() - T_m_q_gt.translation()).norm();
      c.rotation_error_deg = (T_m_q_gt.Inverse() * T_m_q).AngleRad() * kRadToDeg;
      pose_ok = c.translation_error_m < config.max_translation_error_m;
    }
  }
  c.correct = c.gt_distance_m < config.gt_radius_m && pose_ok;
  return c;
}

LoopMetrics EvaluateLoops(const std::vector<MetricsKeyframe>& keyframes,
                          const std::vector<LoopDetection>& detections,
                          const LoopMetricsConfig& config) {
  LoopMetrics m;
  m.keyframes = static_cast<int>(keyframes.size());
  m.detections = static_cast<int>(detections.size());
  std::unordered_map<std::int64_t, std::size_t> index;
  for (std::size_t i = 0; i < keyframes.size(); ++i)
    index[keyframes[i].id] = i;
  const std::vector<KeyframeRevisits> revisits = Revisits(keyframes, config);
  GroupEvents(keyframes, revisits, true, config, &m.events);
  GroupEvents(keyframes, revisits, false, config, &m.events);
  std::stable_sort(
      m.events.begin(), m.events.end(),
      [](const RevisitEvent& a, const RevisitEvent& b) { return a.t_first < b.t_first; });
  std::vector<bool> recalled(keyframes.size(), false);
  std::vector<double> distance, translation, rotation, gt_distance;
  for (const LoopDetection& d : detections) {
    DetectionCheck c;
    const auto q = index.find(d.query_id), mt = index.find(d.match_id);
    if (q != index.end() && mt != index.end() && keyframes[q->second].T_w_c &&
        keyframes[mt->second].T_w_c) {
      c = CheckDetection(*keyframes[q->second].T_w_c, *keyframes[mt->second].T_w_c, d.has_pose,
                         d.T_m_q, config);
      ++m.evaluated;
      m.correct += c.correct ? 1 : 0;
      m.wrong += c.correct ? 0 : 1;
      gt_distance.push_back(c.gt_distance_m);
      if (d.has_pose) {
        distance.push_back(c.distance_error_m);
        if (!config.position_only) {
          translation.push_back(c.translation_error_m);
          rotation.push_back(c.rotation_error_deg);
        }
      }
      if (c.correct) {
        recalled[q->second] = true;
        Credit(d.query_id, keyframes[mt->second].t_s, config, &m.events);
      }
    }
    m.checks.push_back(c);
  }
  for (std::size_t i = 0; i < keyframes.size(); ++i) {
    if (!revisits[i].any) continue;
    ++m.revisit_keyframes;
    m.recalled_keyframes += recalled[i] ? 1 : 0;
    if (revisits[i].ref_t[1].empty()) continue;
    ++m.same_way_keyframes;
    m.same_way_recalled += recalled[i] ? 1 : 0;
  }
  if (m.evaluated > 0) m.precision = static_cast<double>(m.correct) / m.evaluated;
  if (m.revisit_keyframes > 0) {
    m.recall = static_cast<double>(m.recalled_keyframes) / m.revisit_keyframes;
  }
  if (m.same_way_keyframes > 0) {
    m.recall_same_way = static_cast<double>(m.same_way_recalled) / m.same_way_keyframes;
  }
  m.distance_error_m = Summarise(distance);
  m.translation_error_m = Summarise(translation);
  m.rotation_error_deg = Summarise(rotation);
  m.gt_distance_m = Summarise(gt_distance);
  return m;
}

}  // namespace furrow::eval
