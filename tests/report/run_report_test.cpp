// Unit tests of what `furrow run` writes (furrow/report/run_report.hpp), part 1: the counters,
// keyframes.csv, loops.csv and metrics.json, on the runs of run_fixture.hpp.
#include <gtest/gtest.h>

#include <set>
#include <string>
#include <vector>

#include "furrow/eval/metrics.hpp"
#include "run_fixture.hpp"

namespace furrow::report {
namespace {

using testing::Columns;
using testing::Json;
using testing::kGapFrame;
using testing::kInput;
using testing::ReadCsv;
using testing::RunReport;
using testing::SimRun;

TEST_F(RunReport, TheRunsAreWhatTheTestsAssume) {
  const slam::Pipeline& off = *Off().pipeline;
  EXPECT_GE(off.keyframes().size(), 3u);
  EXPECT_TRUE(off.loops().empty());
  EXPECT_TRUE(off.frames()[kGapFrame].gap);
  const slam::Pipeline& on = *On().pipeline;
  EXPECT_EQ(on.detections().size(), on.keyframes().size());
  EXPECT_GE(on.loops().size(), 1u) << "the relaxed detector closed no loop: loops.csv untested";
  EXPECT_GE(AcceptedLoops(on), 1);
  EXPECT_LT(AcceptedLoops(on), static_cast<int>(on.loops().size()));  // some failed geometry
  EXPECT_GE(InjectedLoops(on, false), 1);
  EXPECT_EQ(InjectedLoops(on, true), 0);
}

TEST_F(RunReport, Counters) {
  for (const SimRun* run : {&Off(), &On()}) {
    const slam::Pipeline& p = *run->pipeline;
    EXPECT_EQ(TrackedFrames(p), p.OdometryTrajectory().size());
    EXPECT_EQ(TrackedFrames(p) + LostFrames(p) + run->info.unreadable, p.frames().size());
    std::set<int> segments;
    for (const slam::KeyframeNode& k : p.keyframes())
      segments.insert(k.segment);
    EXPECT_EQ(Segments(p), static_cast<int>(segments.size()));
    int accepted = 0, rejected = 0;
    for (const slam::LoopCandidate& c : p.loops()) {
      accepted += c.decision == slam::LoopDecision::kAccepted;
      rejected += c.decision == slam::LoopDecision::kRejectedConsistency ||
                  c.decision == slam::LoopDecision::kRejectedOdometry ||
                  c.decision == slam::LoopDecision::kRejectedBackend;
    }
    EXPECT_EQ(AcceptedLoops(p), accepted);
    EXPECT_EQ(RejectedLoops(p), rejected);
    EXPECT_DOUBLE_EQ(LengthM(p, run->info), run->info.evaluation->loops.ref_length_m);
    EXPECT_DOUBLE_EQ(LengthM(p, WithoutTruth(*run)), eval::PathLength(p.OdometryTrajectory()));
    EXPECT_GT(LengthM(p, run->info), 1.0);
  }
  EXPECT_DOUBLE_EQ(RealtimeFactor(Off().info), 2.9 / 1.5);
  RunInfo no_time;
  EXPECT_EQ(RealtimeFactor(no_time), 0.0);
}

TEST_F(RunReport, KeyframesCsvHasOneRowPerKeyframe) {
  for (const SimRun* run : {&Off(), &On()}) {
    const slam::Pipeline& p = *run->pipeline;
    const auto rows = ReadCsv(KeyframesCsv(p));
    ASSERT_EQ(rows.size(), 1 + p.keyframes().size());
    EXPECT_EQ(rows[0].size(), 19u);
    auto col = Columns(rows[0]);
    for (const char* name :
         {"id", "frame_index", "t_s", "segment", "stereo_points", "x", "qw", "odo_x", "odo_qw"})
      ASSERT_EQ(col.count(name), 1u) << name;
    const std::map<std::int64_t, Pose> corrected = p.KeyframePoses();
    for (std::size_t i = 0; i < p.keyframes().size(); ++i) {
      const slam::KeyframeNode& k = p.keyframes()[i];
      const std::vector<std::string>& row = rows[i + 1];
      ASSERT_EQ(row.size(), rows[0].size()) << "row " << i;
      EXPECT_EQ(row[col["id"]], std::to_string(k.id));
      EXPECT_EQ(row[col["frame_index"]], std::to_string(k.frame_index));
      EXPECT_EQ(std::stod(row[col["t_s"]]), k.t_s);  // shortest round-trip form
      EXPECT_EQ(row[col["segment"]], std::to_string(k.segment));
      EXPECT_EQ(row[col["stereo_points"]], std::to_string(k.stereo_points));
      EXPECT_EQ(std::stod(row[col["x"]]), corrected.at(k.id).translation().x());
      EXPECT_EQ(std::stod(row[col["qw"]]), corrected.at(k.id).quaternion().w());
      EXPECT_EQ(std::stod(row[col["odo_x"]]), k.T_w_c_odometry.translation().x());
      EXPECT_EQ(std::stod(row[col["odo_qw"]]), k.T_w_c_odometry.quaternion().w());
    }
  }
}

TEST_F(RunReport, LoopsCsvHasTheDocumentedColumnsAndOneRowPerCandidate) {
  for (const SimRun* run : {&Off(), &On()}) {
    const slam::Pipeline& p = *run->pipeline;
    const auto rows = ReadCsv(LoopsCsv(p, run->info));
    ASSERT_EQ(rows.size(), 1 + p.loops().size());
    auto col = Columns(rows[0]);
    // README "furrow run writes": decision and reason, relative pose, chi2 against the
    // odometry, error versus ground truth, ATE with and without it, verdict.
    for (const char* name :
         {"query_id", "match_id", "injected", "revisit_event", "decision", "reason", "tx", "ty",
          "tz", "qx", "qy", "qz", "qw", "chi2", "translation_error_m", "rotation_error_deg",
          "ate_with_m", "ate_without_m", "verdict"})
      ASSERT_EQ(col.count(name), 1u) << name;
    const slam::RunEvaluation& ev = *run->info.evaluation;
    for (std::size_t i = 0; i < p.loops().size(); ++i) {
      const slam::LoopCandidate& c = p.loops()[i];
      const std::vector<std::string>& row = rows[i + 1];
      ASSERT_EQ(row.size(), rows[0].size()) << "row " << i;
      EXPECT_EQ(row[col["query_id"]], std::to_string(c.result.query_id));
      EXPECT_EQ(row[col["match_id"]], std::to_string(c.result.match_id));
      EXPECT_EQ(row[col["decision"]], slam::ToString(c.decision));
      EXPECT_EQ(row[col["injected"]], c.injected ? "1" : "0");
      EXPECT_EQ(row[col["revisit_event"]],
                c.revisit_event >= 0 ? std::to_string(c.revisit_event) : "");
      EXPECT_EQ(row[col["reason"]], c.reason);
      EXPECT_EQ(row[col["tx"]].empty(), !c.result.has_pose);
      if (c.result.has_pose) {
        EXPECT_EQ(std::stod(row[col["tx"]]), c.result.T_m_q.translation().x());
      }
      const slam::LedgerEntry* e = nullptr;
      for (const slam::LedgerEntry& l : ev.ledger)
        if (l.loop == i) e = &l;
      EXPECT_EQ(row[col["verdict"]], e ? e->verdict : "") << "row " << i;
      if (e) {
        EXPECT_EQ(std::stod(row[col["ate_with_m"]]), e->ate_with);
      }
    }
  }
}

TEST_F(RunReport, MetricsJsonHasTheKeysCheckMetricsRequires) {
  for (const SimRun* run : {&Off(), &On()}) {
    for (const RunInfo& info : {run->info, WithoutTruth(*run)}) {
      const slam::Pipeline& p = *run->pipeline;
      const std::optional<Json> j = ParseJson(MetricsJson(p, info));  // numbers finite or null
      ASSERT_TRUE(j);
      for (const char* key :
           {"frames", "keyframes", "length_m", "loops_accepted", "loops_rejected", "odometry",
            "loops", "ledger", "timing_ms", "realtime_factor", "peak_memory_mb"})
        ASSERT_TRUE(j->Has(key)) << key;
      for (const char* stage : {"frame", "frontend", "tracking"}) {
        const Json& timing = j->Find("timing_ms").Find(stage);
        EXPECT_TRUE(timing.Find("median").IsNumber()) << stage;
        EXPECT_TRUE(timing.Find("p95").IsNumber()) << stage;
      }
      EXPECT_EQ(j->Find("input").string, kInput);
      EXPECT_EQ(j->Find("frames").number, static_cast<double>(p.frames().size()));
      EXPECT_EQ(j->Find("frames_tracked").number, static_cast<double>(TrackedFrames(p)));
      EXPECT_EQ(j->Find("frames_unreadable").number, static_cast<double>(info.unreadable));
      EXPECT_EQ(j->Find("keyframes").number, static_cast<double>(p.keyframes().size()));
      EXPECT_EQ(j->Find("length_m").number, LengthM(p, info));
      EXPECT_EQ(j->Find("loops_enabled").type, Json::Type::kBool);
      EXPECT_EQ(j->Find("loops_enabled").boolean, p.settings().pipeline.loops);
      EXPECT_EQ(j->Find("loop_candidates").number, static_cast<double>(p.loops().size()));
      EXPECT_EQ(j->Find("loops_accepted").number, AcceptedLoops(p));
      EXPECT_EQ(j->Find("loops_injected").number, InjectedLoops(p, false));
      EXPECT_EQ(j->Find("loop_drift").Find("odometry_information_scale").number,
                p.odometry_information_scale());
      EXPECT_EQ(j->Find("loop_drift").Find("observed_pct").number,
                p.loop_acceptance().drift().observed_pct);
      EXPECT_EQ(j->Find("loops_injected_accepted").number, InjectedLoops(p, true));
      EXPECT_EQ(j->Find("realtime_factor").number, RealtimeFactor(info));
      EXPECT_EQ(j->Find("peak_memory_mb").number, 123.0);
      const Json& calibration = j->Find("calibration");
      const frontend::RectificationHealth& rect = p.rectification();
      EXPECT_EQ(calibration.Find("keyframes_measured").number, rect.keyframes);
      EXPECT_EQ(calibration.Find("dy_px").number, rect.estimate.dy_px);
      EXPECT_EQ(calibration.Find("roll_deg").number, rect.estimate.roll_rad * 57.29577951308232);
      EXPECT_EQ(calibration.Find("corrected").boolean, rect.correcting);
      EXPECT_GT(rect.keyframes, 0);
      ASSERT_EQ(j->Find("warnings").array.size(), 1u);
      EXPECT_EQ(j->Find("warnings").array[0].string, info.warnings[0]);
      const Json* ledger = &j->Find("ledger");
      ASSERT_EQ(ledger->type, Json::Type::kArray);
      std::size_t with_pose = 0;
      for (const slam::LoopCandidate& c : p.loops())
        with_pose += c.decision != slam::LoopDecision::kRejectedGeometry;
      ASSERT_EQ(ledger->array.size(), with_pose);
      for (const Json& entry : ledger->array) {
        for (const char* key : {"query", "match", "verdict", "ate_with", "ate_without", "decision",
                                "reason", "injected"})
          EXPECT_TRUE(entry.Has(key)) << key;
        EXPECT_EQ(entry.Find("verdict").string == "unknown", !info.evaluation);
      }
    }
  }
}

TEST_F(RunReport, MetricsJsonAteIsTheEvaluations) {
  for (const SimRun* run : {&Off(), &On()}) {
    const slam::RunEvaluation& ev = *run->info.evaluation;
    const std::optional<Json> j = ParseJson(MetricsJson(*run->pipeline, run->info));
    ASSERT_TRUE(j);
    for (const auto& [key, result] :
         {std::pair<const char*, const eval::EvalResult*>{"odometry", &ev.odometry},
          {"loops", &ev.loops}}) {
      const Json& ate = j->Find(key).Find("ate");
      ASSERT_TRUE(ate.Find("rmse").IsNumber()) << key;
      EXPECT_EQ(ate.Find("rmse").number, result->ate.rmse) << key;
      EXPECT_EQ(ate.Find("median").number, result->ate.median) << key;
      EXPECT_EQ(ate.Find("max").number, result->ate.max) << key;
      EXPECT_EQ(j->Find(key).Find("matched").number, static_cast<double>(result->matched));
      EXPECT_LT(result->ate.rmse, 0.5) << key;
    }
    EXPECT_EQ(j->Find("loop_detection").Find("detections").number, ev.detected.detections);
    EXPECT_EQ(j->Find("loop_accepted").Find("correct").number, ev.accepted.correct);
    const std::optional<Json> none = ParseJson(MetricsJson(*run->pipeline, WithoutTruth(*run)));
    ASSERT_TRUE(none);
    for (const char* key : {"odometry", "loops", "loop_detection", "loop_accepted"})
      EXPECT_EQ(none->Find(key).type, Json::Type::kNull) << key;
  }
  EXPECT_EQ(Off().info.evaluation->odometry.ate.rmse, Off().info.evaluation->loops.ate.rmse);
}

}  // namespace
}  // namespace furrow::report
