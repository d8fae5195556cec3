#include "chordal.hpp"
#include "furrow/backend/backend.hpp"
#include "furrow/core/stopwatch.hpp"
#include "gnc.hpp"
#include "graph_index.hpp"
#include "optimize_internal.hpp"
#include "problem.hpp"

namespace furrow::backend {
namespace {

using internal::GraphIndex;
using internal::GraphProblem;

constexpr int kMaxDecisionRounds = 3;

bool HasLoops(const PoseGraph& graph) {
  for (const PoseGraphEdge& e : graph.edges) {
    if (e.kind == EdgeKind::kLoop) return true;
  }
  return false;
}

std::vector<std::int64_t> EdgeIds(const PoseGraph& graph) {
  std::vector<std::int64_t> ids;
  ids.reserve(graph.edges.size());
  for (const PoseGraphEdge& e : graph.edges)
    ids.push_back(e.id);
  return ids;
}

void Initialise(PoseGraph& graph, const GraphIndex& index, GraphProblem& problem,
                const BackendConfig& config) {
  if (config.init != InitMode::kChordal) return;
  if (internal::ChordalInitialise(graph, index, std::vector<double>(graph.edges.size(), 1.0))) {
    problem.Load(graph);
  }
}

// Where GNC starts when loops do not fit: with chordal initialisation, the chordal estimate of
// the edges that are not loops (along an odometry chain, its exact composition), which no false
// loop can bend; otherwise, or when those edges leave nodes unanchored, the current estimate.
std::vector<double> GncStart(const PoseGraph& graph, const GraphIndex& index, GraphProblem& problem,
                             const BackendConfig& config) {
  const std::vector<double> current = problem.parameters();
  if (config.init != InitMode::kChordal) return current;
  std::vector<double> weights(graph.edges.size(), 1.0);
  for (std::size_t k = 0; k < weights.size(); ++k) {
    if (graph.edges[k].kind == EdgeKind::kLoop) weights[k] = 0.0;
  }
  PoseGraph odometry = graph;
  if (!internal::ChordalInitialise(odometry, index, weights)) return current;
  problem.Load(odometry);
  std::vector<double> start = problem.parameters();
  problem.SetParameters(current);
  return start;
}

// Final Levenberg-Marquardt solve; with rejection on, loops whose decision disagrees with their
// residual at the solution are flipped and the solve repeated (a few rounds at most).
internal::SolveResult SolveFinal(GraphProblem& problem, const BackendConfig& config,
                                 double chi2_threshold, int& iterations) {
  problem.EnableLoopLoss(config.loop_loss, config.loop_loss_scale);
  internal::SolveResult result =
      problem.Solve(config, config.max_iterations, config.function_tolerance);
  iterations += result.iterations;
  for (int round = 0; config.reject_loops && round < kMaxDecisionRounds; ++round) {
    if (!internal::ReviseLoopDecisions(problem, chi2_threshold)) break;
    result = problem.Solve(config, config.max_iterations, config.function_tolerance);
    iterations += result.iterations;
  }
  return result;
}

void RejectLoops(const PoseGraph& graph, const GraphIndex& index, GraphProblem& problem,
                 const BackendConfig& config, const std::set<std::int64_t>& rejected_before,
                 double chi2_threshold, int& iterations) {
  for (std::size_t k = 0; k < graph.edges.size(); ++k) {
    if (problem.IsLoop(k) && rejected_before.count(graph.edges[k].id)) problem.SetWeight(k, 0.0);
  }
  const std::vector<double> start = GncStart(graph, index, problem, config);
  internal::RejectOutlierLoops(problem, start, config, chi2_threshold, iterations);
}

}  // namespace

Summary Optimize(PoseGraph& graph, const BackendConfig& config) {
  return internal::OptimizeGraph(graph, config, {});
}

namespace internal {

Summary OptimizeGraph(PoseGraph& graph, const BackendConfig& config,
                      const std::set<std::int64_t>& rejected_before) {
  const Stopwatch watch;
  const GraphIndex index = internal::IndexGraph(graph, config.information_floor);
  Summary summary;
  summary.components = index.components;
  summary.repaired_information = index.repaired;
  GraphProblem problem(graph, index, config.loop_loss);
  summary.initial_cost = problem.Cost();
  if (graph.edges.empty()) {
    summary.termination = "nothing_to_optimise";
    summary.converged = true;
    summary.time_s = watch.ElapsedS();
    return summary;
  }
  Initialise(graph, index, problem, config);
  summary.init_time_s = watch.ElapsedS();
  summary.initialised_cost = problem.Cost();

  const double chi2_threshold = graph.planar ? config.loop_chi2_2d : config.loop_chi2_3d;
  if (config.reject_loops && HasLoops(graph)) {
    RejectLoops(graph, index, problem, config, rejected_before, chi2_threshold, summary.iterations);
  }
  const internal::SolveResult result =
      SolveFinal(problem, config, chi2_threshold, summary.iterations);
  summary.termination = result.termination;
  summary.converged = result.converged;
  summary.final_cost = problem.Cost();
  if (config.reject_loops) {
    summary.rejected_loops = internal::RejectedLoops(problem, EdgeIds(graph), chi2_threshold);
  }
  problem.Store(graph);
  summary.time_s = watch.ElapsedS();
  return summary;
}

}  // namespace internal
}  // namespace furrow::backend
