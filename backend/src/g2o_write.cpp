#include <cmath>
#include <string>

#include "furrow/backend/g2o.hpp"
#include "furrow/core/atomic_file.hpp"
#include "furrow/core/errors.hpp"
#include "furrow/core/format.hpp"

namespace furrow::backend {
namespace {

void Put(std::string& out, double v) {
  out += ' ';
  out += Shortest(v);
}

void Put(std::string& out, std::int64_t v) {
  out += ' ';
  out += std::to_string(v);
}

// Never writes what ReadG2o would reject: a non-finite value or a quaternion that is not unit.
void CheckWritable(const Pose& T) {
  FURROW_CHECK(T.IsFinite() && std::abs(T.quaternion().norm() - 1.0) < 1e-9,
               "writing a non-finite pose or a quaternion that is not unit to g2o");
}

void PutSe3(std::string& out, const Pose& T) {
  CheckWritable(T);
  for (int i = 0; i < 3; ++i)
    Put(out, T.translation()[i]);
  for (int i = 0; i < 4; ++i)
    Put(out, T.quaternion().coeffs()[i]);  // x y z w
}

void PutSe2(std::string& out, const Pose& T) {
  CheckWritable(T);
  Put(out, T.translation().x());
  Put(out, T.translation().y());
  Put(out, LogSO3(T.quaternion()).z());
}

void PutInformation(std::string& out, const Matrix6d& info, bool planar) {
  const int n = planar ? 3 : 6;
  for (int r = 0; r < n; ++r) {
    for (int c = r; c < n; ++c) {
      Put(out, planar ? info(kPlanarInformationIndex[r], kPlanarInformationIndex[c]) : info(r, c));
    }
  }
}

bool HasPrior(const PoseGraph& graph) {
  for (const PoseGraphEdge& e : graph.edges) {
    if (e.kind == EdgeKind::kPrior) return true;
  }
  return false;
}

void PutEdge(std::string& out, const PoseGraphEdge& e, bool planar) {
  const bool prior = e.kind == EdgeKind::kPrior;
  if (planar) {
    out += prior ? "EDGE_SE2_PRIOR" : "EDGE_SE2";
  } else {
    out += prior ? "EDGE_SE3_PRIOR" : "EDGE_SE3:QUAT";
  }
  Put(out, e.a);
  if (!prior) Put(out, e.b);
  if (prior && !planar) Put(out, std::int64_t{0});  // the identity offset declared above
  planar ? PutSe2(out, e.T_a_b) : PutSe3(out, e.T_a_b);
  PutInformation(out, e.information, planar);
  out += '\n';
}

}  // namespace

std::string FormatG2o(const PoseGraph& graph) {
  std::string out;
  out.reserve(graph.nodes.size() * 80 + graph.edges.size() * (graph.planar ? 120 : 300));
  for (const auto& [id, node] : graph.nodes) {
    out += graph.planar ? "VERTEX_SE2" : "VERTEX_SE3:QUAT";
    Put(out, id);
    graph.planar ? PutSe2(out, node.T_w_k) : PutSe3(out, node.T_w_k);
    out += '\n';
  }
  for (const auto& [id, node] : graph.nodes) {
    if (!node.fixed) continue;
    out += "FIX";
    Put(out, id);
    out += '\n';
  }
  if (!graph.planar && HasPrior(graph)) out += "PARAMS_SE3OFFSET 0 0 0 0 0 0 0 1\n";
  for (const PoseGraphEdge& e : graph.edges)
    PutEdge(out, e, graph.planar);
  return out;
}

void WriteG2o(const std::string& path, const PoseGraph& graph) {
  WriteFileAtomic(path, FormatG2o(graph));
}

}  // namespace furrow::backend
