#include <algorithm>
#include <cmath>
#include <string>

#include "furrow/backend/backend.hpp"
#include "furrow/core/errors.hpp"
#include "optimize_internal.hpp"

namespace furrow::backend {
namespace {

const char* const kSource = "pose graph";

// Places nodes outside `solved` by composing edges from nodes already placed (odometry first,
// in edge order, repeated until nothing changes). Unreachable nodes keep their given poses.
void PlaceNewNodes(PoseGraph& graph, const std::set<std::int64_t>& solved) {
  std::set<std::int64_t> placed = solved;
  for (bool changed = true; changed;) {
    changed = false;
    for (const EdgeKind pass : {EdgeKind::kOdometry, EdgeKind::kLoop}) {
      for (const PoseGraphEdge& e : graph.edges) {
        if (e.kind != pass) continue;
        const bool has_a = placed.count(e.a) != 0, has_b = placed.count(e.b) != 0;
        if (has_a == has_b) continue;
        if (has_a) {
          graph.nodes.at(e.b).T_w_k = graph.nodes.at(e.a).T_w_k * e.T_a_b;
          placed.insert(e.b);
        } else {
          graph.nodes.at(e.a).T_w_k = graph.nodes.at(e.b).T_w_k * e.T_a_b.Inverse();
          placed.insert(e.a);
        }
        changed = true;
      }
    }
  }
}

}  // namespace

PoseGraphOptimizer::PoseGraphOptimizer(BackendConfig config, bool planar) : config_(config) {
  graph_.planar = planar;
}

void PoseGraphOptimizer::AddNode(std::int64_t id, const Pose& T_w_k, bool fixed) {
  if (graph_.nodes.count(id) != 0) {
    throw InputError(kSource, "node " + std::to_string(id), "duplicate node id");
  }
  graph_.nodes[id] = PoseGraphNode{T_w_k, fixed};
}

std::int64_t PoseGraphOptimizer::AddEdge(std::int64_t a, std::int64_t b, const Pose& T_a_b,
                                         const Matrix6d& information, EdgeKind kind) {
  if (kind == EdgeKind::kPrior) b = a;
  for (const std::int64_t id : {a, b}) {
    if (graph_.nodes.count(id) == 0) {
      throw InputError(kSource, "edge " + std::to_string(a) + " -> " + std::to_string(b),
                       "node " + std::to_string(id) + " does not exist");
    }
  }
  PoseGraphEdge edge;
  edge.id = next_edge_id_++;
  edge.a = a;
  edge.b = b;
  edge.T_a_b = T_a_b;
  edge.information = information;
  edge.kind = kind;
  graph_.edges.push_back(edge);
  return edge.id;
}

void PoseGraphOptimizer::ScaleInformation(EdgeKind kind, double factor) {
  FURROW_CHECK(factor > 0.0 && std::isfinite(factor), "information scale must be positive");
  for (PoseGraphEdge& e : graph_.edges)
    if (e.kind == kind) e.information *= factor;
}

void PoseGraphOptimizer::RemoveEdge(std::int64_t edge_id) {
  auto& edges = graph_.edges;
  const auto it = std::find_if(edges.begin(), edges.end(),
                               [edge_id](const PoseGraphEdge& e) { return e.id == edge_id; });
  if (it == edges.end()) {
    throw InputError(kSource, "edge " + std::to_string(edge_id), "no such edge");
  }
  edges.erase(it);
  rejected_.erase(edge_id);
}

Summary PoseGraphOptimizer::Optimize() {
  BackendConfig config = config_;
  if (!solved_.empty()) {
    config.init = InitMode::kAsGiven;
    PlaceNewNodes(graph_, solved_);
  }
  const Summary summary = internal::OptimizeGraph(graph_, config, rejected_);
  for (const auto& [id, node] : graph_.nodes)
    solved_.insert(id);
  rejected_.clear();
  for (const RejectedLoop& loop : summary.rejected_loops)
    rejected_.insert(loop.edge_id);
  return summary;
}

Summary PoseGraphOptimizer::OptimizeWithout(std::int64_t edge_id, PoseGraph& solution) const {
  solution = graph_;
  auto& edges = solution.edges;
  const auto it = std::find_if(edges.begin(), edges.end(),
                               [edge_id](const PoseGraphEdge& e) { return e.id == edge_id; });
  if (it == edges.end()) {
    throw InputError(kSource, "edge " + std::to_string(edge_id), "no such edge");
  }
  edges.erase(it);
  BackendConfig config = config_;
  if (!solved_.empty()) {
    config.init = InitMode::kAsGiven;
    PlaceNewNodes(solution, solved_);
  }
  return internal::OptimizeGraph(solution, config, rejected_);
}

}  // namespace furrow::backend
