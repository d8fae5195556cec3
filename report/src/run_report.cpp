// keyframes.csv, loops.csv, metrics.json, run.yaml and the final graph of `furrow run`
// (run_report.hpp).
#include "furrow/report/run_report.hpp"
#include "furrow/core/angles.hpp"

#include <cmath>
#include <cstdio>
#include <set>
#include <sstream>

#include "furrow/core/format.hpp"
#include "furrow/core/json.hpp"
#include "furrow/eval/json.hpp"
#include "furrow/eval/metrics.hpp"

namespace furrow::report {
namespace {

/// A CSV number: shortest round-trip form, empty when not finite.
std::string Csv(double v) {
  return std::isfinite(v) ? Shortest(v) : std::string();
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

void WriteLoopMetrics(JsonWriter* json, const std::string& key, const eval::LoopMetrics& m) {
  json->BeginObject(key, JsonWriter::Layout::kInline);
  json->Integer("detections", m.detections);
  json->Integer("evaluated", m.evaluated);
  json->Integer("correct", m.correct);
  json->Integer("wrong", m.wrong);
  json->Number("precision", m.precision);
  json->Number("recall", m.recall);
  json->Integer("revisit_keyframes", m.revisit_keyframes);
  json->Integer("recalled_keyframes", m.recalled_keyframes);
  json->Number("translation_error_m_median",
               m.translation_error_m.count > 0 ? std::optional<double>(m.translation_error_m.median)
                                               : std::nullopt);
  json->EndObject();
}

/// The ledger's loops that passed the geometric check, one per line.
void WriteLedger(JsonWriter* json, const slam::Pipeline& pipeline, const RunInfo& info) {
  json->BeginArray("ledger");
  const std::vector<slam::LoopCandidate>& loops = pipeline.loops();
  for (std::size_t i = 0; i < loops.size(); ++i) {
    const slam::LoopCandidate& c = loops[i];
    if (c.decision == slam::LoopDecision::kRejectedGeometry) continue;
    const slam::LedgerEntry* e = FindEntry(info, i);
    json->BeginObject("", JsonWriter::Layout::kInline);
    json->Integer("query", c.result.query_id);
    json->Integer("match", c.result.match_id);
    json->Number("query_t_s", c.result.query_t_s);
    json->Number("match_t_s", c.result.match_t_s);
    json->String("decision", ToString(c.decision));
    json->String("reason", c.reason);
    json->Bool("injected", c.injected);
    json->String("verdict", e ? e->verdict : "unknown");
    json->Number("ate_with", e ? std::optional<double>(e->ate_with) : std::nullopt);
    json->Number("ate_without", e ? std::optional<double>(e->ate_without) : std::nullopt);
    json->Number("correction_m", c.correction_m);
    json->Number("correction_deg", c.correction_deg);
    json->Number("chi2", c.chi2);
    json->Integer("inliers", c.result.inliers);
    if (e && e->check.evaluated) {
      json->Bool("correct", e->check.correct);
      json->Number("translation_error_m", e->check.translation_error_m);
      json->Number("rotation_error_deg", e->check.rotation_error_deg);
    }
    json->EndObject();
  }
  json->EndArray();
}

/// "calibration": the right camera's rectification residual as the frontend estimated it.
void WriteRectification(JsonWriter* j, const frontend::RectificationHealth& h) {
  j->BeginObject("calibration");
  j->Integer("keyframes_measured", h.keyframes);
  j->Integer("vertical_disparities", h.points);
  j->Number("dy_px", h.estimate.dy_px);
  j->Number("dy_px_stddev", h.stddev.dy_px);
  j->Number("roll_deg", h.estimate.roll_rad * kRadToDeg);
  j->Number("roll_deg_stddev", h.stddev.roll_rad * kRadToDeg);
  j->Number("scale", h.estimate.scale);
  j->Number("scale_stddev", h.stddev.scale);
  j->Number("fit_rms_px", h.rms_px);
  j->Bool("corrected", h.correcting);
  j->Integer("first_corrected_frame", h.first_corrected_frame);
  j->Bool("warning", h.warn);
  j->EndObject();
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
    n += (c.decision == slam::LoopDecision::kRejectedConsistency ||
          c.decision == slam::LoopDecision::kRejectedOdometry ||
          c.decision == slam::LoopDecision::kRejectedBackend)
             ? 1
             : 0;
  }
  return n;
}

int InjectedLoops(const slam::Pipeline& pipeline, bool accepted_only) {
  int n = 0;
  for (const slam::LoopCandidate& c : pipeline.loops())
    n += c.injected && (!accepted_only || c.decision == slam::LoopDecision::kAccepted) ? 1 : 0;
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
  s << "query_id,match_id,query_t_s,match_t_s,detector_status,injected,revisit_event,decision,"
       "reason,inliers,rms_px,"
       "tx,ty,tz,qx,qy,qz,qw,chi2,correction_m,correction_deg,gt_distance_m,"
       "translation_error_m,rotation_error_deg,correct,ate_with_m,ate_without_m,verdict\n";
  const std::vector<slam::LoopCandidate>& loops = pipeline.loops();
  for (std::size_t i = 0; i < loops.size(); ++i) {
    const slam::LoopCandidate& c = loops[i];
    const loop::LoopResult& r = c.result;
    s << r.query_id << "," << r.match_id << "," << Csv(r.query_t_s) << "," << Csv(r.match_t_s)
      << "," << loop::ToString(r.status) << "," << (c.injected ? 1 : 0) << ","
      << (c.revisit_event >= 0 ? std::to_string(c.revisit_event) : std::string()) << ","
      << ToString(c.decision) << "," << CsvText(c.reason) << "," << r.inliers << ","
      << Csv(r.rms_px) << "," << (r.has_pose ? PoseCsv(r.T_m_q) : std::string(",,,,,,")) << ","
      << Csv(c.chi2) << "," << Csv(c.correction_m) << "," << Csv(c.correction_deg) << ",";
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
  const std::optional<slam::RunEvaluation>& ev = info.evaluation;
  JsonWriter j;
  j.BeginObject();
  j.String("input", info.input);
  j.String("kind", info.kind);
  j.Integer("frames", static_cast<long long>(info.frames));
  j.Integer("frames_tracked", static_cast<long long>(TrackedFrames(pipeline)));
  j.Integer("frames_lost", static_cast<long long>(LostFrames(pipeline)));
  j.Integer("frames_unreadable", static_cast<long long>(info.unreadable));
  j.Integer("segments", Segments(pipeline));
  j.Integer("keyframes", static_cast<long long>(pipeline.keyframes().size()));
  j.Number("length_m", LengthM(pipeline, info));
  j.Bool("loops_enabled", pipeline.settings().pipeline.loops);
  j.Integer("loop_candidates", static_cast<long long>(pipeline.loops().size()));
  j.Integer("loops_accepted", AcceptedLoops(pipeline));
  j.Integer("loops_rejected", RejectedLoops(pipeline));
  j.Integer("loops_injected", InjectedLoops(pipeline, false));
  j.Integer("loops_injected_accepted", InjectedLoops(pipeline, true));
  j.Integer("optimisations", pipeline.optimisations());
  WriteRectification(&j, pipeline.rectification());
  // The drift the accepted loops show (median correction per path) and what it did to the graph.
  j.BeginObject("loop_drift", JsonWriter::Layout::kInline);
  j.Number("observed_pct", pipeline.loop_acceptance().drift().observed_pct);
  j.Number("observed_deg_per_100m", pipeline.loop_acceptance().drift().observed_deg_per_100m);
  j.Number("odometry_information_scale", pipeline.odometry_information_scale());
  j.EndObject();
  j.String("alignment", info.alignment);
  j.Bool("ground_truth_positions_only", info.gt_positions_only);
  // eval's objects as `furrow eval --json` writes them, indented by two spaces (their first line
  // too, as metrics.json has always had it).
  if (ev) {
    j.Raw("odometry", eval::ToJson(ev->odometry, "trajectory_odometry.txt", 2));
    j.Raw("loops", eval::ToJson(ev->loops, "trajectory_loops.txt", 2));
    WriteLoopMetrics(&j, "loop_detection", ev->detected);
    WriteLoopMetrics(&j, "loop_accepted", ev->accepted);
  } else {
    for (const char* key : {"odometry", "loops", "loop_detection", "loop_accepted"})
      j.Null(key);
  }
  WriteLedger(&j, pipeline, info);
  j.BeginObject("timing_ms", JsonWriter::Layout::kInline);
  for (const StageStats& s : pipeline.timer().Stats()) {
    j.BeginObject(s.stage);
    j.Integer("count", static_cast<long long>(s.ms.count));
    j.Number("median", s.ms.median);
    j.Number("p95", s.ms.p95);
    j.Number("total", s.ms.total);
    j.EndObject();
  }
  j.EndObject();
  j.Number("wall_s", info.wall_s);
  j.Number("realtime_factor", RealtimeFactor(info));
  j.Number("peak_memory_mb", info.peak_memory_mb);
  j.BeginArray("warnings", JsonWriter::Layout::kInline);
  for (const std::string& w : info.warnings)
    j.String("", w);
  j.EndArray();
  j.EndObject();
  return j.str() + "\n";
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
