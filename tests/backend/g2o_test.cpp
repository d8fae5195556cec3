// g2o reading and writing: records, ids, information layout, exact round trips, and errors that
// name the file and line.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>

#include "furrow/backend/g2o.hpp"
#include "furrow/core/errors.hpp"

namespace furrow::backend {
namespace {

PoseGraph Parse(const std::string& text) {
  std::istringstream in(text);
  return ParseG2o(in, "test.g2o");
}

// The InputError's location for a malformed file, or "no error".
std::string ErrorLocation(const std::string& text, std::string* reason = nullptr) {
  try {
    Parse(text);
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "test.g2o");
    if (reason != nullptr) *reason = e.reason();
    return e.location();
  }
  return "no error";
}

const char* const kSe3 =
    "VERTEX_SE3:QUAT 10 0 0 0 0 0 0 1\n"
    "# a comment\n"
    "VERTEX_SE3:QUAT 11 1 2 3 0 0 0.7071067811865476 0.7071067811865476\n"
    "VERTEX_SE3:QUAT 15 4 5 6 0 0 0 1\n"
    "EDGE_SE3:QUAT 10 11 1 2 3 0 0 0.7071067811865476 0.7071067811865476 "
    "101 1 2 3 4 5 102 6 7 8 9 103 10 11 12 104 13 14 105 15 106\n"
    "EDGE_SE3:QUAT 15 10 -4 -5 -6 0 0 0 1 "
    "1 0 0 0 0 0 1 0 0 0 0 1 0 0 0 1 0 0 1 0 1\n"
    "FIX 10\n";

TEST(G2o, ReadsSe3VerticesEdgesAndFix) {
  const PoseGraph graph = Parse(kSe3);
  EXPECT_FALSE(graph.planar);
  ASSERT_EQ(graph.nodes.size(), 3u);
  EXPECT_TRUE(graph.nodes.at(10).fixed);
  EXPECT_FALSE(graph.nodes.at(11).fixed);
  EXPECT_NEAR(graph.nodes.at(11).T_w_k.translation().z(), 3.0, 0.0);
  EXPECT_NEAR(graph.nodes.at(11).T_w_k.AngleRad(), M_PI / 2.0, 1e-12);
  ASSERT_EQ(graph.edges.size(), 2u);
  const PoseGraphEdge& e = graph.edges[0];
  EXPECT_EQ(e.id, 0);
  EXPECT_EQ(e.a, 10);
  EXPECT_EQ(e.b, 11);
  EXPECT_EQ(e.kind, EdgeKind::kOdometry);
  EXPECT_EQ(graph.edges[1].kind, EdgeKind::kLoop);
  // Upper triangle row by row: (0,0)=101 (0,1)=1 ... (0,5)=5 (1,1)=102 ... (5,5)=106.
  EXPECT_EQ(e.information(0, 5), 5.0);
  EXPECT_EQ(e.information(5, 0), 5.0);
  EXPECT_EQ(e.information(1, 1), 102.0);
  EXPECT_EQ(e.information(4, 5), 15.0);
  EXPECT_EQ(e.information(5, 5), 106.0);
}

TEST(G2o, ReadsSe2IntoThePlanarEmbedding) {
  const PoseGraph graph = Parse(
      "VERTEX_SE2 0 0 0 0\nVERTEX_SE2 1 1 0.5 0.3\n"
      "EDGE_SE2 0 1 1 0.5 0.3 10 1 2 20 3 30\n");
  EXPECT_TRUE(graph.planar);
  const Pose& T = graph.nodes.at(1).T_w_k;
  EXPECT_EQ(T.translation().z(), 0.0);
  EXPECT_NEAR(LogSO3(T.quaternion()).z(), 0.3, 1e-15);
  const Matrix6d& info = graph.edges[0].information;
  EXPECT_EQ(info(0, 0), 10.0);
  EXPECT_EQ(info(0, 1), 1.0);
  EXPECT_EQ(info(0, 5), 2.0);
  EXPECT_EQ(info(1, 1), 20.0);
  EXPECT_EQ(info(1, 5), 3.0);
  EXPECT_EQ(info(5, 5), 30.0);
  EXPECT_EQ(info(2, 2), 0.0);
}

// Writing then reading gives the same graph: exactly for SE(3) (the text is a fixed point), and
// to the last bit of the yaw for SE(2), which is stored as a rotation.
void ExpectSameGraph(const PoseGraph& a, const PoseGraph& b) {
  ASSERT_EQ(a.nodes.size(), b.nodes.size());
  ASSERT_EQ(a.edges.size(), b.edges.size());
  EXPECT_EQ(a.planar, b.planar);
  for (const auto& [id, node] : a.nodes) {
    const Pose& T = b.nodes.at(id).T_w_k;
    EXPECT_EQ(T.translation(), node.T_w_k.translation());
    EXPECT_LT((T.quaternion().coeffs() - node.T_w_k.quaternion().coeffs()).norm(), 1e-15);
    EXPECT_EQ(b.nodes.at(id).fixed, node.fixed);
  }
  for (std::size_t k = 0; k < a.edges.size(); ++k) {
    EXPECT_EQ(b.edges[k].a, a.edges[k].a);
    EXPECT_EQ(b.edges[k].b, a.edges[k].b);
    EXPECT_EQ(b.edges[k].kind, a.edges[k].kind);
    EXPECT_EQ(b.edges[k].information, a.edges[k].information);
    EXPECT_EQ(b.edges[k].T_a_b.translation(), a.edges[k].T_a_b.translation());
  }
}

TEST(G2o, Se3RoundTripIsExact) {
  const PoseGraph first = Parse(kSe3);
  const std::string written = FormatG2o(first);
  const PoseGraph second = Parse(written);
  ExpectSameGraph(first, second);
  EXPECT_EQ(FormatG2o(second), written);
}

TEST(G2o, Se2RoundTripKeepsIdsAndValues) {
  const PoseGraph first = Parse(
      "VERTEX_SE2 3 0.1 0.2 -3.1\nVERTEX_SE2 4 1 0.5 0.3\n"
      "EDGE_SE2 3 4 1 0.5 0.3 10 1 2 20 3 30\nEDGE_SE2_PRIOR 4 1 0.5 0.3 1 0 0 1 0 1\n"
      "FIX 3\n");
  const PoseGraph second = Parse(FormatG2o(first));
  ExpectSameGraph(first, second);
  EXPECT_EQ(second.edges[1].kind, EdgeKind::kPrior);
}

TEST(G2o, Se3PriorRoundTrips) {
  PoseGraph graph = Parse(kSe3);
  PoseGraphEdge prior;
  prior.id = 2;
  prior.a = prior.b = 11;
  prior.kind = EdgeKind::kPrior;
  prior.T_a_b = Pose(Eigen::Quaterniond(0.5, 0.5, 0.5, 0.5), Eigen::Vector3d(1, 2, 3));
  graph.edges.push_back(prior);
  const PoseGraph back = Parse(FormatG2o(graph));
  ASSERT_EQ(back.edges.size(), 3u);
  EXPECT_EQ(back.edges[2].kind, EdgeKind::kPrior);
  EXPECT_EQ(back.edges[2].a, 11);
  EXPECT_EQ(back.edges[2].T_a_b.translation(), prior.T_a_b.translation());
}

TEST(G2o, WriteAndReadAFile) {
  const std::string path = ::testing::TempDir() + "furrow_g2o_test.g2o";
  WriteG2o(path, Parse(kSe3));
  const PoseGraph back = ReadG2o(path);
  EXPECT_EQ(back.nodes.size(), 3u);
  EXPECT_EQ(back.edges.size(), 2u);
  std::remove(path.c_str());
}

TEST(G2o, ErrorsNameTheLine) {
  std::string reason;
  EXPECT_EQ(ErrorLocation("VERTEX_SE3:QUAT 0 0 0 0 0 0 0 1\nVERTEX_XY 1 2 3\n", &reason), "line 2");
  EXPECT_NE(reason.find("VERTEX_XY"), std::string::npos);
  EXPECT_EQ(ErrorLocation("VERTEX_SE3:QUAT 0 0 0 0 0 0 0\n", &reason), "line 1");
  EXPECT_EQ(reason, "too few values");
  EXPECT_EQ(ErrorLocation("VERTEX_SE3:QUAT 0 0 0 0 0 0 0 1 9\n", &reason), "line 1");
  EXPECT_EQ(reason, "unexpected extra values");
  EXPECT_EQ(ErrorLocation("\nVERTEX_SE2 0 0 zero 0\n", &reason), "line 2");
  EXPECT_EQ(reason, "malformed number 'zero'");
  EXPECT_EQ(ErrorLocation("VERTEX_SE2 0 0 nan 0\n", &reason), "line 1");
  EXPECT_EQ(reason, "non-finite value 'nan'");
  EXPECT_EQ(ErrorLocation("VERTEX_SE2 x 0 0 0\n"), "line 1");
  EXPECT_EQ(ErrorLocation("VERTEX_SE3:QUAT 0 0 0 0 0 0 0 0\n", &reason), "line 1");
  EXPECT_EQ(reason, "quaternion norm 0 is not 1 (tolerance 0.001)");
}

TEST(G2o, EmptyFileIsAnError) {
  for (const char* text : {"", "\n", "# only a comment\n"}) {
    std::string reason;
    EXPECT_EQ(ErrorLocation(text, &reason), "") << text;
    EXPECT_EQ(reason, "no vertices (an empty graph)");
  }
}

const char* const kEdge01 = "EDGE_SE3:QUAT 0 1 ";
const char* const kUnitInformation = " 1 0 0 0 0 0 1 0 0 0 0 1 0 0 0 1 0 0 1 0 1\n";

std::string TwoVertices(const std::string& second_vertex, const std::string& edge) {
  return "VERTEX_SE3:QUAT 0 0 0 0 0 0 0 1\nVERTEX_SE3:QUAT 1 " + second_vertex + "\n" + edge;
}

TEST(G2o, QuaternionsNearUnitAreNormalisedOthersRejected) {
  // Six digits, as files are written: normalised.
  const PoseGraph graph = Parse(TwoVertices("1 0 0 0 0 0.7071 0.7071", ""));
  EXPECT_NEAR(graph.nodes.at(1).T_w_k.quaternion().norm(), 1.0, 1e-15);
  EXPECT_NEAR(graph.nodes.at(1).T_w_k.AngleRad(), M_PI / 2.0, 1e-12);
  std::string reason;
  EXPECT_EQ(ErrorLocation(TwoVertices("1 0 0 0 0 0 1e300", ""), &reason), "line 2");
  EXPECT_NE(reason.find("quaternion norm 1e+300 is not 1"), std::string::npos) << reason;
  EXPECT_EQ(ErrorLocation(TwoVertices("1 0 0 0 0 0 1.01", ""), &reason), "line 2");
  EXPECT_NE(reason.find("quaternion norm 1.01 is not 1"), std::string::npos) << reason;
  EXPECT_EQ(ErrorLocation(TwoVertices("1 0 0 0 0 0 1",
                                      std::string(kEdge01) + "1 0 0 0 0 0 2" + kUnitInformation),
                          &reason),
            "line 3");
  EXPECT_NE(reason.find("quaternion norm 2"), std::string::npos) << reason;
}

TEST(G2o, AbsurdTranslationsAndInformationAreRejected) {
  std::string reason;
  EXPECT_EQ(ErrorLocation(TwoVertices("2e8 0 0 0 0 0 1", ""), &reason), "line 2");
  EXPECT_EQ(reason, "translation of 2e+08 m is beyond 1e+08 m");
  EXPECT_EQ(ErrorLocation("VERTEX_SE2 0 0 -1e300 0\n", &reason), "line 1");
  EXPECT_NE(reason.find("translation of 1e+300 m"), std::string::npos);
  const std::string vertices = "VERTEX_SE3:QUAT 0 0 0 0 0 0 0 1\nVERTEX_SE3:QUAT 1 1 0 0 0 0 0 1\n";
  EXPECT_EQ(ErrorLocation(vertices + kEdge01 +
                              "1 0 0 0 0 0 1 1e300 0 0 0 0 0 1 0 0 0 0 1 0 0 0 1 "
                              "0 0 1 0 1\n",
                          &reason),
            "line 3");
  EXPECT_EQ(reason, "information entry 1e+300 is beyond 1e+12");
  EXPECT_EQ(ErrorLocation(vertices + kEdge01 +
                              "1 0 0 0 0 0 1 1 0 0 0 0 0 1 0 0 0 0 -1 0 0 0 1 "
                              "0 0 1 0 1\n",
                          &reason),
            "line 3");
  EXPECT_NE(reason.find("not positive semi-definite"), std::string::npos) << reason;
  EXPECT_EQ(ErrorLocation("VERTEX_SE2 0 0 0 0\nVERTEX_SE2 1 1 0 0\n"
                          "EDGE_SE2 0 1 1 0 0 1 2 0 1 0 1\n",
                          &reason),
            "line 3");
  EXPECT_NE(reason.find("not positive semi-definite"), std::string::npos) << reason;
  // A singular (but semi-definite) matrix is left to the backend's repair, as real graphs carry.
  EXPECT_EQ(ErrorLocation(vertices + kEdge01 +
                          "1 0 0 0 0 0 1 1 0 0 0 0 0 1 0 0 0 0 1 0 0 0 1 "
                          "0 0 1 0 0\n"),
            "no error");
}

TEST(G2o, IdsOutOfRangeAreRejected) {
  std::string reason;
  EXPECT_EQ(ErrorLocation("VERTEX_SE2 2147483647 0 0 0\n"), "no error");
  EXPECT_EQ(ErrorLocation("VERTEX_SE2 2147483648 0 0 0\n", &reason), "line 1");
  EXPECT_EQ(reason, "vertex id 2147483648 is out of range (0..2147483647)");
  EXPECT_EQ(ErrorLocation("VERTEX_SE2 99999999999999999999 0 0 0\n", &reason), "line 1");
  EXPECT_EQ(reason, "vertex id 99999999999999999999 is out of range (0..2147483647)");
  EXPECT_EQ(ErrorLocation("VERTEX_SE2 -5 0 0 0\n", &reason), "line 1");
  EXPECT_EQ(reason, "vertex id -5 is out of range (0..2147483647)");
  EXPECT_EQ(ErrorLocation("VERTEX_SE2 0 0 0 0\nFIX 0 4294967296\n", &reason), "line 2");
  EXPECT_NE(reason.find("4294967296"), std::string::npos);
}

TEST(G2o, ErrorsQuoteAShortPrintableExcerpt) {
  std::string reason;
  const std::string garbage = "VERTEX_SE2 0 0 0 0\n\x1b[31m\xff\xfe" + std::string(500, 'A') + "\n";
  EXPECT_EQ(ErrorLocation(garbage, &reason), "line 2");
  EXPECT_EQ(reason.find('\x1b'), std::string::npos);
  EXPECT_NE(reason.find("'\\x1b[31m\\xff\\xfeAAA"), std::string::npos) << reason;
  EXPECT_LT(reason.size(), 80u) << reason;
  EXPECT_EQ(ErrorLocation(std::string("VERTEX_SE2 0 0 0 0\n\0\x01\x02\n", 23), &reason), "line 2");
  EXPECT_NE(reason.find("NUL byte"), std::string::npos);
  EXPECT_EQ(ErrorLocation("VERTEX_SE2 0 0 " + std::string(300, '7') + "x 0\n", &reason), "line 1");
  EXPECT_LT(reason.size(), 80u) << reason;
}

TEST(G2o, StructuralErrorsNameTheLine) {
  std::string reason;
  EXPECT_EQ(ErrorLocation("VERTEX_SE2 0 0 0 0\nVERTEX_SE2 0 1 0 0\n", &reason), "line 2");
  EXPECT_NE(reason.find("duplicate vertex id 0"), std::string::npos);
  EXPECT_EQ(ErrorLocation("VERTEX_SE2 0 0 0 0\nEDGE_SE2 0 7 1 0 0 1 0 0 1 0 1\n", &reason),
            "line 2");
  EXPECT_NE(reason.find("vertex 7"), std::string::npos);
  EXPECT_EQ(ErrorLocation("VERTEX_SE2 0 0 0 0\nVERTEX_SE3:QUAT 1 0 0 0 0 0 0 1\n", &reason),
            "line 2");
  EXPECT_NE(reason.find("mixes"), std::string::npos);
  EXPECT_EQ(ErrorLocation("VERTEX_SE2 0 0 0 0\nFIX 3\n"), "line 2");
  EXPECT_EQ(ErrorLocation("VERTEX_SE2 0 0 0 0\nEDGE_SE2 0 0 1 0 0 1 0 0 1 0 1\n"), "line 2");
  EXPECT_EQ(ErrorLocation("VERTEX_SE3:QUAT 0 0 0 0 0 0 0 1\n"
                          "EDGE_SE3_PRIOR 0 5 0 0 0 0 0 0 1 1 0 0 0 0 0 1 0 0 0 0 1 0 0 0 1 "
                          "0 0 1 0 1\n"),
            "line 2");
}

TEST(G2o, MissingFileIsAnInputError) {
  try {
    ReadG2o("/nonexistent/graph.g2o");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "/nonexistent/graph.g2o");
  }
}

}  // namespace
}  // namespace furrow::backend
