// Unit tests of what `furrow loops` writes (furrow/report/loops_report.hpp) on a hand-made run:
// eight keyframes along a path that comes back, one result of every kind, three detections (one
// correct, one wrong, one without ground truth for its query).
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "checks.hpp"
#include "furrow/report/loops_report.hpp"

namespace furrow::report {
namespace {

using loop::LoopStatus;
using testing::Columns;
using testing::Json;
using testing::JsonParser;
using testing::ReadCsv;
using testing::XmlProblem;

const std::string kHostileLog = "logs/a<b>&\"c";

Pose At(double x, double y) {
  return Pose(Eigen::Quaterniond::Identity(), Eigen::Vector3d(x, y, 0.0));
}

loop::LoopResult Result(std::int64_t query, LoopStatus status, std::int64_t match = -1) {
  loop::LoopResult r;
  r.status = status;
  r.query_id = query;
  r.query_t_s = 10.0 * static_cast<double>(query);
  r.has_match = match >= 0;
  r.match_id = match;
  r.match_t_s = match >= 0 ? 10.0 * static_cast<double>(match) : 0.0;
  r.times.bow_ms = 1.0 + static_cast<double>(query);
  r.times.query_ms = 0.5;
  r.times.retrieval_ms = 0.25;
  return r;
}

loop::LoopResult Detected(std::int64_t query, std::int64_t match, const Pose& T_m_q) {
  loop::LoopResult r = Result(query, LoopStatus::kLoopDetected, match);
  r.has_pose = true;
  r.T_m_q = T_m_q;
  r.inliers = r.geometry.inliers = 80;
  r.geometry.rms_px = 0.7;
  r.times.geometry_ms = 4.0;
  return r;
}

/// Keyframe i at t = 10 i s; ids 3, 4 and 6 come back within 0.5 m of ids 1, 0 and 2 at least
/// 20 s later; id 5 has no ground truth.
LoopsRun MakeRun() {
  LoopsRun run;
  run.log = kHostileLog;
  run.keyframe_source = "ground truth (0.5 m / 10 deg)";
  run.frames = 100;
  const std::vector<std::optional<Pose>> gt = {At(0, 0),   At(10, 0),    At(20, 0),   At(10, 0.5),
                                               At(0, 0.5), std::nullopt, At(20, 0.3), At(40, 0)};
  for (std::size_t i = 0; i < gt.size(); ++i) {
    slam::KeyframeRecord kf;
    kf.id = static_cast<std::int64_t>(i);
    kf.frame_index = 3 * i + 1;
    kf.t_s = 10.0 * static_cast<double>(i);
    kf.T_w_c_gt = gt[i];
    run.keyframes.push_back(kf);
  }
  for (std::size_t f = 0; f < run.frames; ++f)
    run.gt_frames.push_back(At(0.4 * static_cast<double>(f), 0.0));
  run.results = {
      Result(0, LoopStatus::kCloseMatchesOnly),
      Result(1, LoopStatus::kNoDbResults),
      Result(2, LoopStatus::kLowScores),
      Detected(3, 1, At(0.05, 0.5)),  // truth (0, 0.5): 5 cm off, correct
      Result(4, LoopStatus::kNoGeometricalConsistency, 0),
      Detected(5, 0, At(1, 0)),      // the query has no ground truth: not evaluated
      Detected(6, 0, At(0.1, 0.3)),  // truth is 20 m away: wrong
      Result(7, LoopStatus::kNoTemporalConsistency, 2),
  };
  run.keyframes_s = 1.5;
  run.detection_s = 0.25;
  return run;
}

class LoopsReport : public ::testing::Test {
 protected:
  void SetUp() override {
    run_ = MakeRun();
    Evaluate(config_, &run_);
  }
  eval::LoopMetricsConfig config_;
  LoopsRun run_;
};

TEST(StatusCounts, AllEightStatusesInEnumOrder) {
  const auto counts = StatusCounts(MakeRun().results);
  const std::vector<std::pair<std::string, int>> expected = {{"LOOP_DETECTED", 3},
                                                             {"CLOSE_MATCHES_ONLY", 1},
                                                             {"NO_DB_RESULTS", 1},
                                                             {"LOW_NSS_FACTOR", 0},
                                                             {"LOW_SCORES", 1},
                                                             {"NO_GROUPS", 0},
                                                             {"NO_TEMPORAL_CONSISTENCY", 1},
                                                             {"NO_GEOMETRICAL_CONSISTENCY", 1}};
  EXPECT_EQ(counts, expected);
  const auto none = StatusCounts({});
  ASSERT_EQ(none.size(), 8u);
  for (const auto& [name, n] : none)
    EXPECT_EQ(n, 0) << name;
}

TEST(StageTimes, GeometryOnlyWhereItRan) {
  const auto times = StageTimes(MakeRun().results);
  ASSERT_EQ(times.size(), 5u);
  EXPECT_EQ(times[0].first, "bow");
  EXPECT_EQ(static_cast<int>(times[0].second.count), 8);
  EXPECT_DOUBLE_EQ(times[0].second.max, 8.0);
  EXPECT_EQ(times[3].first, "retrieval_total");
  EXPECT_DOUBLE_EQ(times[3].second.max, 8.75);
  EXPECT_EQ(times[4].first, "geometry");
  EXPECT_EQ(static_cast<int>(times[4].second.count), 3);
  EXPECT_DOUBLE_EQ(times[4].second.median, 4.0);
}

TEST_F(LoopsReport, EvaluateJudgesEachDetectionWithGroundTruth) {
  ASSERT_TRUE(run_.metrics);
  ASSERT_EQ(run_.checks.size(), run_.results.size());
  EXPECT_EQ(run_.metrics->detections, 3);
  EXPECT_EQ(run_.metrics->evaluated, 2);
  EXPECT_EQ(run_.metrics->correct, 1);
  EXPECT_EQ(run_.metrics->wrong, 1);
  ASSERT_TRUE(run_.metrics->precision);
  EXPECT_DOUBLE_EQ(*run_.metrics->precision, 0.5);
  EXPECT_EQ(run_.metrics->revisit_keyframes, 3);
  ASSERT_TRUE(run_.checks[3]);
  EXPECT_TRUE(run_.checks[3]->correct);
  EXPECT_NEAR(run_.checks[3]->gt_distance_m, 0.5, 1e-12);
  EXPECT_NEAR(run_.checks[3]->translation_error_m, 0.05, 1e-12);
  EXPECT_TRUE(run_.checks[4]);   // a candidate without a pose is still checked
  EXPECT_FALSE(run_.checks[5]);  // its query has no ground truth
  ASSERT_TRUE(run_.checks[6]);
  EXPECT_FALSE(run_.checks[6]->correct);
  EXPECT_FALSE(run_.checks[0]);  // no match
}

TEST_F(LoopsReport, CsvHasOneRowPerKeyframe) {
  const auto rows = ReadCsv(LoopsCsv(run_));
  ASSERT_EQ(rows.size(), 1 + run_.keyframes.size());
  auto col = Columns(rows[0]);
  for (const char* name : {"query_id", "query_frame", "status", "match_id", "match_frame", "tx",
                           "qw", "gt_distance_m", "translation_error_m", "correct", "geometry_ms"})
    ASSERT_EQ(col.count(name), 1u) << name;
  for (std::size_t i = 0; i < run_.keyframes.size(); ++i) {
    const std::vector<std::string>& row = rows[i + 1];
    ASSERT_EQ(row.size(), rows[0].size()) << "row " << i;
    EXPECT_EQ(row[col["query_id"]], std::to_string(i));
    EXPECT_EQ(row[col["query_frame"]], std::to_string(3 * i + 1));
    EXPECT_EQ(row[col["status"]], loop::ToString(run_.results[i].status));
    EXPECT_EQ(row[col["match_id"]].empty(), !run_.results[i].has_match) << "row " << i;
    EXPECT_EQ(row[col["tx"]].empty(), !run_.results[i].has_pose) << "row " << i;
  }
  EXPECT_EQ(rows[4][col["match_frame"]], "4");  // keyframe 1
  EXPECT_DOUBLE_EQ(std::stod(rows[4][col["tx"]]), 0.05);
  EXPECT_DOUBLE_EQ(std::stod(rows[4][col["qw"]]), 1.0);
  EXPECT_NEAR(std::stod(rows[4][col["gt_distance_m"]]), 0.5, 1e-6);
  EXPECT_NEAR(std::stod(rows[4][col["translation_error_m"]]), 0.05, 1e-6);
  EXPECT_EQ(rows[4][col["correct"]], "1");
  EXPECT_EQ(rows[7][col["correct"]], "0");
  EXPECT_EQ(rows[6][col["correct"]], "");  // not evaluated
  EXPECT_EQ(rows[5][col["correct"]], "");  // no pose, not a detection
  EXPECT_EQ(rows[5][col["translation_error_m"]], "");
  EXPECT_FALSE(rows[5][col["gt_distance_m"]].empty());
}

TEST_F(LoopsReport, JsonSummaryCountsAndMetrics) {
  JsonParser parser;
  const std::optional<Json> j = parser.Parse(LoopsJson(run_));
  ASSERT_TRUE(j) << parser.error();
  EXPECT_EQ(j->Find("log").string, kHostileLog);
  EXPECT_EQ(j->Find("mode").string, "improved");
  EXPECT_EQ(j->Find("keyframes").number, 8);
  EXPECT_EQ(j->Find("detections").number, 3);
  EXPECT_EQ(j->Find("evaluated").number, 2);
  EXPECT_EQ(j->Find("correct").number, 1);
  EXPECT_EQ(j->Find("wrong").number, 1);
  EXPECT_EQ(j->Find("precision").number, 0.5);
  EXPECT_EQ(j->Find("revisit_keyframes").number, 3);
  // Every evaluated detection with a pose: 5 cm (correct) and 19.9 m (wrong).
  EXPECT_EQ(j->Find("translation_error_m").Find("count").number, 2);
  EXPECT_NEAR(j->Find("translation_error_m").Find("max").number, 19.9, 1e-6);
  EXPECT_NEAR(j->Find("gt_distance_m").Find("median").number, 0.5 * (0.5 + std::hypot(20, 0.3)),
              1e-6);
  ASSERT_TRUE(j->Has("status_counts"));
  const Json* counts = &j->Find("status_counts");
  const auto expected = StatusCounts(run_.results);
  ASSERT_EQ(counts->object.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(counts->object[i].first, expected[i].first);
    EXPECT_EQ(counts->object[i].second.number, expected[i].second);
  }
  EXPECT_EQ(j->Find("timing_ms").Find("geometry").Find("count").number, 3);
  EXPECT_EQ(j->Find("revisit_events").type, Json::Type::kArray);
  EXPECT_EQ(j->Find("detection_s").number, 0.25);
}

TEST(LoopsJson, WithoutGroundTruthTheMetricsAreNull) {
  LoopsRun run = MakeRun();
  for (slam::KeyframeRecord& kf : run.keyframes)
    kf.T_w_c_gt.reset();
  Evaluate({}, &run);
  EXPECT_FALSE(run.metrics);
  JsonParser parser;
  const std::optional<Json> j = parser.Parse(LoopsJson(run));
  ASSERT_TRUE(j) << parser.error();
  EXPECT_EQ(j->Find("detections").number, 3);
  for (const char* key : {"evaluated", "correct", "wrong", "precision", "recall"})
    EXPECT_EQ(j->Find(key).type, Json::Type::kNull) << key;
  EXPECT_EQ(ReadCsv(LoopsCsv(run)).size(), 9u);
  EXPECT_NE(LoopsText(run).find("no ground truth"), std::string::npos);
}

TEST_F(LoopsReport, TextSummary) {
  const std::string text = LoopsText(run_);
  EXPECT_EQ(text.rfind("loops: " + kHostileLog + ", 100 frames, 8 keyframes", 0), 0u) << text;
  EXPECT_NE(text.find("detections 3: 1 correct, 1 wrong, precision 50.0 %"), std::string::npos)
      << text;
  EXPECT_NE(text.find("statuses: LOOP_DETECTED 3 CLOSE_MATCHES_ONLY 1 NO_DB_RESULTS 1 LOW_SCORES 1 "
                      "NO_TEMPORAL_CONSISTENCY 1 NO_GEOMETRICAL_CONSISTENCY 1\n"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("translation error [cm]: median 997.500, mean 997.500"), std::string::npos)
      << text;
  EXPECT_NE(text.find("max 1990.000 (2)"), std::string::npos) << text;
}

TEST_F(LoopsReport, MapAndErrorPlotsAreWellFormedSvg) {
  for (const std::string& svg : {LoopsMapSvg(run_), LoopsErrorsSvg(run_)}) {
    EXPECT_TRUE(svg.rfind("<svg", 0) == 0 || svg.rfind("<?xml", 0) == 0);
    EXPECT_EQ(svg.substr(svg.size() - 7), "</svg>\n");
    EXPECT_EQ(XmlProblem(svg), "");
    EXPECT_EQ(svg.find(kHostileLog), std::string::npos);  // escaped
    EXPECT_NE(svg.find("a&lt;b&gt;&amp;&quot;c"), std::string::npos);
  }
  const std::string map = LoopsMapSvg(run_);
  // Two evaluated detections: a link and a cross (two lines) each; the wrong one in red.
  EXPECT_EQ(testing::Count(map, "stroke=\"#d22\""), 3u);
  EXPECT_NE(map.find("<polyline"), std::string::npos);  // the ground-truth path
  const std::string errors = LoopsErrorsSvg(run_);
  EXPECT_NE(errors.find("translation error [cm]"), std::string::npos);
  EXPECT_NE(errors.find("n 2, median"), std::string::npos);  // ground-truth distance: both
}

}  // namespace
}  // namespace furrow::report
