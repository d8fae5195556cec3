// The metrics of `furrow loops` on hand-made keyframes and detections with known errors: the
// correctness rule in both directions (radius, translation error), the paper's distance error,
// precision, recall over revisiting keyframes, revisit stretches and the statistics.
#include "furrow/eval/loop_metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace furrow::eval {
namespace {

/// A camera (z forward, y down) at (x, y) looking horizontally along yaw (0: +x, world z up).
Pose At(double x, double y, double yaw_deg = 0.0) {
  Eigen::Matrix3d mount;
  mount.col(0) = Eigen::Vector3d(0, -1, 0);
  mount.col(1) = Eigen::Vector3d(0, 0, -1);
  mount.col(2) = Eigen::Vector3d(1, 0, 0);
  const Eigen::Matrix3d yaw =
      Eigen::AngleAxisd(yaw_deg * M_PI / 180.0, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return Pose(yaw * mount, Eigen::Vector3d(x, y, 0.0));
}

/// An out-and-back path along x: keyframes 0..10 at x = 0..10 m (t = 0..10 s), then back,
/// keyframes 11..21 at x = 10..0 (t = 40..50 s). Keyframes 11..21 revisit 0..10.
std::vector<MetricsKeyframe> OutAndBack() {
  std::vector<MetricsKeyframe> kfs;
  for (int i = 0; i <= 10; ++i)
    kfs.push_back({i, static_cast<double>(i), At(i, 0.0)});
  for (int i = 0; i <= 10; ++i)
    kfs.push_back({11 + i, 40.0 + i, At(10.0 - i, 0.0, 180.0)});
  return kfs;
}

/// The ground-truth T_m_q of two keyframes, perturbed by `dt` (match frame) and `yaw_deg`.
LoopDetection Detect(const std::vector<MetricsKeyframe>& kfs, int q, int m,
                     const Eigen::Vector3d& dt = Eigen::Vector3d::Zero(), double yaw_deg = 0.0) {
  const Pose T_m_q = kfs[m].T_w_c->Inverse() * *kfs[q].T_w_c;
  const Pose err(
      Eigen::Quaterniond(Eigen::AngleAxisd(yaw_deg * M_PI / 180.0, Eigen::Vector3d::UnitX())),
      Eigen::Vector3d::Zero());
  return {q, m, true, Pose(T_m_q.quaternion() * err.quaternion(), T_m_q.translation() + dt)};
}

TEST(CheckDetection, ExactPoseIsCorrectWithZeroErrors) {
  const DetectionCheck c =
      CheckDetection(At(1, 0), At(0, 0), true, Pose(At(0, 0).Inverse() * At(1, 0)), {});
  EXPECT_TRUE(c.evaluated);
  EXPECT_TRUE(c.correct);
  EXPECT_NEAR(c.gt_distance_m, 1.0, 1e-12);
  EXPECT_NEAR(c.translation_error_m, 0.0, 1e-12);
  EXPECT_NEAR(c.distance_error_m, 0.0, 1e-12);
  EXPECT_NEAR(c.rotation_error_deg, 0.0, 1e-9);
}

TEST(CheckDetection, DistanceErrorIsTheDifferenceOfNormsTranslationErrorTheFullVector) {
  // Truth t = (1, 0, 0); estimate (0, 1.2, 0): |1.2 - 1| = 0.2, ||(-1, 1.2, 0)|| = 1.562.
  const Pose est(Eigen::Quaterniond::Identity(), Eigen::Vector3d(0.0, 1.2, 0.0));
  const DetectionCheck c = CheckDetection(At(1, 0), At(0, 0), true, est, {});
  EXPECT_NEAR(c.distance_error_m, 0.2, 1e-12);
  EXPECT_NEAR(c.translation_error_m, std::hypot(1.0, 1.2), 1e-12);
  EXPECT_FALSE(c.correct);  // translation error above 1 m
}

TEST(CheckDetection, PositionsOnlyGroundTruthJudgesTheDistanceError) {
  // The same estimate: with GNSS-like ground truth only its distance (0.2 m off) can be checked.
  const Pose est(Eigen::Quaterniond::Identity(), Eigen::Vector3d(0.0, 1.2, 0.0));
  LoopMetricsConfig config;
  config.position_only = true;
  const DetectionCheck c = CheckDetection(At(1, 0), At(0, 0), true, est, config);
  EXPECT_NEAR(c.distance_error_m, 0.2, 1e-12);
  EXPECT_TRUE(std::isnan(c.translation_error_m));
  EXPECT_TRUE(std::isnan(c.rotation_error_deg));
  EXPECT_TRUE(c.correct);
  const Pose far(Eigen::Quaterniond::Identity(), Eigen::Vector3d(0.0, 2.5, 0.0));
  EXPECT_FALSE(CheckDetection(At(1, 0), At(0, 0), true, far, config).correct);  // 1.5 m off
}

TEST(CheckDetection, FarCamerasAreWrongEvenWithAnExactPose) {
  const Pose q = At(3, 0), m = At(0, 0);
  const DetectionCheck c = CheckDetection(q, m, true, m.Inverse() * q, {});
  EXPECT_NEAR(c.gt_distance_m, 3.0, 1e-12);
  EXPECT_FALSE(c.correct);
  LoopMetricsConfig wide;
  wide.gt_radius_m = 4.0;
  EXPECT_TRUE(CheckDetection(q, m, true, m.Inverse() * q, wide).correct);
}

TEST(CheckDetection, WithoutAPoseOnlyTheRadiusCounts) {
  const DetectionCheck near = CheckDetection(At(1, 0), At(0, 0), false, Pose(), {});
  EXPECT_TRUE(near.correct);
  EXPECT_EQ(near.translation_error_m, 0.0);
  EXPECT_FALSE(CheckDetection(At(5, 0), At(0, 0), false, Pose(), {}).correct);
}

TEST(CheckDetection, RotationErrorInDegrees) {
  const Pose q = At(0.5, 0), m = At(0, 0);
  const Pose tilted = m.Inverse() * q * Pose(ExpSO3(Eigen::Vector3d(0, 0.1, 0)), {0, 0, 0});
  EXPECT_NEAR(CheckDetection(q, m, true, tilted, {}).rotation_error_deg, 0.1 * 180.0 / M_PI, 1e-9);
}

TEST(EvaluateLoops, PrecisionRecallAndErrorsOnAnOutAndBackPath) {
  const std::vector<MetricsKeyframe> kfs = OutAndBack();
  // Keyframe 11 is at x = 10 (keyframe 10), 12 at x = 9 (keyframe 9), ...
  std::vector<LoopDetection> d;
  d.push_back(Detect(kfs, 12, 9, {0.03, 0.0, 0.04}));     // correct, 5 cm off
  d.push_back(Detect(kfs, 13, 8, {0.0, 0.1, 0.0}, 2.0));  // correct, 10 cm, 2 deg
  d.push_back(Detect(kfs, 14, 2));                        // exact pose, cameras 5 m apart: wrong
  d.push_back(Detect(kfs, 15, 5, {2.0, 0.0, 0.0}));       // right place, 2 m off: wrong
  const LoopMetrics m = EvaluateLoops(kfs, d);
  EXPECT_EQ(m.keyframes, 22);
  EXPECT_EQ(m.detections, 4);
  EXPECT_EQ(m.evaluated, 4);
  EXPECT_EQ(m.correct, 2);
  EXPECT_EQ(m.wrong, 2);
  ASSERT_TRUE(m.precision);
  EXPECT_DOUBLE_EQ(*m.precision, 0.5);
  EXPECT_EQ(m.revisit_keyframes, 11);  // 11..21, each 30 s or more after its twin
  EXPECT_EQ(m.recalled_keyframes, 2);
  ASSERT_TRUE(m.recall);
  EXPECT_DOUBLE_EQ(*m.recall, 2.0 / 11.0);
  ASSERT_TRUE(m.checks[0].correct && m.checks[1].correct);
  EXPECT_FALSE(m.checks[2].correct || m.checks[3].correct);
  EXPECT_NEAR(m.checks[0].translation_error_m, 0.05, 1e-12);
  EXPECT_NEAR(m.checks[1].rotation_error_deg, 2.0, 1e-9);
  EXPECT_EQ(m.translation_error_m.count, 4u);
  EXPECT_NEAR(m.translation_error_m.max, 2.0, 1e-12);
  EXPECT_NEAR(m.translation_error_m.median, 0.075, 1e-12);  // of 0, 0.05, 0.1, 2
  EXPECT_NEAR(m.gt_distance_m.max, 5.0, 1e-12);
  ASSERT_EQ(m.events.size(), 1u);
  EXPECT_EQ(m.events[0].first_id, 11);
  EXPECT_EQ(m.events[0].last_id, 21);
  EXPECT_EQ(m.events[0].keyframes, 11);
  EXPECT_EQ(m.events[0].correct, 2);
  EXPECT_FALSE(m.events[0].same_direction);  // driven back the other way
}

TEST(EvaluateLoops, DetectionsWithoutGroundTruthAreNotEvaluated) {
  std::vector<MetricsKeyframe> kfs = OutAndBack();
  kfs[9].T_w_c.reset();
  const std::vector<LoopDetection> d = {Detect(OutAndBack(), 12, 9), {99, 0, false, Pose()}};
  const LoopMetrics m = EvaluateLoops(kfs, d);
  EXPECT_EQ(m.detections, 2);
  EXPECT_EQ(m.evaluated, 0);
  EXPECT_FALSE(m.precision.has_value());
  EXPECT_FALSE(m.checks[0].evaluated);
  EXPECT_EQ(m.correct + m.wrong, 0);
}

TEST(EvaluateLoops, RevisitsNeedTheMinimumGapAndSplitIntoStretches) {
  // Two passes over x = 0..4 (t = 0..4 and 30..34), a gap, a third at t = 60..64.
  std::vector<MetricsKeyframe> kfs;
  for (int pass = 0; pass < 3; ++pass)
    for (int i = 0; i < 5; ++i)
      kfs.push_back({pass * 5 + i, 30.0 * pass + i, At(i, 0.0)});
  LoopMetricsConfig config;
  config.min_gap_s = 40.0;  // the second pass is too recent for the first
  const LoopMetrics m = EvaluateLoops(kfs, {}, config);
  EXPECT_EQ(m.revisit_keyframes, 5);
  ASSERT_EQ(m.events.size(), 1u);
  EXPECT_DOUBLE_EQ(m.events[0].t_first, 60.0);
  EXPECT_TRUE(m.events[0].same_direction);
  const LoopMetrics all = EvaluateLoops(kfs, {});
  EXPECT_EQ(all.revisit_keyframes, 10);
  EXPECT_EQ(all.events.size(), 2u);
  ASSERT_TRUE(all.recall);
  EXPECT_EQ(*all.recall, 0.0);
  EXPECT_FALSE(all.precision.has_value());
}

TEST(EvaluateLoops, AStretchEndsWhereTheRevisitedPassChanges) {
  // Pass A over x = 0..4 (t = 0..4), pass B over x = 10..14 (t = 10..14); pass C drives both
  // without a pause (t = 40..49): two stretches, one per older pass.
  std::vector<MetricsKeyframe> kfs;
  for (int i = 0; i < 5; ++i)
    kfs.push_back({i, static_cast<double>(i), At(i, 0.0)});
  for (int i = 0; i < 5; ++i)
    kfs.push_back({5 + i, 10.0 + i, At(10 + i, 0.0)});
  for (int i = 0; i < 10; ++i)
    kfs.push_back({10 + i, 40.0 + i, At(i < 5 ? i : 5 + i, 0.0)});
  std::vector<LoopDetection> d = {Detect(kfs, 12, 2), Detect(kfs, 17, 7), Detect(kfs, 18, 8)};
  const LoopMetrics m = EvaluateLoops(kfs, d);
  ASSERT_EQ(m.events.size(), 2u);
  EXPECT_EQ(m.events[0].first_id, 10);
  EXPECT_EQ(m.events[0].last_id, 14);
  EXPECT_DOUBLE_EQ(m.events[0].ref_t_first, 0.0);
  EXPECT_DOUBLE_EQ(m.events[0].ref_t_last, 4.0);
  EXPECT_EQ(m.events[0].correct, 1);
  EXPECT_EQ(m.events[1].first_id, 15);
  EXPECT_DOUBLE_EQ(m.events[1].ref_t_first, 10.0);
  EXPECT_EQ(m.events[1].correct, 2);
}

}  // namespace
}  // namespace furrow::eval
