// Error statistics (numpy's conventions), ATE per pose, and evo's RPE pair selection and error.
#include "furrow/eval/metrics.hpp"

#include <gtest/gtest.h>

#include "test_trajectories.hpp"

namespace furrow::eval {
namespace {

using Pairs = std::vector<std::pair<std::size_t, std::size_t>>;

// Poses on the x axis at the given positions.
Trajectory Line(std::initializer_list<double> xs) {
  Trajectory trajectory;
  for (const double x : xs) {
    trajectory.push_back({static_cast<double>(trajectory.size()),
                          Pose(Eigen::Quaterniond::Identity(), Eigen::Vector3d(x, 0, 0))});
  }
  return trajectory;
}

TEST(ComputeStats, MatchesNumpyConventions) {
  const ErrorStats s = ComputeStats({1.0, 2.0, 4.0, 3.0});
  EXPECT_EQ(s.count, 4u);
  EXPECT_DOUBLE_EQ(s.mean, 2.5);
  EXPECT_DOUBLE_EQ(s.median, 2.5);
  EXPECT_DOUBLE_EQ(s.rmse, std::sqrt(30.0 / 4.0));
  EXPECT_DOUBLE_EQ(s.std, std::sqrt(1.25));  // population standard deviation
  EXPECT_DOUBLE_EQ(s.min, 1.0);
  EXPECT_DOUBLE_EQ(s.max, 4.0);
  EXPECT_DOUBLE_EQ(ComputeStats({5.0, 1.0, 3.0}).median, 3.0);
  EXPECT_EQ(ComputeStats({}).count, 0u);
}

TEST(AbsoluteErrors, TranslationAndRotationPerPose) {
  const Trajectory ref = Line({0, 1, 2});
  Trajectory est = Line({0, 1.5, 2});
  est[2].pose = Pose(Eigen::Quaterniond(Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitY())),
                     est[2].pose.translation());
  const std::vector<double> t = TranslationErrors(ref, est);
  EXPECT_DOUBLE_EQ(t[1], 0.5);
  EXPECT_DOUBLE_EQ(t[2], 0.0);
  EXPECT_NEAR(RotationErrorsDeg(ref, est)[2], 0.1 * 180.0 / M_PI, 1e-10);
}

TEST(RpePairs, FramesConsecutiveAndAll) {
  const Trajectory t = Line({0, 1, 2, 3, 4, 5, 6});
  RpeConfig config;
  config.delta = 2;
  EXPECT_EQ(RpePairs(t, config), (Pairs{{0, 2}, {2, 4}, {4, 6}}));
  config.all_pairs = true;
  EXPECT_EQ(RpePairs(t, config), (Pairs{{0, 2}, {1, 3}, {2, 4}, {3, 5}, {4, 6}}));
}

TEST(RpePairs, NoPairWhenDeltaIsBelowOneFrameOrBeyondTheLastPose) {
  const Trajectory t = Line({0, 1, 2, 3});
  RpeConfig config;
  for (const double delta : {0.4, 4.0, 1e18, 1e300}) {
    config.delta = delta;
    EXPECT_TRUE(RpePairs(t, config).empty()) << delta;
    config.all_pairs = true;
    EXPECT_TRUE(RpePairs(t, config).empty()) << delta;
    config.all_pairs = false;
  }
  config.delta = 3.0;
  EXPECT_EQ(RpePairs(t, config), (Pairs{{0, 3}}));
  config.unit = RpeUnit::kMetres;
  config.delta = 1e18;
  EXPECT_TRUE(RpePairs(t, config).empty());
}

TEST(RpePairs, MetresConsecutiveStartsWhereThePathFirstReachesDelta) {
  // evo's filter_pairs_by_path: ids where the path since the previous id reaches delta.
  const Trajectory t = Line({0, 0.6, 1.2, 1.8, 2.4, 3.0, 3.6});
  RpeConfig config;
  config.delta = 1.0;
  config.unit = RpeUnit::kMetres;
  EXPECT_EQ(RpePairs(t, config), (Pairs{{2, 4}, {4, 6}}));
}

TEST(RpePairs, MetresAllPairsTakeClosestPathWithinTolerance) {
  const Trajectory t = Line({0, 0.5, 0.95, 1.5, 3.0});
  RpeConfig config;
  config.delta = 1.0;
  config.unit = RpeUnit::kMetres;
  config.all_pairs = true;  // tolerance 0.1 m
  EXPECT_EQ(RpePairs(t, config), (Pairs{{0, 2}, {1, 3}}));
}

TEST(ComputeRpe, ZeroForARigidlyMovedCopy) {
  std::mt19937 rng(1);
  const Trajectory ref = testing::SyntheticLoop(100);
  const Trajectory est = testing::Transformed(testing::RandomPose(rng), ref);
  const RpeResult rpe = ComputeRpe(ref, est, RpePairs(est, RpeConfig{}));
  EXPECT_EQ(rpe.trans.count, 99u);
  EXPECT_LT(rpe.trans.max, 1e-9);
  EXPECT_LT(rpe.rot_deg.max, 1e-6);
}

TEST(ComputeRpe, MeasuresTheRelativeErrorInTheFirstPoseFrame) {
  // Reference: a quarter turn then 1 m forward. Estimate: same turn, 1.1 m forward.
  const Pose turn(Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ())),
                  Eigen::Vector3d::Zero());
  const Pose step(Eigen::Quaterniond::Identity(), Eigen::Vector3d(1.0, 0, 0));
  const Pose long_step(Eigen::Quaterniond::Identity(), Eigen::Vector3d(1.1, 0, 0));
  const Trajectory ref = {{0, turn}, {1, turn * step}};
  const Trajectory est = {{0, turn}, {1, turn * long_step}};
  const RpeResult rpe = ComputeRpe(ref, est, {{0, 1}});
  EXPECT_NEAR(rpe.trans.rmse, 0.1, 1e-12);
  EXPECT_NEAR(rpe.rot_deg.rmse, 0.0, 1e-9);
}

TEST(PathLength, SumsConsecutiveDistances) {
  const Trajectory t = Line({0, 1, 3, 2});
  EXPECT_DOUBLE_EQ(PathLength(t), 4.0);
  EXPECT_EQ(CumulativeDistances(t), (std::vector<double>{0, 1, 3, 4}));
  EXPECT_DOUBLE_EQ(PathLength({}), 0.0);
}

}  // namespace
}  // namespace furrow::eval
