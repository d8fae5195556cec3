// What a finished pipeline run did to the global error, against ground truth (I/O free).
// In: the Pipeline after Finish(), the ground truth of every frame (by frame index) and an
// eval::EvalConfig. Out: ATE/RPE/KITTI drift of the odometry and the loop-corrected trajectory,
// and the per-loop ledger: for each loop with a pose, the ATE RMSE of the final trajectory with
// and without it (accepted loops: leave-one-out re-optimisation, warm-started; rejected ones:
// the final graph with that loop forced in, no outlier rejection), its verdict, and its own pose
// error; and loop precision/recall of the detector's output and of the accepted loops.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "furrow/eval/eval.hpp"
#include "furrow/eval/loop_metrics.hpp"
#include "furrow/slam/pipeline.hpp"

namespace furrow::slam {

struct LedgerEntry {
  std::size_t loop = 0;        ///< index into Pipeline::loops()
  bool accepted = false;       ///< in the final solution
  double ate_with = 0.0;       ///< ATE RMSE with this loop in the graph, m
  double ate_without = 0.0;    ///< ... without it, m
  std::string verdict;         ///< "helpful", "neutral" or "harmful" (see Verdict)
  eval::DetectionCheck check;  ///< the loop's T_m_q against the ground truth
};

struct RunEvaluation {
  eval::EvalResult odometry;  ///< the frontend's trajectory
  eval::EvalResult loops;     ///< the loop-corrected trajectory
  std::vector<LedgerEntry> ledger;
  eval::LoopMetrics detected;  ///< every LOOP_DETECTED result of the detector
  eval::LoopMetrics accepted;  ///< the accepted loops only
};

/// helpful when ate_with < ate_without by more than max(rel * ate_without, abs_m), harmful when
/// it is larger by that much, else neutral.
const char* Verdict(double ate_with, double ate_without, const PipelineConfig& config);

/// `gt_frames[i]` is the ground truth of frame index i (nullopt where not covered). The ledger's
/// re-optimisations run on `threads` threads (0: one per hardware thread); the result does not
/// depend on it.
RunEvaluation EvaluateRun(const Pipeline& pipeline, const Trajectory& ground_truth,
                          const std::vector<std::optional<Pose>>& gt_frames,
                          const eval::EvalConfig& eval_config,
                          const eval::LoopMetricsConfig& metrics_config, unsigned threads = 0);

}  // namespace furrow::slam
