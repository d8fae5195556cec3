// furrow::backend: pose-graph optimisation on Ceres (Levenberg-Marquardt, SuiteSparse Cholesky).
// Input: a PoseGraph (nodes T_w_k; edges T_a_b with 6x6 information). Output: the nodes'
// poses, optimised in place, and a Summary. The gauge is held by fixed nodes or priors, else
// by the lowest-id node of each connected component. Tangent space of the information (the
// residual, whitened by a square root of the information, cost = 1/2 |r|^2; Ceres pose_graph_3d):
//   e = [ R_a^T (p_b - p_a) - p_ab ;  2 vec(q_ab^-1 q_a^-1 q_b) ]   (g2o order x y z qx qy qz)
// Planar graphs use SE(2): e = [ R_a^T (p_b - p_a) - p_ab ; wrap(yaw_b - yaw_a - yaw_ab) ].
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <vector>

#include "furrow/backend/config.hpp"
#include "furrow/backend/summary.hpp"
#include "furrow/core/pose_graph.hpp"

namespace furrow::backend {

/// Initialises (config.init), rejects outlier loops (config.reject_loops), solves. Throws
/// InputError naming the edge for a missing node or a non-finite pose or information.
Summary Optimize(PoseGraph& graph, const BackendConfig& config = {});

/// Marginal covariances at the graph's current poses (call after Optimize), leaving out the
/// listed edges. Perturbation T_w_k * Exp(xi), xi = (translation, rotation); planar graphs fill
/// the (x, y, yaw) entries. nullopt when Ceres finds the problem rank deficient.
std::optional<std::map<std::int64_t, Matrix6d>> MarginalCovariances(
    const PoseGraph& graph, const std::vector<std::int64_t>& node_ids,
    const std::vector<std::int64_t>& excluded_edges = {}, const BackendConfig& config = {});

/// Incremental use: add nodes and edges as they come, re-optimise warm-started.
class PoseGraphOptimizer {
 public:
  explicit PoseGraphOptimizer(BackendConfig config = {}, bool planar = false);
  /// T_w_k is the initial guess (odometry). Throws InputError on a duplicate id.
  void AddNode(std::int64_t id, const Pose& T_w_k, bool fixed = false);
  /// Returns the new edge's id. Throws InputError when a node is missing.
  std::int64_t AddEdge(std::int64_t a, std::int64_t b, const Pose& T_a_b,
                       const Matrix6d& information, EdgeKind kind);
  /// Multiplies the information of every edge of `kind` by `factor` (> 0): e.g. odometry whose
  /// drift the loops show to be larger than its information says.
  void ScaleInformation(EdgeKind kind, double factor);
  /// Removes an edge (a loop the caller no longer keeps). Throws InputError when missing.
  void RemoveEdge(std::int64_t edge_id);
  /// First call: config.init. Later calls start from the last solution and its loop decisions;
  /// nodes added since are placed by composing their edges from already optimised nodes.
  Summary Optimize();
  /// Re-optimises without edge `edge_id`, warm-started; this optimiser is left unchanged.
  Summary OptimizeWithout(std::int64_t edge_id, PoseGraph& solution) const;
  const PoseGraph& graph() const { return graph_; }

 private:
  BackendConfig config_;
  PoseGraph graph_;
  std::set<std::int64_t> solved_;    ///< nodes that took part in the last solution
  std::set<std::int64_t> rejected_;  ///< loops the last solution left out (its warm start)
  std::int64_t next_edge_id_ = 0;
};

}  // namespace furrow::backend
