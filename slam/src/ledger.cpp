// A run against ground truth: both trajectories, the per-loop ledger (ledger.hpp).
#include "furrow/slam/ledger.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <set>
#include <thread>

namespace furrow::slam {
namespace {

double AteRmse(const Trajectory& gt, const Trajectory& estimate, const eval::EvalConfig& config) {
  const eval::EvalResult r = eval::Evaluate(gt, estimate, config);
  return r.valid ? r.ate.rmse : std::numeric_limits<double>::quiet_NaN();
}

std::map<std::int64_t, Pose> NodePoses(const PoseGraph& graph) {
  std::map<std::int64_t, Pose> out;
  for (const auto& [id, node] : graph.nodes)
    out[id] = node.T_w_k;
  return out;
}

/// The final graph with the loops the backend left out removed, except `keep` (-1: none).
PoseGraph KeptGraph(const Pipeline& pipeline, std::int64_t keep) {
  PoseGraph graph = pipeline.optimizer().graph();
  std::set<std::int64_t> drop;
  if (pipeline.last_summary()) {
    for (const backend::RejectedLoop& r : pipeline.last_summary()->rejected_loops) {
      if (r.edge_id != keep) drop.insert(r.edge_id);
    }
  }
  graph.edges.erase(std::remove_if(graph.edges.begin(), graph.edges.end(),
                                   [&](const PoseGraphEdge& e) { return drop.count(e.id) > 0; }),
                    graph.edges.end());
  return graph;
}

/// ATE with a rejected loop forced into the final graph (plain least squares, warm-started).
double AteHadItBeenAccepted(const Pipeline& pipeline, const LoopCandidate& c, const Trajectory& gt,
                            const eval::EvalConfig& config) {
  PoseGraph graph = KeptGraph(pipeline, c.edge_id);
  if (c.edge_id < 0) {
    PoseGraphEdge e;
    e.id = std::numeric_limits<std::int64_t>::max();
    e.a = c.result.match_id;
    e.b = c.result.query_id;
    e.T_a_b = c.result.T_m_q;
    e.information = c.result.information;
    e.kind = EdgeKind::kLoop;
    graph.edges.push_back(e);
  }
  backend::BackendConfig bc = pipeline.settings().backend;
  bc.init = pipeline.last_summary() ? backend::InitMode::kAsGiven : bc.init;
  bc.reject_loops = false;
  bc.loop_loss = backend::LossKind::kNone;
  backend::Optimize(graph, bc);
  return AteRmse(gt, pipeline.FrameTrajectory(NodePoses(graph)), config);
}

std::vector<eval::MetricsKeyframe> Keyframes(const Pipeline& pipeline,
                                             const std::vector<std::optional<Pose>>& gt_frames) {
  std::vector<eval::MetricsKeyframe> out;
  for (const KeyframeNode& k : pipeline.keyframes()) {
    eval::MetricsKeyframe m;
    m.id = k.id;
    m.t_s = k.t_s;
    if (k.frame_index < gt_frames.size()) m.T_w_c = gt_frames[k.frame_index];
    out.push_back(m);
  }
  return out;
}

eval::LoopDetection Detection(const loop::LoopResult& r) {
  eval::LoopDetection d;
  d.query_id = r.query_id;
  d.match_id = r.match_id;
  d.has_pose = r.has_pose;
  d.T_m_q = r.T_m_q;
  return d;
}

}  // namespace

const char* Verdict(double ate_with, double ate_without, const PipelineConfig& config) {
  if (!std::isfinite(ate_with) || !std::isfinite(ate_without)) return "unknown";
  const double tolerance = std::max(config.verdict_rel * ate_without, config.verdict_abs_m);
  if (ate_with < ate_without - tolerance) return "helpful";
  if (ate_with > ate_without + tolerance) return "harmful";
  return "neutral";
}

RunEvaluation EvaluateRun(const Pipeline& pipeline, const Trajectory& ground_truth,
                          const std::vector<std::optional<Pose>>& gt_frames,
                          const eval::EvalConfig& eval_config,
                          const eval::LoopMetricsConfig& metrics_config, unsigned threads) {
  RunEvaluation out;
  const Trajectory corrected = pipeline.Trajectory();
  out.odometry = eval::Evaluate(ground_truth, pipeline.OdometryTrajectory(), eval_config);
  out.loops = eval::Evaluate(ground_truth, corrected, eval_config);
  const double ate_final = out.loops.valid ? out.loops.ate.rmse : std::nan("");
  const std::vector<eval::MetricsKeyframe> keyframes = Keyframes(pipeline, gt_frames);

  std::vector<eval::LoopDetection> detected, accepted;
  for (const loop::LoopResult& r : pipeline.detections()) {
    if (r.status == loop::LoopStatus::kLoopDetected) detected.push_back(Detection(r));
  }
  const std::vector<LoopCandidate>& loops = pipeline.loops();
  for (std::size_t i = 0; i < loops.size(); ++i) {
    const LoopCandidate& c = loops[i];
    if (c.decision == LoopDecision::kRejectedGeometry) continue;
    if (c.decision == LoopDecision::kAccepted) accepted.push_back(Detection(c.result));
    LedgerEntry entry;
    entry.loop = i;
    entry.accepted = c.decision == LoopDecision::kAccepted;
    const auto& q = keyframes[static_cast<std::size_t>(c.result.query_id)].T_w_c;
    const auto& m = keyframes[static_cast<std::size_t>(c.result.match_id)].T_w_c;
    if (q && m) entry.check = eval::CheckDetection(*q, *m, true, c.result.T_m_q, metrics_config);
    out.ledger.push_back(std::move(entry));
  }
  // One re-optimisation per ledger entry, independent of each other: spread over threads.
  std::atomic<std::size_t> next{0};
  const auto work = [&]() {
    for (std::size_t k = next++; k < out.ledger.size(); k = next++) {
      LedgerEntry& entry = out.ledger[k];
      const LoopCandidate& c = loops[entry.loop];
      if (entry.accepted) {
        entry.ate_with = ate_final;
        PoseGraph solution;
        pipeline.optimizer().OptimizeWithout(c.edge_id, solution);
        entry.ate_without =
            AteRmse(ground_truth, pipeline.FrameTrajectory(NodePoses(solution)), eval_config);
      } else {
        entry.ate_without = ate_final;
        entry.ate_with = AteHadItBeenAccepted(pipeline, c, ground_truth, eval_config);
      }
      entry.verdict = Verdict(entry.ate_with, entry.ate_without, pipeline.settings().pipeline);
    }
  };
  const unsigned n =
      std::max(1u, std::min(threads == 0 ? std::thread::hardware_concurrency() : threads,
                            static_cast<unsigned>(out.ledger.size())));
  std::vector<std::thread> workers;
  for (unsigned t = 1; t < n; ++t)
    workers.emplace_back(work);
  work();
  for (std::thread& w : workers)
    w.join();
  out.detected = eval::EvaluateLoops(keyframes, detected, metrics_config);
  out.accepted = eval::EvaluateLoops(keyframes, accepted, metrics_config);
  return out;
}

}  // namespace furrow::slam
