// keyframes.csv, loops.csv, metrics.json, run.yaml and the final graph of `furrow run`
// (run_outputs.hpp).
#include "furrow/report/run_report.hpp"

#include <cmath>
#include <cstdio>
#include <set>
#include <sstream>

#include "furrow/core/json.hpp"
#include "furrow/eval/json.hpp"
#include "furrow/eval/metrics.hpp"

namespace furrow::report {
namespace {

std::string Num(double v) {
  return JsonNumber(v);
}

/// A CSV number: shortest round-trip form, empty when not finite.
std::string Csv(double v) {
  return std::isfinite(v) ? JsonNumber(v) : std::string();
}

std::string CsvText(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

std::string PoseCsv(const Pose& p) {
  const Eigen::Vector3d& t = p.translation();
  const Eigen::Quaterniond& q = p.quaternion();
  return Csv(t.x()) + "," + Csv(t.y()) + "," + Csv(t.z()) + "," + Csv(q.x()) + "," + Csv(q.y()) +
         "," + Csv(q.z()) + "," + Csv(q.w());
}

const slam::LedgerEntry* FindEntry(const RunInfo& info, std::size_t loop) {
  if (!info.evaluation) return nullptr;
  for (const slam::LedgerEntry& e : info.evaluation->ledger)
    if (e.loop == loop) return &e;
  return nullptr;
}

std::string MetricsObject(const eval::LoopMetrics& m) {
  std::ostringstream j;
  j << "{\"detections\": " << m.detections << ", \"evaluated\": " << m.evaluated
    << ", \"correct\": " << m.correct << ", \"wrong\": " << m.wrong
    << ", \"precision\": " << (m.precision ? Num(*m.precision) : "null")
    << ", \"recall\": " << (m.recall ? Num(*m.recall) : "null")
    << ", \"revisit_keyframes\": " << m.revisit_keyframes
    << ", \"recalled_keyframes\": " << m.recalled_keyframes << ", \"translation_error_m_median\": "
    << (m.translation_error_m.count > 0 ? Num(m.translation_error_m.median) : "null") << "}";
  return j.str();
}

}  // namespace

int Segments(const slam::Pipeline& pipeline) {
  std::set<int> segments;
  for (const slam::KeyframeNode& k : pipeline.keyframes())
    segments.insert(k.segment);
  return static_cast<int>(segments.size());
}

std::size_t TrackedFrames(const slam::Pipeline& pipeline) {
  std::size_t n = 0;
  for (const slam::FrameRecord& f : pipeline.frames())
    n += f.T_w_c_odometry ? 1 : 0;
  return n;
}

std::size_t LostFrames(const slam::Pipeline& pipeline) {
  std::size_t n = 0;
  for (const slam::FrameRecord& f : pipeline.frames())
    n += (!f.gap && !f.T_w_c_odometry) ? 1 : 0;
  return n;
}

int AcceptedLoops(const slam::Pipeline& pipeline) {
  int n = 0;
  for (const slam::LoopCandidate& c : pipeline.loops())
    n += c.decision == slam::LoopDecision::kAccepted ? 1 : 0;
  return n;
}

int RejectedLoops(const slam::Pipeline& pipeline) {
  int n = 0;
  for (const slam::LoopCandidate& c : pipeline.loops()) {
    n += (c.decision == slam::LoopDecision::kRejectedOdometry ||
          c.decision == slam::LoopDecision::kRejectedBackend)
             ? 1
             : 0;
  }
  return n;
}

double LengthM(const slam::Pipeline& pipeline, const RunInfo& info) {
  if (info.evaluation && info.evaluation->loops.valid) return info.evaluation->loops.ref_length_m;
  return eval::PathLength(pipeline.OdometryTrajectory());
}

double RealtimeFactor(const RunInfo& info) {
  return info.wall_s > 0.0 ? info.data_s / info.wall_s : 0.0;
}

PoseGraph FinalGraph(const slam::Pipeline& pipeline) {
  PoseGraph graph = pipeline.optimizer().graph();
  std::set<std::int64_t> kept;
  for (const slam::LoopCandidate& c : pipeline.loops())
    if (c.decision == slam::LoopDecision::kAccepted) kept.insert(c.edge_id);
  std::vector<PoseGraphEdge> edges;
  for (const PoseGraphEdge& e : graph.edges)
    if (e.kind != EdgeKind::kLoop || kept.count(e.id) > 0) edges.push_back(e);
  graph.edges = std::move(edges);
  for (const auto& [id, pose] : pipeline.KeyframePoses())
    graph.nodes[id].T_w_k = pose;
  return graph;
}

std::string KeyframesCsv(const slam::Pipeline& pipeline) {
  std::ostringstream s;
  s << "id,frame_index,t_s,segment,stereo_points,x,y,z,qx,qy,qz,qw,odo_x,odo_y,odo_z,odo_qx,"
       "odo_qy,odo_qz,odo_qw\n";
  const std::map<std::int64_t, Pose> corrected = pipeline.KeyframePoses();
  for (const slam::KeyframeNode& k : pipeline.keyframes()) {
    s << k.id << "," << k.frame_index << "," << Csv(k.t_s) << "," << k.segment << ","
      << k.stereo_points << "," << PoseCsv(corrected.at(k.id)) << "," << PoseCsv(k.T_w_c_odometry)
      << "\n";
  }
  return s.str();
}

std::string LoopsCsv(const slam::Pipeline& pipeline, const RunInfo& info) {
  std::ostringstream s;
  s << "query_id,match_id,query_t_s,match_t_s,detector_status,decision,reason,inliers,rms_px,"
       "tx,ty,tz,qx,qy,qz,qw,chi2,correction_m,correction_deg,gt_distance_m,"
       "translation_error_m,rotation_error_deg,correct,ate_with_m,ate_without_m,verdict\n";
  const std::vector<slam::LoopCandidate>& loops = pipeline.loops();
  for (std::size_t i = 0; i < loops.size(); ++i) {
    const slam::LoopCandidate& c = loops[i];
    const loop::LoopResult& r = c.result;
    s << r.query_id << "," << r.match_id << "," << Csv(r.query_t_s) << "," << Csv(r.match_t_s)
      << "," << loop::ToString(r.status) << "," << ToString(c.decision) << "," << CsvText(c.reason)
      << "," << r.inliers << "," << Csv(r.rms_px) << ","
      << (r.has_pose ? PoseCsv(r.T_m_q) : std::string(",,,,,,")) << "," << Csv(c.chi2) << ","
      << Csv(c.correction_m) << "," << Csv(c.correction_deg) << ",";
    const slam::LedgerEntry* e = FindEntry(info, i);
    if (e && e->check.evaluated) {
      s << Csv(e->check.gt_distance_m) << "," << Csv(e->check.translation_error_m) << ","
        << Csv(e->check.rotation_error_deg) << "," << (e->check.correct ? 1 : 0) << ",";
    } else {
      s << ",,,,";
    }
    if (e) {
      s << Csv(e->ate_with) << "," << Csv(e->ate_without) << "," << e->verdict;
    } else {
      s << ",,";
    }
    s << "\n";
  }
  return s.str();
}

std::string MetricsJson(const slam::Pipeline& pipeline, const RunInfo& info) {
  std::ostringstream j;
  const std::optional<slam::RunEvaluation>& ev = info.evaluation;
  j << "{\n  \"input\": " << JsonQuote(info.input) << ",\n  \"kind\": " << JsonQuote(info.kind)
    << ",\n  \"frames\": " << info.frames << ",\n  \"frames_tracked\": " << TrackedFrames(pipeline)
    << ",\n  \"frames_lost\": " << LostFrames(pipeline)
    << ",\n  \"frames_unreadable\": " << info.unreadable
    << ",\n  \"segments\": " << Segments(pipeline)
    << ",\n  \"keyframes\": " << pipeline.keyframes().size()
    << ",\n  \"length_m\": " << Num(LengthM(pipeline, info))
    << ",\n  \"loops_enabled\": " << (pipeline.settings().pipeline.loops ? "true" : "false")
    << ",\n  \"loop_candidates\": " << pipeline.loops().size()
    << ",\n  \"loops_accepted\": " << AcceptedLoops(pipeline)
    << ",\n  \"loops_rejected\": " << RejectedLoops(pipeline)
    << ",\n  \"optimisations\": " << pipeline.optimisations()
    << ",\n  \"alignment\": " << JsonQuote(info.alignment)
    << ",\n  \"ground_truth_positions_only\": " << (info.gt_positions_only ? "true" : "false")
    << ",\n  \"odometry\": "
    << (ev ? eval::ToJson(ev->odometry, "trajectory_odometry.txt", 2) : "null")
    << ",\n  \"loops\": " << (ev ? eval::ToJson(ev->loops, "trajectory_loops.txt", 2) : "null");
  if (ev) {
    j << ",\n  \"loop_detection\": " << MetricsObject(ev->detected)
      << ",\n  \"loop_accepted\": " << MetricsObject(ev->accepted);
  } else {
    j << ",\n  \"loop_detection\": null,\n  \"loop_accepted\": null";
  }
  j << ",\n  \"ledger\": [";
  const std::vector<slam::LoopCandidate>& loops = pipeline.loops();
  bool first = true;
  for (std::size_t i = 0; i < loops.size(); ++i) {
    const slam::LoopCandidate& c = loops[i];
    if (c.decision == slam::LoopDecision::kRejectedGeometry) continue;
    const slam::LedgerEntry* e = FindEntry(info, i);
    j << (first ? "\n" : ",\n") << "    {\"query\": " << c.result.query_id
      << ", \"match\": " << c.result.match_id << ", \"query_t_s\": " << Num(c.result.query_t_s)
      << ", \"match_t_s\": " << Num(c.result.match_t_s)
      << ", \"decision\": " << JsonQuote(ToString(c.decision))
      << ", \"reason\": " << JsonQuote(c.reason)
      << ", \"verdict\": " << JsonQuote(e ? e->verdict : "unknown")
      << ", \"ate_with\": " << (e ? Num(e->ate_with) : "null")
      << ", \"ate_without\": " << (e ? Num(e->ate_without) : "null")
      << ", \"correction_m\": " << Num(c.correction_m)
      << ", \"correction_deg\": " << Num(c.correction_deg) << ", \"chi2\": " << Num(c.chi2)
      << ", \"inliers\": " << c.result.inliers;
    if (e && e->check.evaluated) {
      j << ", \"correct\": " << (e->check.correct ? "true" : "false")
        << ", \"translation_error_m\": " << Num(e->check.translation_error_m)
        << ", \"rotation_error_deg\": " << Num(e->check.rotation_error_deg);
    }
    j << "}";
    first = false;
  }
  j << (first ? "]" : "\n  ]") << ",\n  \"timing_ms\": {";
  first = true;
  for (const StageStats& s : pipeline.timer().Stats()) {
    j << (first ? "" : ", ") << JsonQuote(s.stage) << ": {\"count\": " << s.count
      << ", \"median\": " << Num(s.median_ms) << ", \"p95\": " << Num(s.p95_ms)
      << ", \"total\": " << Num(s.total_ms) << "}";
    first = false;
  }
  j << "},\n  \"wall_s\": " << Num(info.wall_s)
    << ",\n  \"realtime_factor\": " << Num(RealtimeFactor(info))
    << ",\n  \"peak_memory_mb\": " << Num(info.peak_memory_mb) << ",\n  \"warnings\": [";
  for (std::size_t i = 0; i < info.warnings.size(); ++i)
    j << (i ? ", " : "") << JsonQuote(info.warnings[i]);
  j << "]\n}\n";
  return j.str();
}

std::string RunYaml(const RunInfo& info) {
  std::ostringstream s;
  s << "# furrow run: the effective configuration of this run. Reproduce with\n"
    << "#   furrow run " << info.input << " -o DIR --config run.yaml"
    << (info.vocabulary.empty() ? "" : " --vocab " + info.vocabulary) << "\n"
    << "# version: furrow 0.1.0\n"
    << "# input: " << info.input << " (" << info.kind << ", " << info.frames << " frames)\n"
    << "# vocabulary: " << (info.vocabulary.empty() ? "none (loops off)" : info.vocabulary)
    << (info.vocabulary_checksum.empty() ? "" : ", checksum " + info.vocabulary_checksum)
    << "\n# command: " << info.command_line << "\n"
    << info.config_yaml;
  return s.str();
}

std::string TimingTable(const slam::Pipeline& pipeline, const RunInfo& info) {
  std::ostringstream s;
  s << pipeline.timer().Table();
  char line[160];
  std::snprintf(line, sizeof(line),
                "wall %.1f s for %.1f s of data: real-time factor %.2f; peak memory %.0f MB\n",
                info.wall_s, info.data_s, RealtimeFactor(info), info.peak_memory_mb);
  return s.str() + line;
}

}  // namespace furrow::report
