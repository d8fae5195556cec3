// Unit tests of the pipeline (furrow/slam/pipeline.hpp, ledger.hpp): odometry
// composition and its covariance, the odometry check of a loop, verdicts, and the streaming API
// on a short simulated log (loops off, and loops on with the shipped vocabulary).
#include <gtest/gtest.h>

#include <random>

#include "furrow/frontend/keyframe.hpp"
#include "furrow/sim/simulator.hpp"
#include "furrow/slam/ledger.hpp"
#include "furrow/slam/pipeline.hpp"
#include "furrow/vocab/io.hpp"

namespace furrow::slam {
namespace {

Pose RandomPose(std::mt19937& rng, double t_scale, double r_scale) {
  std::normal_distribution<double> n(0.0, 1.0);
  Vector6d xi;
  for (int i = 0; i < 3; ++i)
    xi(i) = t_scale * n(rng);
  for (int i = 3; i < 6; ++i)
    xi(i) = r_scale * n(rng);
  return Pose::Exp(xi);
}

/// A straight-ish chain of `n` edges of about 1 m, each with the given per-axis sigmas.
std::vector<std::optional<frontend::OdometryEdge>> Chain(int n, double sigma_t, double sigma_r,
                                                         std::mt19937& rng) {
  std::vector<std::optional<frontend::OdometryEdge>> edges(1);  // keyframe 0 has none
  for (int k = 1; k <= n; ++k) {
    frontend::OdometryEdge e;
    e.prev_id = k - 1;
    e.cur_id = k;
    e.T_prev_cur = Pose::Exp((Vector6d() << 0.1, 0.0, 1.0, 0.0, 0.05, 0.0).finished()) *
                   RandomPose(rng, 0.05, 0.01);
    e.information = Matrix6d::Zero();
    e.information.diagonal().head<3>().setConstant(1.0 / (sigma_t * sigma_t));
    e.information.diagonal().tail<3>().setConstant(1.0 / (sigma_r * sigma_r));
    edges.push_back(e);
  }
  return edges;
}

/// A true pose drawn from the information's distribution around the estimate (keyframe.hpp).
Pose Perturbed(const Pose& T_hat, double sigma_t, double sigma_r, std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  const Eigen::Vector3d dp(sigma_t * n(rng), sigma_t * n(rng), sigma_t * n(rng));
  Vector6d dtheta = Vector6d::Zero();
  for (int i = 3; i < 6; ++i)
    dtheta(i) = sigma_r * n(rng);
  const Pose R = Pose::Exp(dtheta);
  return Pose(T_hat.rotation() * R.rotation(), T_hat.translation() + dp);
}

TEST(ComposeOdometry, PoseIsTheProductOfTheEdges) {
  std::mt19937 rng(3);
  const auto edges = Chain(8, 0.01, 0.001, rng);
  const auto [T, cov] = ComposeOdometry(edges, 2, 7);
  Pose expected;
  for (int k = 3; k <= 7; ++k)
    expected = expected * edges[k]->T_prev_cur;
  EXPECT_LT((T.translation() - expected.translation()).norm(), 1e-12);
  EXPECT_LT((T.Inverse() * expected).AngleRad(), 1e-12);
  const auto [I, zero] = ComposeOdometry(edges, 4, 4);
  EXPECT_LT(I.translation().norm(), 1e-15);
  EXPECT_EQ(zero.norm(), 0.0);
}

TEST(ComposeOdometry, CovarianceMatchesMonteCarlo) {
  std::mt19937 rng(5);
  const double st = 0.02, sr = 0.004;
  const auto edges = Chain(10, st, sr, rng);
  const auto [T_hat, cov] = ComposeOdometry(edges, 0, 10);
  Matrix6d sample = Matrix6d::Zero();
  const int n = 20000;
  for (int s = 0; s < n; ++s) {
    Pose T;
    for (int k = 1; k <= 10; ++k)
      T = T * Perturbed(edges[k]->T_prev_cur, st, sr, rng);
    const Vector6d d = frontend::TangentError(T_hat, T);
    sample += d * d.transpose();
  }
  sample /= n;
  for (int i = 0; i < 6; ++i) {
    EXPECT_NEAR(sample(i, i), cov(i, i), 0.06 * cov(i, i)) << "diagonal " << i;
  }
  EXPECT_NEAR(sample(0, 4), cov(0, 4), 0.1 * std::sqrt(cov(0, 0) * cov(4, 4)));
}

TEST(LoopCheck, ATrueLoopPassesAndAFalseOneOnAShortChainFails) {
  std::mt19937 rng(9);
  const auto edges = Chain(20, 0.01, 0.001, rng);   // ~20 m of odometry
  Matrix6d loop_info = Matrix6d::Identity() * 1e4;  // 1 cm, 0.57 deg
  PipelineConfig config;
  // The true pose, drawn from the odometry's own distribution: a small chi-square.
  Pose T_true;
  for (int k = 1; k <= 20; ++k)
    T_true = T_true * Perturbed(edges[k]->T_prev_cur, 0.01, 0.001, rng);
  const LoopCheck ok = CheckLoopWithOdometry(edges, 0, 20, T_true, loop_info, config);
  EXPECT_LT(ok.chi2, config.odometry_chi2);
  EXPECT_GT(ok.path_m, 15.0);
  EXPECT_LT(ok.path_m, 25.0);
  // An aliased crop row: the match is one row (0.75 m) to the side of where it should be.
  const Pose shifted = Pose(Eigen::Quaterniond::Identity(), Eigen::Vector3d(0.75, 0, 0)) * T_true;
  const LoopCheck bad = CheckLoopWithOdometry(edges, 0, 20, shifted, loop_info, config);
  EXPECT_GT(bad.chi2, config.odometry_chi2);
  EXPECT_NEAR(bad.correction_m, 0.75, 0.15);
  // The drift allowance makes the check lenient in proportion to the path.
  config.drift_allowance_pct = 10.0;
  EXPECT_LT(CheckLoopWithOdometry(edges, 0, 20, shifted, loop_info, config).chi2,
            config.odometry_chi2);
}

TEST(Verdict, ThresholdsAreRelativeAndAbsolute) {
  PipelineConfig c;
  c.verdict_rel = 0.02;
  c.verdict_abs_m = 0.005;
  EXPECT_STREQ(Verdict(0.10, 0.20, c), "helpful");
  EXPECT_STREQ(Verdict(0.30, 0.20, c), "harmful");
  EXPECT_STREQ(Verdict(0.197, 0.20, c), "neutral");  // 3 mm: under 5 mm
  EXPECT_STREQ(Verdict(1.00, 1.015, c), "neutral");  // 1.5 %: under 2 %
  EXPECT_STREQ(Verdict(1.00, 1.03, c), "helpful");
  EXPECT_STREQ(Verdict(std::nan(""), 1.0, c), "unknown");
}

sim::SimConfig ShortLog(double duration_s) {
  sim::SimConfig c;
  c.sensor = sim::PresetModel(sim::SensorPreset::kIdeal);
  c.scale = 0.25;
  c.duration_s = duration_s;
  c.threads = 1;
  return c;
}

TEST(Pipeline, StreamingWithoutLoopsIsTheOdometryExactly) {
  const sim::Simulator simulator(ShortLog(3.0));
  PipelineSettings settings;
  settings.pipeline.loops = false;
  Pipeline pipeline(simulator.Camera(), nullptr, settings);
  std::size_t with_pose = 0;
  for (std::size_t i = 0; i < simulator.size(); ++i) {
    if (i == 7) {
      const FrameRecord& gap = pipeline.FeedGap(i, simulator.GroundTruth()[i].t_s);
      EXPECT_TRUE(gap.gap);
      EXPECT_FALSE(gap.T_w_c_odometry);
      continue;
    }
    const FrameRecord& r = pipeline.Feed(simulator.Render(i).stereo);
    with_pose += r.T_w_c_odometry ? 1 : 0;
    EXPECT_EQ(pipeline.Trajectory().size(), with_pose);  // readable at any time
  }
  pipeline.Finish();
  const Trajectory odo = pipeline.OdometryTrajectory(), traj = pipeline.Trajectory();
  ASSERT_EQ(odo.size(), with_pose);
  EXPECT_GE(with_pose, simulator.size() - 4);
  for (const FrameRecord& f : pipeline.frames())
    if (!f.gap && !f.T_w_c_odometry) std::printf("frame %zu lost: %s\n", f.index, f.reason.c_str());
  ASSERT_EQ(traj.size(), odo.size());
  for (std::size_t i = 0; i < odo.size(); ++i) {
    EXPECT_EQ(traj[i].t_s, odo[i].t_s);
    EXPECT_EQ(traj[i].pose.translation(), odo[i].pose.translation()) << i;
    EXPECT_EQ(traj[i].pose.quaternion().coeffs(), odo[i].pose.quaternion().coeffs()) << i;
  }
  EXPECT_EQ(pipeline.frames().size(), simulator.size());
  EXPECT_GE(pipeline.keyframes().size(), 2u);
  EXPECT_EQ(pipeline.optimisations(), 0);
  EXPECT_TRUE(pipeline.loops().empty());
  EXPECT_TRUE(pipeline.detections().empty());
  EXPECT_GT(pipeline.timer().Stats().size(), 4u);
}

TEST(Pipeline, WithLoopsEveryKeyframeIsQueriedAndNoLoopInAShortStraightLog) {
  const sim::Simulator simulator(ShortLog(3.0));
  const vocab::Vocabulary vocabulary = vocab::ReadVocabulary(FURROW_DEFAULT_VOCAB);
  Pipeline pipeline(simulator.Camera(), &vocabulary, PipelineSettings{});
  for (std::size_t i = 0; i < simulator.size(); ++i)
    pipeline.Feed(simulator.Render(i).stereo);
  pipeline.Finish();
  EXPECT_EQ(pipeline.detections().size(), pipeline.keyframes().size());
  EXPECT_TRUE(pipeline.loops().empty());  // nothing is 20 s older
  EXPECT_EQ(pipeline.optimizer().graph().nodes.size(), pipeline.keyframes().size());
  EXPECT_EQ(pipeline.optimizer().graph().edges.size(), pipeline.keyframes().size() - 1);
}

TEST(EvaluateRun, WithoutLoopsBothTrajectoriesScoreTheSame) {
  const sim::Simulator simulator(ShortLog(3.0));
  PipelineSettings settings;
  settings.pipeline.loops = false;
  Pipeline pipeline(simulator.Camera(), nullptr, settings);
  std::vector<std::optional<Pose>> gt_frames;
  for (std::size_t i = 0; i < simulator.size(); ++i) {
    pipeline.Feed(simulator.Render(i).stereo);
    gt_frames.push_back(simulator.GroundTruth()[i].pose);
  }
  pipeline.Finish();
  const RunEvaluation e =
      EvaluateRun(pipeline, simulator.GroundTruth(), gt_frames, eval::EvalConfig{}, {});
  ASSERT_TRUE(e.odometry.valid);
  ASSERT_TRUE(e.loops.valid);
  EXPECT_EQ(e.odometry.ate.rmse, e.loops.ate.rmse);
  EXPECT_LT(e.odometry.ate.rmse, 0.2);
  EXPECT_TRUE(e.ledger.empty());
  EXPECT_EQ(e.detected.detections, 0);
}

}  // namespace
}  // namespace furrow::slam
