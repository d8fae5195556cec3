// loops.csv, the JSON and text summaries of `furrow loops` (loops_report.hpp).
#include "furrow/report/loops_report.hpp"

#include <cmath>
#include <sstream>
#include <unordered_map>

#include "furrow/core/format.hpp"
#include "furrow/core/json.hpp"

namespace furrow::report {
namespace {

constexpr loop::LoopStatus kStatuses[] = {loop::LoopStatus::kLoopDetected,
                                          loop::LoopStatus::kCloseMatchesOnly,
                                          loop::LoopStatus::kNoDbResults,
                                          loop::LoopStatus::kLowNssFactor,
                                          loop::LoopStatus::kLowScores,
                                          loop::LoopStatus::kNoGroups,
                                          loop::LoopStatus::kNoTemporalConsistency,
                                          loop::LoopStatus::kNoGeometricalConsistency};

/// {"count": n, "median": ..., "mean": ..., "p90": ..., ["p95": ...,] "max": ...}, on one line;
/// the statistics null without a sample.
void WriteStats(JsonWriter* json, const std::string& key, const SampleStats& s, bool with_p95) {
  const auto num = [&](const char* name, double v) {
    json->Number(name, s.count > 0 ? std::optional<double>(v) : std::nullopt);
  };
  json->BeginObject(key, JsonWriter::Layout::kInline);
  json->Integer("count", static_cast<long long>(s.count));
  num("median", s.median);
  num("mean", s.mean);
  num("p90", s.p90);
  if (with_p95) num("p95", s.p95);
  num("max", s.max);
  json->EndObject();
}

std::string Percent(std::optional<double> v) {
  return v ? Fixed(100.0 * *v, 1) + " %" : std::string("n/a");
}

}  // namespace

void Evaluate(const eval::LoopMetricsConfig& config, LoopsRun* run) {
  std::unordered_map<std::int64_t, std::size_t> index;
  std::vector<eval::MetricsKeyframe> keyframes;
  bool any_gt = false;
  for (std::size_t i = 0; i < run->keyframes.size(); ++i) {
    const slam::KeyframeRecord& kf = run->keyframes[i];
    index[kf.id] = i;
    keyframes.push_back({kf.id, kf.t_s, kf.T_w_c_gt});
    any_gt = any_gt || kf.T_w_c_gt.has_value();
  }
  std::vector<eval::LoopDetection> detections;
  run->checks.assign(run->results.size(), std::nullopt);
  for (std::size_t i = 0; i < run->results.size(); ++i) {
    const loop::LoopResult& r = run->results[i];
    if (r.status == loop::LoopStatus::kLoopDetected) {
      detections.push_back({r.query_id, r.match_id, r.has_pose, r.T_m_q});
    }
    if (!r.has_match) continue;
    const std::optional<Pose>& q = run->keyframes[index.at(r.query_id)].T_w_c_gt;
    const std::optional<Pose>& m = run->keyframes[index.at(r.match_id)].T_w_c_gt;
    if (q && m) run->checks[i] = eval::CheckDetection(*q, *m, r.has_pose, r.T_m_q, config);
  }
  if (any_gt) run->metrics = eval::EvaluateLoops(keyframes, detections, config);
}

std::vector<std::pair<std::string, SampleStats>> StageTimes(
    const std::vector<loop::LoopResult>& results) {
  std::vector<double> bow, query, retrieval, total, geometry;
  for (const loop::LoopResult& r : results) {
    bow.push_back(r.times.bow_ms);
    query.push_back(r.times.query_ms);
    retrieval.push_back(r.times.retrieval_ms);
    total.push_back(r.times.bow_ms + r.times.query_ms + r.times.retrieval_ms);
    if (r.times.geometry_ms > 0.0) geometry.push_back(r.times.geometry_ms);
  }
  return {{"bow", Summarise(bow)},
          {"query", Summarise(query)},
          {"retrieval", Summarise(retrieval)},
          {"retrieval_total", Summarise(total)},
          {"geometry", Summarise(geometry)}};
}

/// Stereo-matched features of the queries.
SampleStats FeatureStats(const std::vector<loop::LoopResult>& results) {
  std::vector<double> n;
  for (const loop::LoopResult& r : results)
    n.push_back(r.features);
  return Summarise(n);
}

std::vector<std::pair<std::string, int>> StatusCounts(
    const std::vector<loop::LoopResult>& results) {
  std::vector<std::pair<std::string, int>> counts;
  for (loop::LoopStatus s : kStatuses) {
    int n = 0;
    for (const loop::LoopResult& r : results)
      n += r.status == s ? 1 : 0;
    counts.emplace_back(loop::ToString(s), n);
  }
  return counts;
}

std::string LoopsCsv(const LoopsRun& run) {
  std::ostringstream s;
  s << "query_id,query_frame,query_t_s,status,match_id,match_frame,match_t_s,db_results,ns,"
       "above_alpha,best_normalised,islands,island_first,island_last,island_score,chain,"
       "entries_tried,matches_left,matches_right,four_way,in_band,ransac_inliers,inliers,rms_px,"
       "tx,ty,tz,qx,qy,qz,qw,gt_distance_m,distance_error_m,translation_error_m,"
       "rotation_error_deg,correct,bow_ms,query_ms,retrieval_ms,geometry_ms,features\n";
  std::unordered_map<std::int64_t, std::size_t> frame_of;
  for (const slam::KeyframeRecord& kf : run.keyframes)
    frame_of[kf.id] = kf.frame_index;
  for (std::size_t i = 0; i < run.results.size(); ++i) {
    const loop::LoopResult& r = run.results[i];
    const loop::RetrievalDiagnostics& d = r.retrieval;
    const loop::GeometryDiagnostics& g = r.geometry;
    s << r.query_id << ',' << frame_of.at(r.query_id) << ',' << Fixed(r.query_t_s, 6) << ','
      << loop::ToString(r.status) << ',';
    if (r.has_match) {
      s << r.match_id << ',' << frame_of.at(r.match_id) << ',' << Fixed(r.match_t_s, 6);
    } else {
      s << ",,";
    }
    s << ',' << d.db_results << ',' << General(d.ns, 6) << ',' << d.above_alpha << ','
      << General(d.best_normalised, 6) << ',' << d.islands << ',' << d.island_first << ','
      << d.island_last << ',' << General(d.island_score, 6) << ',' << d.chain << ','
      << r.entries_tried << ',' << g.matches_left << ',' << g.matches_right << ',' << g.four_way
      << ',' << g.in_band << ',' << g.ransac_inliers << ',' << g.inliers << ','
      << Fixed(g.rms_px, 4);
    if (r.has_pose) {
      const Eigen::Vector3d& t = r.T_m_q.translation();
      const Eigen::Quaterniond& q = r.T_m_q.quaternion();
      for (double v : {t.x(), t.y(), t.z(), q.x(), q.y(), q.z(), q.w()})
        s << ',' << General(v, 9);
    } else {
      s << ",,,,,,,";
    }
    const std::optional<eval::DetectionCheck>& c =
        run.checks.empty() ? std::nullopt : run.checks[i];
    s << ',' << (c ? General(c->gt_distance_m, 6) : "");
    for (double v : {c ? c->distance_error_m : 0.0, c ? c->translation_error_m : 0.0,
                     c ? c->rotation_error_deg : 0.0}) {
      s << ',' << (c && r.has_pose ? General(v, 6) : "");
    }
    s << ',' << (c && r.status == loop::LoopStatus::kLoopDetected ? (c->correct ? "1" : "0") : "");
    for (double v : {r.times.bow_ms, r.times.query_ms, r.times.retrieval_ms, r.times.geometry_ms})
      s << ',' << Fixed(v, 4);
    s << ',' << r.features << '\n';
  }
  return s.str();
}

std::string LoopsJson(const LoopsRun& run) {
  using Layout = JsonWriter::Layout;
  JsonWriter j;
  j.BeginObject("", Layout::kInline);
  j.String("log", run.log);
  j.String("mode", loop::ToString(run.mode));
  j.String("keyframe_source", run.keyframe_source);
  j.Integer("frames", static_cast<long long>(run.frames));
  j.Integer("keyframes", static_cast<long long>(run.keyframes.size()));
  int detections = 0;
  for (const loop::LoopResult& r : run.results)
    detections += r.status == loop::LoopStatus::kLoopDetected ? 1 : 0;
  j.Integer("detections", detections);
  const eval::LoopMetrics* m = run.metrics ? &*run.metrics : nullptr;
  const auto count = [&](const char* key, int v) {
    if (m) {
      j.Integer(key, v);
    } else {
      j.Null(key);
    }
  };
  count("evaluated", m ? m->evaluated : 0);
  count("correct", m ? m->correct : 0);
  count("wrong", m ? m->wrong : 0);
  j.Number("precision", m ? m->precision : std::nullopt);
  j.Number("recall", m ? m->recall : std::nullopt);
  count("revisit_keyframes", m ? m->revisit_keyframes : 0);
  j.Number("recall_same_way", m ? m->recall_same_way : std::nullopt);
  count("same_way_revisit_keyframes", m ? m->same_way_keyframes : 0);
  WriteStats(&j, "features_per_keyframe", FeatureStats(run.results), false);
  const SampleStats none;
  WriteStats(&j, "distance_error_m", m ? m->distance_error_m : none, false);
  WriteStats(&j, "translation_error_m", m ? m->translation_error_m : none, false);
  WriteStats(&j, "rotation_error_deg", m ? m->rotation_error_deg : none, false);
  WriteStats(&j, "gt_distance_m", m ? m->gt_distance_m : none, false);
  j.BeginArray("revisit_events");
  for (std::size_t i = 0; m && i < m->events.size(); ++i) {
    const eval::RevisitEvent& e = m->events[i];
    j.BeginObject();
    j.Number("t_first", e.t_first);
    j.Number("t_last", e.t_last);
    j.NumberArray("revisits_t", {e.ref_t_first, e.ref_t_last});
    j.Bool("same_direction", e.same_direction);
    j.Integer("keyframes", e.keyframes);
    j.Integer("correct", e.correct);
    j.EndObject();
  }
  j.EndArray();
  j.BeginObject("status_counts");
  for (const auto& [name, n] : StatusCounts(run.results))
    j.Integer(name, n);
  j.EndObject();
  j.BeginObject("timing_ms");
  for (const auto& [name, stats] : StageTimes(run.results))
    WriteStats(&j, name, stats, true);
  j.EndObject();
  j.Number("keyframes_s", run.keyframes_s);
  j.Number("detection_s", run.detection_s);
  j.EndObject();
  return j.str() + "\n";
}

std::string LoopsText(const LoopsRun& run) {
  std::ostringstream s;
  s << "loops: " << run.log << ", " << run.frames << " frames, " << run.keyframes.size()
    << " keyframes (" << run.keyframe_source << "), mode " << loop::ToString(run.mode) << "\n";
  int detections = 0;
  for (const loop::LoopResult& r : run.results)
    detections += r.status == loop::LoopStatus::kLoopDetected ? 1 : 0;
  s << "detections " << detections;
  if (run.metrics) {
    const eval::LoopMetrics& m = *run.metrics;
    s << ": " << m.correct << " correct, " << m.wrong << " wrong, precision "
      << Percent(m.precision) << ", recall " << Percent(m.recall) << " of " << m.revisit_keyframes
      << " revisiting keyframes\n";
    s << "  recall " << Percent(m.recall_same_way) << " of the " << m.same_way_keyframes
      << " that revisit a place seen the same way\n";
    const auto row = [&](const char* name, const SampleStats& st, double unit, const char* u) {
      s << "  " << name << " [" << u << "]: ";
      if (st.count == 0) {
        s << "n/a (no sample)\n";
        return;
      }
      s << "median " << Fixed(st.median * unit, 3) << ", mean " << Fixed(st.mean * unit, 3)
        << ", p90 " << Fixed(st.p90 * unit, 3) << ", max " << Fixed(st.max * unit, 3) << " ("
        << st.count << ")\n";
    };
    row("distance error   ", m.distance_error_m, 100.0, "cm");
    row("translation error", m.translation_error_m, 100.0, "cm");
    row("rotation error   ", m.rotation_error_deg, 1.0, "deg");
    row("gt distance      ", m.gt_distance_m, 1.0, "m");
    int found[2] = {0, 0}, total[2] = {0, 0};
    for (const eval::RevisitEvent& e : m.events) {
      ++total[e.same_direction];
      found[e.same_direction] += e.correct > 0 ? 1 : 0;
    }
    s << "revisit stretches with a correct loop: " << found[1] << " of " << total[1]
      << " driven the same way, " << found[0] << " of " << total[0] << " the opposite way\n";
    for (const eval::RevisitEvent& e : m.events) {
      s << "  " << Fixed(e.t_first, 1) << ".." << Fixed(e.t_last, 1) << " s over "
        << Fixed(e.ref_t_first, 1) << ".." << Fixed(e.ref_t_last, 1) << " s, "
        << (e.same_direction ? "same way" : "opposite") << ": " << e.correct << " of "
        << e.keyframes << " keyframes closed" << (e.correct > 0 ? "" : "  <- missed") << "\n";
    }
  } else {
    s << " (no ground truth: no precision or errors)\n";
  }
  s << "statuses:";
  for (const auto& [name, n] : StatusCounts(run.results))
    if (n > 0) s << " " << name << " " << n;
  s << "\ntiming per keyframe [ms] (median / p95):";
  for (const auto& [name, st] : StageTimes(run.results))
    s << " " << name << " " << Fixed(st.median, 2) << " / " << Fixed(st.p95, 2);
  const SampleStats features = FeatureStats(run.results);
  s << "\nstereo features per keyframe: median " << Fixed(features.median, 0) << ", min "
    << Fixed(features.min, 0) << ", p90 " << Fixed(features.p90, 0);
  s << "\nkeyframes made in " << Fixed(run.keyframes_s, 1) << " s, detection "
    << Fixed(run.detection_s, 1) << " s\n";
  return s.str();
}

}  // namespace furrow::report
