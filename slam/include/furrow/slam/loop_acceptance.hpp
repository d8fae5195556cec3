// The pipeline's loop decision without the pose graph: rules 1-5 of loop_consistency.hpp over
// the keyframes' odometry and the verified loops so far. In: keyframes with their odometry edges,
// then verified loops T_m_q with information, in time order. Out: per loop, kept / inconsistent /
// off the drift, with its odometry check; the drift the kept loops show and the factor for the
// odometry information of the graph. No I/O; the cost of a new loop is O(n) plus the clique
// search (bench/furrow_loop_decision_bench).
#pragma once

#include <cstdint>
#include <deque>
#include <limits>
#include <optional>
#include <vector>

#include "furrow/slam/config.hpp"
#include "furrow/slam/loop_check.hpp"
#include "furrow/slam/loop_consistency.hpp"

namespace furrow::slam {

class LoopAcceptance {
 public:
  explicit LoopAcceptance(const PipelineConfig& config);
  /// Keyframes in id order from 0; `edge` into this keyframe, absent at a segment's start.
  void AddKeyframe(std::int64_t id, int segment, const Pose& T_w_c,
                   const std::optional<frontend::OdometryEdge>& edge);
  /// A verified loop between two keyframes already added: its odometry check (one segment), its
  /// consistency with every earlier loop and the kept set (rules 1-3). Returns its index.
  std::size_t AddLoop(const LoopMeasurement& loop);
  /// Rules 4 and 5 over every loop so far (after the last AddLoop).
  void Decide();

  enum class Verdict { kKept, kInconsistent, kOffDrift };
  struct LoopState {
    Verdict verdict = Verdict::kInconsistent;
    std::optional<LoopCheck> check;  ///< against the odometry, when both keyframes in a segment
    double chi2 = std::numeric_limits<double>::quiet_NaN();  ///< check, with drift() allowance
    std::size_t kept_neighbours = 0;                         ///< kept loops consistent with it
  };
  /// By AddLoop index (a deque: adding never moves the earlier ones).
  const std::deque<LoopState>& loops() const { return states_; }
  std::size_t kept() const { return graph_.KeptSize(); }
  const DriftAllowance& drift() const { return drift_; }
  /// Rule 5: the factor on the odometry edges' information (1 when the kept loops show no more
  /// drift than the configured minimum allowance).
  double odometry_scale() const { return odometry_scale_; }

 private:
  PipelineConfig config_;
  OdometryPrefix prefix_;
  ConsistencyGraph graph_;
  std::deque<PreparedLoop> measurements_;
  std::deque<LoopState> states_;
  DriftAllowance drift_;
  double odometry_scale_ = 1.0;
};

}  // namespace furrow::slam
