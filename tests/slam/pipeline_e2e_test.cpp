// End-to-end tests of the pipeline on simulated runs at half scale, fed frame by frame through
// the streaming API straight from the renderer (no files). On the realistic camera: the field's
// odometry drifts little and loops cut the ATE to at most 0.3 of the odometry's with no wrong or
// harmful loop; the orchard (no revisit in 60 s) accepts no false loop. On the ideal
// camera: loops off gives the odometry exactly, two runs are identical, a 2-second black gap
// splits the run into segments that a loop joins again, the odometry edges' information is
// consistent. Figures are printed as "[ pipeline ]" lines.
#include <gtest/gtest.h>

#include <cstdio>

#include "furrow/frontend/keyframe.hpp"
#include "furrow/sim/simulator.hpp"
#include "furrow/slam/ledger.hpp"
#include "furrow/slam/pipeline.hpp"
#include "furrow/vocab/io.hpp"
#include "support/trajectories.hpp"

namespace furrow::slam {
namespace {

const vocab::Vocabulary& Vocabulary() {
  static const vocab::Vocabulary v = vocab::ReadVocabulary(FURROW_DEFAULT_VOCAB);
  return v;
}

/// A half-scale run of `scenario`, rendered on one core (ctest -j runs the tests side by side).
sim::SimConfig Scene(sim::Scenario scenario, double duration_s, sim::SensorPreset camera) {
  sim::SimConfig c;
  c.scenario = scenario;
  c.sensor = sim::PresetModel(camera);
  c.scale = 0.5;
  c.duration_s = duration_s;
  c.threads = 1;
  return c;
}

sim::SimConfig Field(double duration_s) {
  return Scene(sim::Scenario::kField, duration_s, sim::SensorPreset::kIdeal);
}

std::vector<std::optional<Pose>> GroundTruthFrames(const sim::Simulator& s) {
  std::vector<std::optional<Pose>> out;
  for (const StampedPose& p : s.GroundTruth())
    out.push_back(p.pose);
  return out;
}

/// Feeds every frame to every pipeline (rendered once), then finishes them.
void FeedAll(const sim::Simulator& simulator, const std::vector<Pipeline*>& pipelines) {
  for (std::size_t i = 0; i < simulator.size(); ++i) {
    const sim::SimFrame f = simulator.Render(i);
    for (Pipeline* p : pipelines)
      p->Feed(f.stereo);
  }
  for (Pipeline* p : pipelines)
    p->Finish();
}

/// Mean NEES of the odometry edges of the pipeline's graph against the ground truth (6 expected).
double OdometryEdgeNees(const Pipeline& p, const Trajectory& truth) {
  double sum = 0.0;
  int n = 0;
  for (const PoseGraphEdge& e : p.optimizer().graph().edges) {
    if (e.kind != EdgeKind::kOdometry) continue;
    const Pose T_gt =
        truth[p.keyframes()[static_cast<std::size_t>(e.a)].frame_index].pose.Inverse() *
        truth[p.keyframes()[static_cast<std::size_t>(e.b)].frame_index].pose;
    const Vector6d delta = frontend::TangentError(e.T_a_b, T_gt);
    sum += delta.dot(e.information * delta);
    ++n;
  }
  return n > 0 ? sum / n : 0.0;
}

int Accepted(const Pipeline& p) {
  int n = 0;
  for (const LoopCandidate& c : p.loops())
    n += c.decision == LoopDecision::kAccepted;
  return n;
}

/// What a whole run must show.
struct Expected {
  double max_t_err_pct = 1.0;  ///< odometry KITTI drift
  double max_r_err_deg_per_100m = 0.5;
  bool loops_cut_the_error = true;  ///< the route revisits: loops cut the ATE to <= 0.3x
};

/// One pipeline with loops over the whole simulated run: every frame tracked, the odometry's
/// drift within limits, no wrong or harmful loop accepted, and either loops that cut the ATE to
/// at most 0.3 of the odometry's or (a route without revisits) a loop-corrected trajectory no
/// worse than the odometry.
void ExpectRun(const sim::SimConfig& config, const char* name, const Expected& expected) {
  const sim::Simulator simulator(config);
  Pipeline loops(simulator.Camera(), &Vocabulary(), PipelineSettings{});
  FeedAll(simulator, {&loops});

  EXPECT_EQ(loops.OdometryTrajectory().size(), simulator.size()) << name;
  const double nees = OdometryEdgeNees(loops, simulator.GroundTruth());
  const RunEvaluation e = EvaluateRun(loops, simulator.GroundTruth(), GroundTruthFrames(simulator),
                                      eval::EvalConfig{}, eval::LoopMetricsConfig{});
  EXPECT_TRUE(e.odometry.valid && e.loops.valid) << name;
  if (!e.odometry.valid || !e.loops.valid || !e.odometry.kitti) return;
  int harmful = 0, helpful = 0, wrong = 0;
  for (const LedgerEntry& l : e.ledger) {
    if (!l.accepted) continue;
    harmful += l.verdict == "harmful";
    helpful += l.verdict == "helpful";
    wrong += l.check.evaluated && !l.check.correct;
  }
  std::printf(
      "[ pipeline ] %s: %zu keyframes, %zu candidates, %d accepted (%d wrong, %d helpful, %d "
      "harmful); ATE odometry %.4f m -> loops %.4f m (ratio %.3f); odometry KITTI t_err %.3f %%, "
      "r_err %.3f deg/100 m, edges mean NEES %.2f (6 expected); rectification %s\n",
      name, loops.keyframes().size(), loops.loops().size(), Accepted(loops), wrong, helpful,
      harmful, e.odometry.ate.rmse, e.loops.ate.rmse, e.loops.ate.rmse / e.odometry.ate.rmse,
      e.odometry.kitti->t_err_pct, e.odometry.kitti->r_err_deg_per_100m, nees,
      loops.rectification().Describe().c_str());
  EXPECT_GT(e.odometry.kitti->segments, 0u) << name;
  EXPECT_LT(e.odometry.kitti->t_err_pct, expected.max_t_err_pct) << name;
  EXPECT_LT(e.odometry.kitti->r_err_deg_per_100m, expected.max_r_err_deg_per_100m) << name;
  EXPECT_EQ(harmful, 0) << name;
  EXPECT_EQ(wrong, 0) << name;
  EXPECT_EQ(e.detected.wrong, 0) << name;
  if (expected.loops_cut_the_error) {
    EXPECT_GE(Accepted(loops), 3) << name;
    EXPECT_LE(e.loops.ate.rmse, 0.3 * e.odometry.ate.rmse) << name;
  } else {
    EXPECT_LE(e.loops.ate.rmse, 1.02 * e.odometry.ate.rmse) << name;
  }
}

// The realistic camera (sim/sensor_model.hpp: noise, exposure drift, gain mismatch, vignetting,
// motion blur, and a rectification residual that the frontend estimates and corrects online).
// The residual, corrected, still costs rotation drift (issue 17: 1.28 deg/100 m on this field
// against 0.17 with the ideal camera), hence the rotation limit of 2. The odometry's edge
// information is not consistent on it either (mean NEES 0.44 here, 24 in the orchard: printed,
// not checked; the ideal camera's is checked below).
TEST(PipelineSim, RealisticFieldOdometryDriftsLittleAndLoopsCutTheError) {
  ExpectRun(Scene(sim::Scenario::kField, 60.0, sim::SensorPreset::kRealistic),
            "field 60 s, realistic camera", {1.0, 2.0, true});
}

// The orchard's first 60 s (156 m) revisit no place (no two ground-truth poses 20 s apart lie
// within 2 m): its rows of alike trees can only give false loops, and none may be accepted.
TEST(PipelineSim, RealisticOrchardOdometryDriftsLittleAndNoFalseLoopIsAccepted) {
  ExpectRun(Scene(sim::Scenario::kOrchard, 60.0, sim::SensorPreset::kRealistic),
            "orchard 60 s, realistic camera", {1.0, 2.0, false});
}

TEST(PipelineSim, BlackGapSplitsSegmentsALoopJoinsThemRunsAreDeterministicLoopsOffIsTheOdometry) {
  sim::SimConfig c = Field(50.0);
  c.blackout_start_s = 15.0;
  c.blackout_duration_s = 2.0;
  const sim::Simulator simulator(c);
  PipelineSettings without;
  without.pipeline.loops = false;
  Pipeline a(simulator.Camera(), &Vocabulary(), PipelineSettings{});
  Pipeline b(simulator.Camera(), &Vocabulary(), PipelineSettings{});
  Pipeline odometry(simulator.Camera(), nullptr, without);
  FeedAll(simulator, {&a, &b, &odometry});

  // Loops off: the loop-corrected trajectory is the odometry, bit for bit, and the frontend is
  // not affected by the loop module.
  furrow::testing::ExpectIdenticalTrajectories(odometry.Trajectory(), odometry.OdometryTrajectory(),
                                               "no-loops trajectory");
  furrow::testing::ExpectIdenticalTrajectories(odometry.OdometryTrajectory(),
                                               a.OdometryTrajectory(), "odometry");

  // Deterministic: the same frames give the same everything.
  furrow::testing::ExpectIdenticalTrajectories(a.Trajectory(), b.Trajectory(),
                                               "loop-corrected trajectory");
  ASSERT_EQ(a.loops().size(), b.loops().size());
  for (std::size_t i = 0; i < a.loops().size(); ++i) {
    EXPECT_EQ(a.loops()[i].decision, b.loops()[i].decision) << i;
    EXPECT_EQ(a.loops()[i].result.T_m_q.translation(), b.loops()[i].result.T_m_q.translation());
  }

  // The gap: frames without a pose, then a new segment; a loop across the two segments.
  std::size_t lost = 0;
  for (const FrameRecord& f : a.frames())
    lost += f.T_w_c_odometry ? 0 : 1;
  int segments = 0, joining = 0;
  for (const KeyframeNode& k : a.keyframes())
    segments = std::max(segments, k.segment + 1);
  for (const LoopCandidate& l : a.loops()) {
    if (l.decision != LoopDecision::kAccepted) continue;
    joining += a.keyframes()[l.result.query_id].segment != a.keyframes()[l.result.match_id].segment;
  }
  // The odometry edges' information is consistent with their errors (ideal camera).
  const double nees = OdometryEdgeNees(a, simulator.GroundTruth());
  std::printf("[ pipeline ] field 50 s, ideal camera: odometry edges mean NEES %.3f (6 expected)\n",
              nees);
  EXPECT_GT(nees, 2.0);
  EXPECT_LT(nees, 15.0);

  const RunEvaluation e = EvaluateRun(a, simulator.GroundTruth(), GroundTruthFrames(simulator),
                                      eval::EvalConfig{}, eval::LoopMetricsConfig{});
  std::printf(
      "[ pipeline ] field 50 s with a black gap at 15-17 s: %zu frames without a pose, %d "
      "segments, %d accepted loops (%d across segments); ATE odometry %.4f m -> loops %.4f m\n",
      lost, segments, Accepted(a), joining, e.odometry.ate.rmse, e.loops.ate.rmse);
  EXPECT_GE(lost, 18u);  // 20 black frames (the first one after may still be lost)
  EXPECT_LE(lost, 24u);
  EXPECT_EQ(segments, 2);
  EXPECT_GE(joining, 1);
  ASSERT_TRUE(e.loops.valid);
  EXPECT_LT(e.loops.ate.rmse, e.odometry.ate.rmse);
}

}  // namespace
}  // namespace furrow::slam
