// Evaluate end to end on synthetic trajectories: a copy under a random SE(3) (or Sim(3)) has zero
// error after alignment, association drops what it must, too little overlap is a status with a
// reason, and the JSON carries the keys `furrow eval --json` promises.
#include "furrow/eval/eval.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "furrow/eval/json.hpp"
#include "test_trajectories.hpp"

namespace furrow::eval {
namespace {

using testing::RandomPose;
using testing::SyntheticLoop;
using testing::Transformed;

TEST(Evaluate, RigidCopyHasZeroErrorAfterSe3Alignment) {
  std::mt19937 rng(2024);
  const Trajectory ref = SyntheticLoop(1000);
  for (int trial = 0; trial < 5; ++trial) {
    const EvalResult r = Evaluate(ref, Transformed(RandomPose(rng), ref));
    ASSERT_TRUE(r.valid) << r.reason;
    EXPECT_EQ(r.alignment.mode, AlignmentMode::kSe3);
    EXPECT_EQ(r.matched, 1000u);
    EXPECT_LT(r.ate.max, 1e-9);
    EXPECT_LT(r.ate_rot_deg.max, 1e-6);
    EXPECT_LT(r.rpe.trans.max, 1e-9);
    EXPECT_NEAR(r.est_length_m, r.ref_length_m, 1e-6);
    EXPECT_NEAR(r.duration_s, 99.9, 1e-9);
    ASSERT_EQ(r.errors.size(), 1000u);
  }
}

TEST(Evaluate, PositionsOnlyReferenceSkipsWhatNeedsItsOrientation) {
  std::mt19937 rng(7);
  const Trajectory ref = SyntheticLoop(500);
  Trajectory gnss = ref;  // positions only: the rotations are placeholders
  for (StampedPose& p : gnss)
    p.pose = Pose(Eigen::Quaterniond::Identity(), p.pose.translation());
  Trajectory est = Transformed(RandomPose(rng), ref);
  for (std::size_t i = 0; i < est.size(); ++i)  // a drift the ATE must see
    est[i].pose = Pose(est[i].pose.quaternion(),
                       est[i].pose.translation() + Eigen::Vector3d(0.0, 0.0, 1e-3 * i));
  EvalConfig config;
  config.position_only = true;
  const EvalResult full = Evaluate(ref, est);
  const EvalResult r = Evaluate(gnss, est, config);
  ASSERT_TRUE(r.valid) << r.reason;
  EXPECT_NEAR(r.ate.rmse, full.ate.rmse, 1e-9);  // se3 alignment uses positions only
  EXPECT_GT(r.ate.rmse, 0.01);
  EXPECT_EQ(r.ate_rot_deg.count, 0u);
  EXPECT_TRUE(std::isnan(r.ate_rot_deg.rmse));
  EXPECT_EQ(r.rpe.trans.count, 0u);
  EXPECT_TRUE(std::isnan(r.rpe.trans.rmse));
  EXPECT_FALSE(r.kitti.has_value());
  EXPECT_TRUE(std::isnan(r.errors.front().rot_deg));
  config.alignment = AlignmentMode::kOrigin;
  const EvalResult origin = Evaluate(gnss, est, config);
  EXPECT_FALSE(origin.valid);
  EXPECT_NE(origin.reason.find("positions only"), std::string::npos);
}

TEST(Evaluate, WithoutAlignmentTheRigidOffsetIsTheError) {
  const Trajectory ref = SyntheticLoop(100);
  const Pose shift(Eigen::Quaterniond::Identity(), Eigen::Vector3d(3, 4, 0));
  EvalConfig config;
  config.alignment = AlignmentMode::kNone;
  const EvalResult r = Evaluate(ref, Transformed(shift, ref), config);
  ASSERT_TRUE(r.valid);
  EXPECT_NEAR(r.ate.rmse, 5.0, 1e-12);
  EXPECT_NEAR(r.ate.std, 0.0, 1e-9);
  EXPECT_LT(r.rpe.trans.max, 1e-9);  // relative errors ignore the offset
}

TEST(Evaluate, Sim3RecoversScaleAndZeroError) {
  std::mt19937 rng(9);
  const Trajectory ref = SyntheticLoop(500);
  Trajectory est = Transformed(RandomPose(rng), ref);
  for (StampedPose& p : est)
    p.pose = Pose(p.pose.quaternion(), p.pose.translation() / 1.0047);
  EvalConfig config;
  config.alignment = AlignmentMode::kSim3;
  const EvalResult r = Evaluate(ref, est, config);
  ASSERT_TRUE(r.valid);
  EXPECT_NEAR(r.alignment.scale, 1.0047, 1e-9);
  EXPECT_LT(r.ate.max, 1e-8);
}

TEST(Evaluate, TimeAssociationDropsUnmatchedPoses) {
  const Trajectory ref = SyntheticLoop(200);
  Trajectory est(ref.begin() + 50, ref.end());  // starts 5 s later
  for (StampedPose& p : est)
    p.t_s += 0.005;
  const EvalResult r = Evaluate(ref, est);
  ASSERT_TRUE(r.valid);
  EXPECT_EQ(r.matched, 150u);
  EXPECT_EQ(r.ref_dropped, 50u);
  EXPECT_EQ(r.est_dropped, 0u);
  EXPECT_NEAR(r.ref_matched.front().t_s, 5.0, 1e-12);
}

TEST(Evaluate, TooFewAssociatedPosesIsAStatusWithAReason) {
  const Trajectory ref = SyntheticLoop(20);
  Trajectory est = ref;
  for (StampedPose& p : est)
    p.t_s += 100.0;
  const EvalResult r = Evaluate(ref, est);
  EXPECT_FALSE(r.valid);
  EXPECT_EQ(r.matched, 0u);
  EXPECT_NE(r.reason.find("at least 2"), std::string::npos);
}

TEST(Evaluate, FiguresThatOverflowAreAStatusNotASuccess) {
  const Trajectory ref = SyntheticLoop(20);
  Trajectory est = ref;
  est[3].pose = Pose(est[3].pose.quaternion(), Eigen::Vector3d(1e300, 0, 0));
  EvalConfig config;
  config.alignment = AlignmentMode::kNone;
  const EvalResult r = Evaluate(ref, est, config);
  EXPECT_FALSE(r.valid);
  EXPECT_NE(r.reason.find("not finite"), std::string::npos) << r.reason;
}

TEST(Evaluate, NoRpePairIsCountZero) {
  const Trajectory ref = SyntheticLoop(20);
  EvalConfig config;
  config.rpe.delta = 1e18;
  const EvalResult r = Evaluate(ref, ref, config);
  ASSERT_TRUE(r.valid) << r.reason;
  EXPECT_EQ(r.rpe.trans.count, 0u);
  EXPECT_NE(ToJson(r, "est").find("\"trans_rmse\": null"), std::string::npos);
}

TEST(Evaluate, IndexAssociationIgnoresStamps) {
  const Trajectory ref = SyntheticLoop(30);
  Trajectory est = ref;
  for (StampedPose& p : est)
    p.t_s = 0.0;
  EvalConfig config;
  config.association = AssociationMode::kIndex;
  EXPECT_EQ(Evaluate(ref, est, config).matched, 30u);
}

TEST(ToJson, CarriesThePromisedKeys) {
  const Trajectory ref = SyntheticLoop(3000);
  Trajectory big = ref;
  for (StampedPose& p : big)
    p.pose = Pose(p.pose.quaternion(), 10.0 * p.pose.translation());
  const std::string json = ToJson(Evaluate(big, big), "est \"1\".txt", 2);
  for (const char* key : {"\"alignment\": \"se3\"",
                          "\"matched\": 3000",
                          "\"ate\": {",
                          "\"rmse\"",
                          "\"mean\"",
                          "\"median\"",
                          "\"std\"",
                          "\"min\"",
                          "\"max\"",
                          "\"ate_rot_deg\": {",
                          "\"rpe\": {",
                          "\"delta\": 1",
                          "\"unit\": \"frames\"",
                          "\"trans_rmse\"",
                          "\"rot_rmse_deg\"",
                          "\"kitti\": {",
                          "\"t_err_pct\"",
                          "\"r_err_deg_per_100m\"",
                          "\"segments\"",
                          "\"length_m\"",
                          "\"estimate\": \"est \\\"1\\\".txt\""}) {
    EXPECT_NE(json.find(key), std::string::npos) << key << "\n" << json;
  }
  EXPECT_EQ(json.substr(0, 3), "  {");
  EXPECT_EQ(json.back(), '}');
}

TEST(ToJson, ShortTrajectoryHasNoKittiObject) {
  const Trajectory loop = SyntheticLoop(500);
  const Trajectory ref(loop.begin(), loop.begin() + 100);  // about 60 m
  EXPECT_EQ(ToJson(Evaluate(ref, ref)).find("kitti"), std::string::npos);
}

}  // namespace
}  // namespace furrow::eval
