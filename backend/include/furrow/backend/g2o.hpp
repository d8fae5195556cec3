// g2o pose-graph files: VERTEX_SE3:QUAT, EDGE_SE3:QUAT, VERTEX_SE2, EDGE_SE2, FIX, and the
// priors EDGE_SE3_PRIOR (with an identity PARAMS_SE3OFFSET) and EDGE_SE2_PRIOR. Vertex ids are
// kept; edge ids are the edges' order in the file. An edge between consecutive ids (|b - a| = 1)
// is odometry, any other a loop. Information is the upper triangle, row by row, in g2o's order
// (x y z qx qy qz, or x y theta), which is the backend's tangent order. Reading rejects what no
// real graph holds (the limits below), so that nothing absurd reaches the solver.
#pragma once

#include <cstdint>
#include <istream>
#include <string>

#include "furrow/core/pose_graph.hpp"

namespace furrow::backend {

/// Largest vertex id read: g2o's own ids are C ints (ids are 0 .. 2^31 - 1).
inline constexpr std::int64_t kMaxG2oId = 2147483647;
/// Quaternions with | |q| - 1 | within this are normalised (files round them to a few digits);
/// beyond it they are rejected.
inline constexpr double kG2oQuaternionTolerance = 1e-3;
/// Largest |translation| of a vertex or an edge, m (no field is that far from its origin).
inline constexpr double kMaxG2oTranslationM = 1e8;
/// Largest |entry| of an information matrix (a standard deviation of 1e-6 m or rad).
inline constexpr double kMaxG2oInformation = 1e12;

/// Reads a g2o file. Throws InputError naming the file and line (missing file, no vertex, unknown
/// tag, malformed or non-finite number, id out of 0..kMaxG2oId, quaternion not unit within the
/// tolerance, translation or information beyond the limits, information not positive
/// semi-definite, duplicate vertex, edge to a missing vertex, 2D and 3D mixed).
PoseGraph ReadG2o(const std::string& path);
/// The same from a stream; `name` is used in error messages.
PoseGraph ParseG2o(std::istream& in, const std::string& name);

/// Writes the graph atomically (SE2 records for planar graphs), with round-trip precision.
/// Throws EnvironmentError when the file cannot be written.
void WriteG2o(const std::string& path, const PoseGraph& graph);
/// The file's text.
std::string FormatG2o(const PoseGraph& graph);

}  // namespace furrow::backend
