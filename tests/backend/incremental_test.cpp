// Incremental use: nodes and edges added as they come, warm-started re-optimisation,
// leave-one-out of a loop, removing a loop and scaling the odometry information, and marginal
// covariances.
#include <gtest/gtest.h>

#include "furrow/backend/backend.hpp"
#include "furrow/core/errors.hpp"
#include "sim_graph.hpp"

namespace furrow::backend {
namespace {

test::SimGraph SmallField(double false_ratio) {
  test::SimOptions options;
  options.rows = 4;
  options.poses_per_row = 20;
  options.false_ratio = false_ratio;
  return test::MakeFieldGraph(options, 21);
}

double MaxTranslationGap(const PoseGraph& a, const PoseGraph& b) {
  double worst = 0.0;
  for (const auto& [id, node] : a.nodes) {
    worst = std::max(worst, (node.T_w_k.translation() - b.nodes.at(id).T_w_k.translation()).norm());
  }
  return worst;
}

// Feeds the graph node by node (edges once both ends exist), optimising when loops arrived and
// at least 8 nodes came since the last optimisation.
PoseGraphOptimizer FeedIncrementally(const PoseGraph& graph, int& optimisations) {
  PoseGraphOptimizer optimizer;
  optimisations = 0;
  std::size_t next_edge = 0;
  std::int64_t last_optimised = -100;
  bool loop = false;
  std::vector<PoseGraphEdge> edges = graph.edges;
  std::sort(edges.begin(), edges.end(), [](const PoseGraphEdge& x, const PoseGraphEdge& y) {
    return std::max(x.a, x.b) < std::max(y.a, y.b);
  });
  for (const auto& [id, node] : graph.nodes) {
    optimizer.AddNode(id, node.T_w_k);
    for (; next_edge < edges.size() && std::max(edges[next_edge].a, edges[next_edge].b) <= id;
         ++next_edge) {
      const PoseGraphEdge& e = edges[next_edge];
      optimizer.AddEdge(e.a, e.b, e.T_a_b, e.information, e.kind);
      loop = loop || e.kind == EdgeKind::kLoop;
    }
    if (loop && id - last_optimised >= 8) {
      optimizer.Optimize();
      ++optimisations;
      last_optimised = id;
      loop = false;
    }
  }
  return optimizer;
}

TEST(Incremental, WarmStartedRunsEndAtTheBatchSolution) {
  const test::SimGraph sim = SmallField(0.3);
  PoseGraph batch = sim.graph;
  const Summary batch_summary = Optimize(batch);
  int optimisations = 0;
  PoseGraphOptimizer optimizer = FeedIncrementally(sim.graph, optimisations);
  optimizer.Optimize();  // the edges that came after the last optimisation
  const Summary last = optimizer.Optimize();
  EXPECT_GT(optimisations, 5);
  EXPECT_EQ(optimizer.graph().nodes.size(), batch.nodes.size());
  EXPECT_EQ(last.rejected_loops.size(), batch_summary.rejected_loops.size());
  EXPECT_NEAR(last.final_cost, batch_summary.final_cost, 1e-6 * batch_summary.final_cost);
  EXPECT_LT(MaxTranslationGap(optimizer.graph(), batch), 1e-4);
  EXPECT_LE(last.iterations, 3) << "a warm start at the solution has little left to do";
}

TEST(Incremental, NewNodesArePlacedFromTheirOptimisedNeighbours) {
  const test::SimGraph sim = SmallField(0.0);
  PoseGraphOptimizer optimizer;
  for (const auto& [id, node] : sim.graph.nodes)
    optimizer.AddNode(id, node.T_w_k);
  for (const PoseGraphEdge& e : sim.graph.edges) {
    optimizer.AddEdge(e.a, e.b, e.T_a_b, e.information, e.kind);
  }
  optimizer.Optimize();
  const std::int64_t last = sim.graph.nodes.rbegin()->first;
  const Pose T_last = optimizer.graph().nodes.at(last).T_w_k;
  const Pose step(Eigen::Quaterniond::Identity(), Eigen::Vector3d(1, 0, 0));
  optimizer.AddNode(last + 1, Pose(Eigen::Quaterniond::Identity(), Eigen::Vector3d(99, 99, 99)));
  optimizer.AddEdge(last, last + 1, step, test::IsotropicInformation(0.02, 0.004),
                    EdgeKind::kOdometry);
  const Summary summary = optimizer.Optimize();
  EXPECT_LT(summary.initial_cost, 1e3) << "placed by composition, not at (99, 99, 99)";
  const Pose expected = T_last * step;
  EXPECT_LT(
      (optimizer.graph().nodes.at(last + 1).T_w_k.translation() - expected.translation()).norm(),
      1e-6);
}

TEST(Incremental, LeaveOneOutMatchesABatchWithoutThatLoop) {
  const test::SimGraph sim = SmallField(0.0);
  PoseGraphOptimizer optimizer;
  for (const auto& [id, node] : sim.graph.nodes)
    optimizer.AddNode(id, node.T_w_k);
  for (const PoseGraphEdge& e : sim.graph.edges) {
    optimizer.AddEdge(e.a, e.b, e.T_a_b, e.information, e.kind);
  }
  const Summary full = optimizer.Optimize();
  const PoseGraph before = optimizer.graph();
  const std::int64_t loop = sim.true_loops[sim.true_loops.size() / 2];

  PoseGraph without;
  const Summary loo = optimizer.OptimizeWithout(loop, without);
  EXPECT_EQ(without.edges.size(), sim.graph.edges.size() - 1);
  EXPECT_LT(loo.final_cost, full.final_cost);

  PoseGraph batch = sim.graph;
  batch.edges.erase(batch.edges.begin() + loop);
  Optimize(batch);
  EXPECT_LT(MaxTranslationGap(without, batch), 1e-4);
  EXPECT_EQ(MaxTranslationGap(optimizer.graph(), before), 0.0) << "the optimiser is untouched";
  EXPECT_THROW(optimizer.OptimizeWithout(123456, without), InputError);
}

TEST(Incremental, ARemovedLoopIsAsIfNeverAddedAndScalingTouchesOneKind) {
  const test::SimGraph sim = SmallField(0.0);
  PoseGraphOptimizer optimizer;
  for (const auto& [id, node] : sim.graph.nodes)
    optimizer.AddNode(id, node.T_w_k);
  for (const PoseGraphEdge& e : sim.graph.edges)
    optimizer.AddEdge(e.a, e.b, e.T_a_b, e.information, e.kind);
  const std::int64_t loop = sim.true_loops[sim.true_loops.size() / 2];
  optimizer.RemoveEdge(loop);
  EXPECT_EQ(optimizer.graph().edges.size(), sim.graph.edges.size() - 1);
  EXPECT_THROW(optimizer.RemoveEdge(loop), InputError);
  optimizer.Optimize();
  PoseGraph batch = sim.graph;
  batch.edges.erase(batch.edges.begin() + loop);
  Optimize(batch);
  EXPECT_LT(MaxTranslationGap(optimizer.graph(), batch), 1e-4);

  optimizer.ScaleInformation(EdgeKind::kOdometry, 0.25);
  for (std::size_t k = 0, j = 0; k < sim.graph.edges.size(); ++k) {
    if (static_cast<std::int64_t>(k) == loop) continue;
    const PoseGraphEdge& e = optimizer.graph().edges[j++];
    const double factor = e.kind == EdgeKind::kOdometry ? 0.25 : 1.0;
    EXPECT_LT((e.information - factor * sim.graph.edges[k].information).norm(),
              1e-9 * e.information.norm())
        << "edge " << k;
  }
}

TEST(Incremental, BadAdditionsAreInputErrors) {
  PoseGraphOptimizer optimizer;
  optimizer.AddNode(1, Pose());
  EXPECT_THROW(optimizer.AddNode(1, Pose()), InputError);
  EXPECT_THROW(optimizer.AddEdge(1, 2, Pose(), Matrix6d::Identity(), EdgeKind::kOdometry),
               InputError);
  EXPECT_EQ(optimizer.AddEdge(1, 1, Pose(), Matrix6d::Identity(), EdgeKind::kPrior), 0);
}

TEST(Covariance, TwoNodeGraphMatchesTheLinearisedInverse) {
  // Node 0 fixed at the identity, one edge to node 1 at the measurement: with
  // T_w_1 = T_hat * Exp(xi), the residual is blockdiag(R_ab, I) xi, so the covariance is
  // (J^T info J)^-1 with J = blockdiag(R_ab, I).
  const Pose T_ab(ExpSO3(Eigen::Vector3d(0.3, -0.2, 0.9)), Eigen::Vector3d(1.0, 2.0, 0.5));
  Matrix6d info = test::IsotropicInformation(0.1, 0.02);
  info(0, 4) = info(4, 0) = 30.0;
  PoseGraph graph;
  graph.nodes[0].fixed = true;
  graph.nodes[1].T_w_k = T_ab;
  PoseGraphEdge e;
  e.a = 0;
  e.b = 1;
  e.T_a_b = T_ab;
  e.information = info;
  graph.edges.push_back(e);
  const auto covariances = MarginalCovariances(graph, {1});
  ASSERT_TRUE(covariances.has_value());
  Matrix6d J = Matrix6d::Identity();
  J.topLeftCorner<3, 3>() = T_ab.rotation();
  const Matrix6d expected = (J.transpose() * info * J).inverse();
  EXPECT_LT((covariances->at(1) - expected).norm(), 1e-9 * expected.norm());
  EXPECT_THROW(MarginalCovariances(graph, {7}), InputError);
}

TEST(Covariance, GrowsAlongAnOdometryChain) {
  const test::SimGraph sim = SmallField(0.0);
  PoseGraph odometry = sim.graph;
  std::vector<std::int64_t> loops = sim.true_loops;
  const auto covariances = MarginalCovariances(odometry, {10, 40}, loops);
  ASSERT_TRUE(covariances.has_value());
  EXPECT_GT(covariances->at(40).trace(), covariances->at(10).trace());
  const auto with_loops = MarginalCovariances(odometry, {40});
  ASSERT_TRUE(with_loops.has_value());
  EXPECT_LT(with_loops->at(40).trace(), covariances->at(40).trace());
}

}  // namespace
}  // namespace furrow::backend
