// Loop acceptance by pairwise consistency (PCM, Mangelson et al., ICRA 2018), incremental.
// In: keyframes with their odometry edges (OdometryPrefix: per-keyframe cumulative pose,
// covariance and path, so any stretch of one segment costs O(1)) and verified loops T_m_q with
// information. Out: the largest mutually consistent set of loops, updated as each loop arrives.
// Frames: T_m_q is the query camera in the match camera; covariances are of the left
// perturbation T = Exp(xi) T^, xi = (rho, phi), in the frame named (Pose::Adjoint).
//
// Decision rule (rules 1-3 here, 4-5 in LoopAcceptance, loop_acceptance.hpp; Pipeline applies
// them to its graph):
//  1. Two loops a = (m_a -> q_a) and b are consistent when the cycle
//     E = Z_a^-1 * O(m_a -> m_b) * Z_b * O(q_b -> q_a) closes: Log(E)^T S^-1 Log(E) <=
//     consistency_chi2, S = both loops' covariances + both odometry stretches' propagated
//     covariance + a drift allowance of consistency_drift_pct / _deg_per_100m over each
//     stretch's path. For loops of one revisit the stretches are short, so an aliased loop one
//     crop row (0.75 m) off is inconsistent with its true neighbours whatever the drift. When
//     the pair does not lie in two segments that way (b reversed is tried too), the pair cannot
//     be tested and counts as consistent.
//  2. The kept set is the largest clique of that graph. Incremental: a new loop consistent with
//     every kept one joins it (the maximum grows by one at most); otherwise the largest clique
//     through the new loop is searched (a greedy clique by degree, then branch and bound with
//     the greedy-colouring bound on bitsets, max_clique_expansions nodes: exact on small graphs,
//     a heuristic when the budget runs out) and replaces the kept set when larger.
//  3. Ties (an aliased group as large as the true one: consecutive false loops of one event are
//     consistent with each other) go to the set whose loops agree better with the odometry: the
//     lower sum of the loops' odometry chi-squares with the minimum drift allowance (a relative
//     preference, not a veto).
//  4. Each kept loop is then checked against the odometry as evidence with a
//     drift-adaptive allowance (loop_check.hpp, DriftChi2): the drift rate the kept loops imply
//     (their median correction per metre) times drift_inflation, at least the configured
//     minimum. A lone consistent group is accepted unless a loop in it is far off that drift;
//     drifted odometry alone never rejects a group.
//  5. The backend's GNC judges the loops that remain. Its odometry edges carry the frontend's
//     information, which drift from a miscalibrated rig makes far too confident (GNC would then
//     reject every loop): when the kept loops show more drift than the configured minimum
//     allowance, the odometry information is scaled down so that the median kept loop's
//     odometry chi-square (propagated covariance only) is 6, its mean.
//  A lone aliased group with no true loop to compete with cannot be told from drift of the same
//  size by these tests; the backend's GNC against the odometry edges is the last line, and a weak
//  one once rule 5 has softened the odometry.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "furrow/core/pose.hpp"
#include "furrow/frontend/keyframe.hpp"
#include "furrow/slam/config.hpp"
#include "furrow/slam/loop_check.hpp"

namespace furrow::slam {

/// Cumulative odometry per keyframe: pose in its segment's world (composed from the edges),
/// covariance of the left perturbation in that world (the edges' covariances mapped by the
/// adjoint and summed, exact to first order) and path length.
class OdometryPrefix {
 public:
  /// Keyframes in id order from 0; `edge` into this keyframe, absent at a segment's start.
  void Add(std::int64_t id, int segment, const Pose& T_w_c,
           const std::optional<frontend::OdometryEdge>& edge);
  struct Stretch {
    Pose T_a_b;           ///< odometry pose of b in a
    Matrix6d covariance;  ///< left perturbation of T_a_b, in a's frame
    double path_m = 0.0;  ///< path length between the two
  };
  /// The odometry from keyframe a to keyframe b (either order) of one segment.
  Stretch Between(std::int64_t a, std::int64_t b) const;
  int Segment(std::int64_t id) const { return segment_[static_cast<std::size_t>(id)]; }
  std::size_t size() const { return segment_.size(); }

 private:
  std::vector<Pose> T_w_k_;
  std::vector<Matrix6d> cumulative_;
  std::vector<double> path_m_;
  std::vector<int> segment_;
};

/// A verified loop as the consistency test sees it.
struct LoopMeasurement {
  std::int64_t match = 0, query = 0;
  Pose T_m_q;
  Matrix6d information = Matrix6d::Identity();  ///< frontend/keyframe.hpp tangent
};

/// A loop with the covariance of T_m_q as a left perturbation, in the match frame (computed
/// once per loop: the pairwise tests reuse it).
struct PreparedLoop {
  std::int64_t match = 0, query = 0;
  Pose T_m_q;
  Matrix6d covariance;
};
PreparedLoop Prepare(const LoopMeasurement& loop);

/// Squared Mahalanobis distance of the cycle of loops a and b (rule 1); nullopt when the pair
/// cannot be tested (its keyframes are not in two segments that way).
std::optional<double> PairwiseChi2(const OdometryPrefix& odometry, const PreparedLoop& a,
                                   const PreparedLoop& b, const PipelineConfig& config);
inline std::optional<double> PairwiseChi2(const OdometryPrefix& odometry, const LoopMeasurement& a,
                                          const LoopMeasurement& b, const PipelineConfig& config) {
  return PairwiseChi2(odometry, Prepare(a), Prepare(b), config);
}

/// The consistency graph and its kept clique (rules 2 and 3), geometry free: nodes come with
/// their adjacency to the earlier nodes and a score (lower agrees better with the odometry).
class ConsistencyGraph {
 public:
  explicit ConsistencyGraph(int max_expansions = 100) : max_expansions_(max_expansions) {}
  /// Node n = size(); consistent[i] for i < n. Updates the kept set; O(n) plus the search when
  /// the new node conflicts with the kept set.
  void Add(const std::vector<bool>& consistent, double score);
  bool Kept(std::size_t node) const;
  std::vector<std::size_t> KeptNodes() const;
  std::size_t KeptSize() const { return kept_size_; }
  /// Kept nodes consistent with `node`.
  std::size_t KeptNeighbours(std::size_t node) const;
  std::size_t size() const { return adjacency_.size(); }

 private:
  using Bits = std::vector<std::uint64_t>;
  double Score(const Bits& set) const;
  /// A maximal clique among `candidates`, taking them by decreasing degree.
  std::vector<std::size_t> GreedyClique(const Bits& candidates) const;
  int max_expansions_;
  std::vector<Bits> adjacency_;  ///< grows one bit per row as nodes arrive
  std::vector<std::size_t> degree_;
  std::vector<double> score_;
  Bits kept_;
  std::size_t kept_size_ = 0;
};

/// CheckLoopWithOdometry (loop_check.hpp) in O(1) from the cumulative odometry: the same
/// correction, path and covariance (to first order), the chi-square with the minimum allowance.
LoopCheck CheckLoop(const OdometryPrefix& odometry, const LoopMeasurement& loop,
                    const PipelineConfig& config);

/// Rule 4's allowance: the drift rate the kept loops imply (median correction per path, over the
/// loops checked against the odometry) times drift_inflation, at least the configured minimum.
struct DriftAllowance {
  double pct = 0.0, deg_per_100m = 0.0;                    ///< the allowance used
  double observed_pct = 0.0, observed_deg_per_100m = 0.0;  ///< the kept loops' median rate
};
DriftAllowance ObservedDrift(const std::vector<const LoopCheck*>& kept,
                             const PipelineConfig& config);

}  // namespace furrow::slam
