#include <Eigen/Eigenvalues>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "furrow/backend/g2o.hpp"
#include "furrow/core/errors.hpp"
#include "furrow/core/excerpt.hpp"
#include "furrow/core/format.hpp"

namespace furrow::backend {
namespace {

constexpr double kPsdTolerance = 1e-6;  // relative to the largest |eigenvalue|

// Walks the whitespace-separated values of one line, naming the line in every error.
class LineParser {
 public:
  LineParser(const std::string& text, const std::string& file, int line)
      : p_(text.c_str()), file_(file), line_(line) {}

  std::string Tag() {
    Skip();
    const char* start = p_;
    while (*p_ != '\0' && !std::isspace(static_cast<unsigned char>(*p_)))
      ++p_;
    return std::string(start, p_);
  }
  // A vertex (or offset) id in 0..kMaxG2oId, the range of g2o's own int ids.
  std::int64_t Id(const char* what = "vertex id") {
    Skip();
    char* end = nullptr;
    errno = 0;
    const long long v = std::strtoll(p_, &end, 10);
    if (end == p_ || (*end != '\0' && !std::isspace(static_cast<unsigned char>(*end)))) {
      Fail(*p_ == '\0' ? std::string("too few values")
                       : std::string("expected an integer ") + what + ", got '" + Token() + "'");
    }
    if (errno == ERANGE || v < 0 || v > kMaxG2oId) {
      Fail(std::string(what) + " " + Token() + " is out of range (0.." + std::to_string(kMaxG2oId) +
           ")");
    }
    p_ = end;
    return v;
  }
  double Number() {
    Skip();
    char* end = nullptr;
    const double v = std::strtod(p_, &end);
    if (end == p_ || (*end != '\0' && !std::isspace(static_cast<unsigned char>(*end)))) {
      if (*p_ == '\0') Fail("too few values");
      Fail("malformed number '" + Token() + "'");
    }
    if (!std::isfinite(v)) Fail("non-finite value '" + Token() + "'");
    p_ = end;
    return v;
  }
  bool AtEnd() {
    Skip();
    return *p_ == '\0';
  }
  void End() {
    if (!AtEnd()) Fail("unexpected extra values");
  }
  [[noreturn]] void Fail(const std::string& reason) const {
    throw InputError(file_, "line " + std::to_string(line_), reason);
  }

 private:
  // The token at the current position, as an error may quote it.
  std::string Token() const {
    const char* end = p_;
    while (*end != '\0' && !std::isspace(static_cast<unsigned char>(*end)))
      ++end;
    return Excerpt(std::string_view(p_, static_cast<std::size_t>(end - p_)));
  }
  void Skip() {
    while (*p_ != '\0' && std::isspace(static_cast<unsigned char>(*p_)))
      ++p_;
  }
  const char* p_;
  const std::string& file_;
  int line_;
};

Eigen::Vector3d ReadTranslation(LineParser& in, bool planar) {
  Eigen::Vector3d t = Eigen::Vector3d::Zero();
  for (int i = 0; i < (planar ? 2 : 3); ++i)
    t[i] = in.Number();
  const double norm = t.stableNorm();
  if (norm > kMaxG2oTranslationM) {
    in.Fail("translation of " + General(norm, 3) + " m is beyond " +
            General(kMaxG2oTranslationM, 3) + " m");
  }
  return t;
}

// Files carry quaternions with a few digits: within kG2oQuaternionTolerance of unit norm they are
// normalised, beyond it they are no rotation (a typo, a corrupted value, an overflow).
Pose ReadSe3(LineParser& in) {
  const Eigen::Vector3d t = ReadTranslation(in, false);
  double v[4];
  for (double& x : v)
    x = in.Number();
  const Eigen::Quaterniond q(v[3], v[0], v[1], v[2]);
  const double norm = q.coeffs().stableNorm();
  if (!(std::abs(norm - 1.0) <= kG2oQuaternionTolerance)) {
    in.Fail("quaternion norm " + General(norm, 6) + " is not 1 (tolerance " +
            General(kG2oQuaternionTolerance, 1) + ")");
  }
  return Pose(q, t);
}

Pose ReadSe2(LineParser& in) {
  const Eigen::Vector3d t = ReadTranslation(in, true);
  const double yaw = in.Number();
  return Pose(ExpSO3(Eigen::Vector3d(0.0, 0.0, yaw)), t);
}

// Symmetric by construction (the file holds the upper triangle); the entries must be at most
// kMaxG2oInformation and the matrix positive semi-definite up to rounding (the backend repairs a
// singular one, as real datasets carry, but a negative eigenvalue is no information).
template <int N>
void CheckInformation(LineParser& in, const Eigen::Matrix<double, N, N>& info) {
  const double largest = info.cwiseAbs().maxCoeff();
  if (largest > kMaxG2oInformation) {
    in.Fail("information entry " + General(largest, 3) + " is beyond " +
            General(kMaxG2oInformation, 3));
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, N, N>> eigen(info,
                                                                         Eigen::EigenvaluesOnly);
  const double lowest = eigen.eigenvalues().minCoeff();
  const double top = eigen.eigenvalues().cwiseAbs().maxCoeff();
  if (lowest < -kPsdTolerance * top) {
    in.Fail("information matrix is not positive semi-definite (eigenvalue " + General(lowest, 3) +
            ")");
  }
}

Matrix6d ReadInformation(LineParser& in, bool planar) {
  Matrix6d info = Matrix6d::Zero();
  Eigen::Matrix3d planar_info = Eigen::Matrix3d::Zero();
  const int n = planar ? 3 : 6;
  for (int r = 0; r < n; ++r) {
    for (int c = r; c < n; ++c) {
      const int i = planar ? kPlanarInformationIndex[r] : r;
      const int j = planar ? kPlanarInformationIndex[c] : c;
      info(i, j) = info(j, i) = in.Number();
      if (planar) planar_info(r, c) = planar_info(c, r) = info(i, j);
    }
  }
  planar ? CheckInformation<3>(in, planar_info) : CheckInformation<6>(in, info);
  return info;
}

struct Reader {
  const std::string& name;
  PoseGraph graph;
  int dimension = 0;  // 0 until the first record says 2 or 3
  std::map<std::int64_t, int> vertex_line;
  std::vector<std::pair<std::int64_t, int>> fixes;  // vertex id, line
  std::vector<int> edge_line;
  std::map<std::int64_t, int> offsets;  // identity PARAMS_SE3OFFSET ids

  void Dimension(LineParser& in, int d) {
    if (dimension == 0) dimension = d;
    if (dimension != d) in.Fail("mixes 2D (SE2) and 3D (SE3) records");
    graph.planar = dimension == 2;
  }
  void Vertex(LineParser& in, int line, int d) {
    Dimension(in, d);
    const std::int64_t id = in.Id();
    const Pose T = d == 3 ? ReadSe3(in) : ReadSe2(in);
    const auto [it, inserted] = vertex_line.emplace(id, line);
    if (!inserted) {
      in.Fail("duplicate vertex id " + std::to_string(id) + " (first on line " +
              std::to_string(it->second) + ")");
    }
    graph.nodes[id].T_w_k = T;
  }
  void Edge(LineParser& in, int line, int d, bool prior) {
    Dimension(in, d);
    PoseGraphEdge e;
    e.id = static_cast<std::int64_t>(graph.edges.size());
    e.a = in.Id();
    e.b = prior ? e.a : in.Id();
    if (prior && d == 3 && offsets.count(in.Id("offset id")) == 0) {
      in.Fail("EDGE_SE3_PRIOR names an offset no identity PARAMS_SE3OFFSET declared");
    }
    e.T_a_b = d == 3 ? ReadSe3(in) : ReadSe2(in);
    e.information = ReadInformation(in, d == 2);
    e.kind = prior ? EdgeKind::kPrior
                   : (std::abs(e.b - e.a) == 1 ? EdgeKind::kOdometry : EdgeKind::kLoop);
    if (!prior && e.a == e.b) in.Fail("edge from a vertex to itself");
    graph.edges.push_back(e);
    edge_line.push_back(line);
  }
  void Offset(LineParser& in, int line) {
    const std::int64_t id = in.Id("offset id");
    const Pose T = ReadSe3(in);
    if (T.translation().norm() > 0.0 || T.AngleRad() > 0.0) {
      in.Fail("only the identity PARAMS_SE3OFFSET is supported");
    }
    offsets[id] = line;
  }
  void Fix(LineParser& in, int line) {
    do {
      fixes.emplace_back(in.Id(), line);
    } while (!in.AtEnd());
  }
  void Line(const std::string& text, int line) {
    LineParser in(text, name, line);
    if (text.find('\0') != std::string::npos) in.Fail("holds a NUL byte: not a g2o text file");
    const std::string tag = in.Tag();
    if (tag.empty() || tag[0] == '#') return;
    if (tag == "VERTEX_SE3:QUAT") {
      Vertex(in, line, 3);
    } else if (tag == "VERTEX_SE2") {
      Vertex(in, line, 2);
    } else if (tag == "EDGE_SE3:QUAT" || tag == "EDGE_SE2" || tag == "EDGE_SE3_PRIOR" ||
               tag == "EDGE_SE2_PRIOR") {
      Edge(in, line, tag.find("SE3") != std::string::npos ? 3 : 2,
           tag.find("PRIOR") != std::string::npos);
    } else if (tag == "PARAMS_SE3OFFSET") {
      Offset(in, line);
    } else if (tag == "FIX") {
      Fix(in, line);
    } else {
      in.Fail("unsupported record '" + Excerpt(tag) + "'");
    }
    in.End();
  }
  // References are checked once the whole file is read (g2o allows any order).
  void Resolve() {
    auto fail = [&](int line, const std::string& reason) {
      throw InputError(name, "line " + std::to_string(line), reason);
    };
    for (const auto& [id, line] : fixes) {
      const auto it = graph.nodes.find(id);
      if (it == graph.nodes.end())
        fail(line, "FIX names vertex " + std::to_string(id) + ", which the file does not define");
      it->second.fixed = true;
    }
    for (std::size_t k = 0; k < graph.edges.size(); ++k) {
      for (const std::int64_t id : {graph.edges[k].a, graph.edges[k].b}) {
        if (graph.nodes.count(id) == 0) {
          fail(edge_line[k],
               "edge references vertex " + std::to_string(id) + ", which the file does not define");
        }
      }
    }
  }
};

}  // namespace

PoseGraph ParseG2o(std::istream& in, const std::string& name) {
  Reader reader{name, {}, 0, {}, {}, {}, {}};
  std::string text;
  for (int line = 1; std::getline(in, text); ++line)
    reader.Line(text, line);
  if (in.bad()) throw InputError(name, "", "read error");
  if (reader.graph.nodes.empty()) throw InputError(name, "", "no vertices (an empty graph)");
  reader.Resolve();
  return std::move(reader.graph);
}

PoseGraph ReadG2o(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "", "cannot open the file");
  return ParseG2o(in, path);
}

}  // namespace furrow::backend
