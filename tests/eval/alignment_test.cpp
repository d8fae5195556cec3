// Alignment recovers known transforms: a random SE(3) (Umeyama), a similarity with scale, a yaw
// about the up axis plus translation (posyaw), and the first-pose mapping (origin); in both
// directions, over several seeds.
#include "furrow/eval/alignment.hpp"

#include <gtest/gtest.h>

#include "test_trajectories.hpp"

namespace furrow::eval {
namespace {

using testing::RandomPose;
using testing::SyntheticLoop;
using testing::Transformed;

std::vector<Eigen::Vector3d> Positions(const Trajectory& trajectory) {
  std::vector<Eigen::Vector3d> p;
  for (const StampedPose& s : trajectory)
    p.push_back(s.pose.translation());
  return p;
}

void ExpectPoseNear(const Pose& a, const Pose& b, double tol) {
  EXPECT_LT((a.translation() - b.translation()).norm(), tol);
  EXPECT_LT((a.Inverse() * b).AngleRad(), tol);
}

TEST(Umeyama, RecoversRandomRigidTransformBothWays) {
  std::mt19937 rng(7);
  const Trajectory est = SyntheticLoop(500);
  for (int trial = 0; trial < 20; ++trial) {
    const Pose T_ref_est = RandomPose(rng);
    const Trajectory ref = Transformed(T_ref_est, est);
    const auto forward = Umeyama(Positions(est), Positions(ref), false);
    ASSERT_TRUE(forward.has_value());
    EXPECT_EQ(forward->mode, AlignmentMode::kSe3);
    EXPECT_DOUBLE_EQ(forward->scale, 1.0);
    ExpectPoseNear(forward->T_ref_est, T_ref_est, 1e-9);
    const auto backward = Umeyama(Positions(ref), Positions(est), false);
    ASSERT_TRUE(backward.has_value());
    ExpectPoseNear(backward->T_ref_est, T_ref_est.Inverse(), 1e-9);
  }
}

TEST(Umeyama, RecoversScaleWithSim3) {
  std::mt19937 rng(11);
  const Trajectory ref = SyntheticLoop(300);
  for (const double scale : {0.25, 1.0047, 3.0}) {
    const Pose T = RandomPose(rng);
    // est = (T^-1 ref) / scale, so scale * T * est = ref.
    std::vector<Eigen::Vector3d> p_est;
    for (const Eigen::Vector3d& p : Positions(ref))
      p_est.push_back((T.Inverse() * p) / scale);
    const auto sim3 = Umeyama(p_est, Positions(ref), true);
    ASSERT_TRUE(sim3.has_value());
    EXPECT_EQ(sim3->mode, AlignmentMode::kSim3);
    EXPECT_NEAR(sim3->scale, scale, 1e-9 * scale);
    ExpectPoseNear(sim3->T_ref_est, T, 1e-8);
  }
}

TEST(Umeyama, DegenerateInputsAreRejected) {
  EXPECT_FALSE(Umeyama({Eigen::Vector3d::Zero()}, {Eigen::Vector3d::Zero()}, false).has_value());
  const std::vector<Eigen::Vector3d> same(5, Eigen::Vector3d(1, 2, 3));
  EXPECT_FALSE(Umeyama(same, same, true).has_value());
}

TEST(AlignPositionYaw, RecoversYawAndTranslationAboutAnyUpAxis) {
  std::mt19937 rng(3);
  const Trajectory est = SyntheticLoop(400);
  for (const Eigen::Vector3d& up : {Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(0, -1, 0),
                                    Eigen::Vector3d(1, 2, 3).normalized()}) {
    const double yaw = std::uniform_real_distribution<double>(-3.0, 3.0)(rng);
    const Pose T(Eigen::Quaterniond(Eigen::AngleAxisd(yaw, up)), Eigen::Vector3d(5, -7, 2));
    const auto posyaw = AlignPositionYaw(Positions(est), Positions(Transformed(T, est)), up);
    ASSERT_TRUE(posyaw.has_value());
    EXPECT_EQ(posyaw->mode, AlignmentMode::kPosYaw);
    ExpectPoseNear(posyaw->T_ref_est, T, 1e-9);
  }
}

TEST(AlignPositionYaw, RotatesOnlyAboutUpEvenWhenTiltWouldFitBetter) {
  const Trajectory est = SyntheticLoop(200);
  const Pose tilt(Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX())),
                  Eigen::Vector3d::Zero());
  const auto posyaw =
      AlignPositionYaw(Positions(est), Positions(Transformed(tilt, est)), Eigen::Vector3d::UnitZ());
  ASSERT_TRUE(posyaw.has_value());
  const Eigen::Vector3d axis_z = posyaw->T_ref_est.quaternion() * Eigen::Vector3d::UnitZ();
  EXPECT_NEAR(axis_z.z(), 1.0, 1e-12);
}

TEST(Align, OriginMapsFirstPoseOntoFirstPose) {
  std::mt19937 rng(5);
  const Trajectory est = SyntheticLoop(50);
  const Trajectory ref = Transformed(RandomPose(rng), est);
  const auto origin = Align(ref, est, AlignmentMode::kOrigin);
  ASSERT_TRUE(origin.has_value());
  EXPECT_EQ(origin->mode, AlignmentMode::kOrigin);
  ExpectPoseNear(ApplyAlignment(*origin, est.front().pose), ref.front().pose, 1e-12);
  ExpectPoseNear(ApplyAlignment(*origin, est.back().pose), ref.back().pose, 1e-9);
}

TEST(Align, NoneIsIdentityAndModeIsRecorded) {
  const Trajectory t = SyntheticLoop(10);
  for (const AlignmentMode mode : {AlignmentMode::kNone, AlignmentMode::kSe3, AlignmentMode::kSim3,
                                   AlignmentMode::kOrigin, AlignmentMode::kPosYaw}) {
    const auto a = Align(t, t, mode);
    ASSERT_TRUE(a.has_value()) << AlignmentModeName(mode);
    EXPECT_EQ(a->mode, mode);
    ExpectPoseNear(a->T_ref_est, Pose(), 1e-9);
  }
}

TEST(ApplyAlignment, ScalesTranslationThenRotates) {
  Alignment a;
  a.scale = 2.0;
  a.T_ref_est = Pose(Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ())),
                     Eigen::Vector3d(1, 0, 0));
  const Pose p = ApplyAlignment(a, Pose(Eigen::Quaterniond::Identity(), Eigen::Vector3d(1, 0, 0)));
  EXPECT_LT((p.translation() - Eigen::Vector3d(1, 2, 0)).norm(), 1e-12);
  EXPECT_NEAR(p.AngleRad(), M_PI / 2, 1e-12);
}

TEST(AlignmentMode, NamesRoundTrip) {
  for (const char* name : {"none", "se3", "sim3", "origin", "posyaw"}) {
    const auto mode = EnumFromName(kAlignmentModeNames, name);
    ASSERT_TRUE(mode.has_value());
    EXPECT_EQ(AlignmentModeName(*mode), name);
  }
  EXPECT_FALSE(EnumFromName(kAlignmentModeNames, "SE3").has_value());
}

}  // namespace
}  // namespace furrow::eval
