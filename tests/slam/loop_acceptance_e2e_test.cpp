// End-to-end test of loop acceptance (loop_consistency.hpp) on 60 s of the simulated field at
// half scale, seed 4, the log of issue 17, with the right image degraded like a rig after a
// season (0.6 px vertical rectification residual and 0.05 deg roll about the principal point,
// cv::warpAffine), fed frame by frame from the renderer (rendered once for two pipelines):
//  (a) the odometry drifts over 1 %, yet at least 95 % of the correct loops are accepted and the
//      ATE with loops is at most 0.3 of the odometry's;
//  (b) with half of the verified loops given an aliased twin one crop row (0.75 m) to the side,
//      none of the twins is accepted and the ATE is within 10 % of the run without them: the
//      hard case, since the drifted odometry cannot veto the twins. (tests/report runs the
//      injection on a perfect log; `furrow run --inject-false-loops` on any.)
// The frontend would measure and correct that residual (frontend/rectification.hpp); here its
// correction is off (frontend.rectification.correct false), so that the odometry drifts as an
// uncorrected rig's does. Figures are printed as "[ loops ]" lines.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <opencv2/imgproc.hpp>
#include <string>

#include "furrow/eval/eval.hpp"
#include "furrow/eval/loop_metrics.hpp"
#include "furrow/sim/simulator.hpp"
#include "furrow/slam/pipeline.hpp"
#include "furrow/vocab/io.hpp"

namespace furrow::slam {
namespace {

const vocab::Vocabulary& Vocabulary() {
  static const vocab::Vocabulary v = vocab::ReadVocabulary(FURROW_DEFAULT_VOCAB);
  return v;
}

sim::SimConfig IssueLog() {
  sim::SimConfig c;
  c.sensor = sim::PresetModel(sim::SensorPreset::kIdeal);  // the issue's log, as simulated then
  c.seed = 4;
  c.scale = 0.5;
  c.duration_s = 60.0;
  c.threads = 1;  // one core per test: ctest -j runs the tests side by side
  return c;
}

/// The right image of a rig whose rectification has moved: shifted down by dy_px and rolled by
/// roll_deg about the principal point.
cv::Mat Miscalibrated(const cv::Mat& right, const StereoCamera& camera, double dy_px,
                      double roll_deg) {
  cv::Mat M = cv::getRotationMatrix2D(
      cv::Point2f(static_cast<float>(camera.cx), static_cast<float>(camera.cy)), roll_deg, 1.0);
  M.at<double>(1, 2) += dy_px;
  cv::Mat out;
  cv::warpAffine(right, out, M, right.size(), cv::INTER_LINEAR, cv::BORDER_REPLICATE);
  return out;
}

struct Figures {
  int verified = 0;          ///< the detector's loops with a pose (injected ones excluded)
  int correct = 0;           ///< of which within 0.3 m of the truth
  int correct_accepted = 0;  ///< of which accepted
  int injected = 0, injected_accepted = 0;
  double ate_odometry = 0.0, ate_loops = 0.0;
  double t_err_pct = std::nan(""), r_err = std::nan("");
};

Figures Measure(const Pipeline& p, const Trajectory& truth) {
  Figures f;
  eval::LoopMetricsConfig strict;
  strict.max_translation_error_m = 0.3;  // a crop row (0.75 m) off is wrong
  for (const LoopCandidate& c : p.loops()) {
    if (!c.result.has_pose || c.decision == LoopDecision::kRejectedGeometry) continue;
    const bool accepted = c.decision == LoopDecision::kAccepted;
    if (c.injected) {
      ++f.injected;
      f.injected_accepted += accepted;
      continue;
    }
    ++f.verified;
    const auto frame = [&](std::int64_t id) {
      return truth[p.keyframes()[static_cast<std::size_t>(id)].frame_index].pose;
    };
    const eval::DetectionCheck check = eval::CheckDetection(
        frame(c.result.query_id), frame(c.result.match_id), true, c.result.T_m_q, strict);
    if (!check.correct) continue;
    ++f.correct;
    f.correct_accepted += accepted;
  }
  const eval::EvalResult odo = eval::Evaluate(truth, p.OdometryTrajectory());
  const eval::EvalResult loops = eval::Evaluate(truth, p.Trajectory());
  EXPECT_TRUE(odo.valid && loops.valid);
  f.ate_odometry = odo.ate.rmse;
  f.ate_loops = loops.ate.rmse;
  if (odo.kitti) {
    f.t_err_pct = odo.kitti->t_err_pct;
    f.r_err = odo.kitti->r_err_deg_per_100m;
  }
  return f;
}

/// Decisions by kind, with the first reason of each.
void PrintDecisions(const Pipeline& p) {
  std::map<std::string, std::pair<int, std::string>> by;
  for (const LoopCandidate& c : p.loops()) {
    auto& [n, reason] = by[std::string(ToString(c.decision)) + (c.injected ? " (injected)" : "")];
    if (n++ == 0) reason = c.reason;
  }
  for (const auto& [decision, entry] : by)
    std::printf("[ loops ]   %3d %s, e.g. %s\n", entry.first, decision.c_str(),
                entry.second.c_str());
}

void Print(const char* what, const Figures& f) {
  std::printf(
      "[ loops ] %s: odometry t_err %.2f %%, r_err %.2f deg/100 m; %d verified, %d correct, %d "
      "of them accepted; %d injected, %d accepted; ATE odometry %.3f m -> loops %.3f m\n",
      what, f.t_err_pct, f.r_err, f.verified, f.correct, f.correct_accepted, f.injected,
      f.injected_accepted, f.ate_odometry, f.ate_loops);
}

TEST(LoopAcceptance, DriftedOdometryKeepsTheCorrectLoopsAndNoneOfHalfAliased) {
  const sim::Simulator simulator(IssueLog());
  PipelineSettings uncorrected;
  uncorrected.frontend.rectification.correct = false;
  PipelineSettings injected = uncorrected;
  injected.pipeline.inject_false_loops = 0.5;
  Pipeline drifted(simulator.Camera(), &Vocabulary(), uncorrected);
  Pipeline aliased(simulator.Camera(), &Vocabulary(), injected);
  for (std::size_t i = 0; i < simulator.size(); ++i) {
    sim::SimFrame f = simulator.Render(i);
    f.stereo.right = Miscalibrated(f.stereo.right, simulator.Camera(), 0.6, 0.05);
    drifted.Feed(f.stereo);
    aliased.Feed(f.stereo);
  }
  drifted.Finish();
  aliased.Finish();
  const Figures d = Measure(drifted, simulator.GroundTruth());
  const Figures a = Measure(aliased, simulator.GroundTruth());
  Print("right camera 0.6 px / 0.05 deg off", d);
  PrintDecisions(drifted);
  Print("the same, 50 % aliased loops injected", a);
  PrintDecisions(aliased);
  // (a) The odometry has drifted (else this test proves nothing), the correct loops are kept.
  ASSERT_GT(d.t_err_pct, 1.0) << "the odometry did not drift: the test needs it to";
  ASSERT_GE(d.correct, 20);
  EXPECT_GE(d.correct_accepted, 0.95 * d.correct);
  EXPECT_LE(d.ate_loops, 0.3 * d.ate_odometry);
  // (b) On that drifted odometry, no aliased loop is accepted and the error is the run's without.
  EXPECT_EQ(a.injected, a.verified / 2);
  EXPECT_EQ(a.injected_accepted, 0);
  EXPECT_GE(a.correct_accepted, 0.95 * a.correct);
  EXPECT_LE(a.ate_loops, 1.1 * d.ate_loops);
}

}  // namespace
}  // namespace furrow::slam
