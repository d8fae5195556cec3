#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include "dataset_fixtures.hpp"
#include "furrow/core/errors.hpp"
#include "furrow/datasets/dataset.hpp"
#include "furrow/datasets/trajectory_io.hpp"

namespace furrow::datasets {
namespace {

using namespace testing;

const cv::Size kLogSize(64, 48);

TEST(FurrowLog, ReadsFramesCameraAndGroundTruth) {
  TempDir dir;
  WriteFurrowLog(dir.path(), 3, TestCamera(kLogSize));
  WriteImage(dir.path() / "left" / IndexName(1), Texture(kLogSize, 5, /*color=*/true));
  const Trajectory gt = TestTrajectory(3, 1.0, 0.1);
  WriteTrajectory(dir / "groundtruth.txt", gt, TrajectoryFormat::kTum);

  const auto dataset = OpenDataset(dir.path());
  EXPECT_EQ(dataset->Kind(), "furrow-log");
  ASSERT_EQ(dataset->Size(), 3u);
  EXPECT_NEAR(dataset->Stamp(2), 1.2, 1e-9);
  EXPECT_EQ(dataset->Camera().baseline_m, 0.1);
  EXPECT_EQ(dataset->Camera().width, kLogSize.width);
  const StereoFrame frame = dataset->Frame(1);
  EXPECT_EQ(frame.index, 1u);
  EXPECT_EQ(frame.left.type(), CV_8UC1);
  EXPECT_EQ(frame.right.type(), CV_8UC1);
  EXPECT_EQ(frame.left.size(), kLogSize);
  EXPECT_EQ(cv::norm(dataset->Frame(0).right, Texture(kLogSize, 1), cv::NORM_INF), 0.0);
  ASSERT_TRUE(dataset->GroundTruth().has_value());
  ASSERT_EQ(dataset->GroundTruth()->size(), 3u);
  EXPECT_LT((dataset->GroundTruth()->at(2).pose.translation() - gt[2].pose.translation()).norm(),
            1e-9);
  EXPECT_TRUE(dataset->Warnings().empty());
}

TEST(FurrowLog, InterpolatesGroundTruthOnlyWhereItIsDense) {
  TempDir dir;
  WriteFurrowLog(dir.path(), 4, TestCamera(kLogSize));  // frames at 1.0, 1.1, 1.2, 1.3
  Trajectory gt = TestTrajectory(20, 0.995, 0.01);      // covers 0.995 .. 1.185
  gt.push_back({1.25, gt.back().pose});                 // a 65 ms gap around frame 1.2
  WriteTrajectory(dir / "gt.txt", gt, TrajectoryFormat::kTum);
  DatasetOptions options;
  options.ground_truth = dir / "gt.txt";
  const auto dataset = OpenFurrowLog(dir.path(), options);
  ASSERT_EQ(dataset->GroundTruth()->size(), 2u);
  EXPECT_NEAR(dataset->GroundTruth()->at(1).t_s, 1.1, 1e-12);
  const Pose expected = Pose::Interpolate(gt[10].pose, gt[11].pose, 0.5);
  EXPECT_LT((dataset->GroundTruth()->at(1).pose.Inverse() * expected).Log().norm(), 1e-9);
  ASSERT_EQ(dataset->Warnings().size(), 1u);
  EXPECT_TRUE(Contains(dataset->Warnings()[0], {"covers 2 of 4 frames"}));
}

TEST(FurrowLog, MissingFolderAndUnknownLayout) {
  TempDir dir;
  EXPECT_TRUE(
      Contains(InputErrorOf([&] { OpenDataset(dir / "nope"); }), {"nope", "does not exist"}));
  EXPECT_TRUE(Contains(InputErrorOf([&] { OpenFurrowLog(dir / "nope"); }), {"does not exist"}));
  EXPECT_TRUE(Contains(InputErrorOf([&] { OpenDataset(dir.path()); }),
                       {"mav0/", "image_0/", "left/ with times.txt"}));
  WriteFurrowLog(dir.path(), 2, TestCamera(kLogSize));
  std::filesystem::remove_all(dir.path() / "right");
  EXPECT_TRUE(
      Contains(InputErrorOf([&] { OpenFurrowLog(dir.path()); }), {"right", "does not exist"}));
}

TEST(FurrowLog, LeftAndRightCountsMustMatch) {
  TempDir dir;
  WriteFurrowLog(dir.path(), 3, TestCamera(kLogSize));
  std::filesystem::remove(dir.path() / "right" / IndexName(2));
  EXPECT_TRUE(Contains(InputErrorOf([&] { OpenFurrowLog(dir.path()); }),
                       {"right", "2 images", "holds 3", "counts must match"}));
}

TEST(FurrowLog, StampsMustIncreaseAndMatchTheImages) {
  TempDir dir;
  WriteFurrowLog(dir.path(), 3, TestCamera(kLogSize));
  WriteText(dir / "times.txt", "1.0\n1.2\n1.1\n");
  EXPECT_TRUE(
      Contains(InputErrorOf([&] { OpenFurrowLog(dir.path()); }), {"times.txt:line 3", "increase"}));
  WriteText(dir / "times.txt", "1.0\n1.2\n");
  EXPECT_TRUE(Contains(InputErrorOf([&] { OpenFurrowLog(dir.path()); }),
                       {"times.txt", "2 stamps for 3 image pairs"}));
}

TEST(FurrowLog, RejectsZeroBaselineCalibration) {
  TempDir dir;
  WriteFurrowLog(dir.path(), 2, TestCamera(kLogSize));
  WriteText(dir / "calib.yaml",
            "camera:\n  model: rectified_stereo\n  width: 64\n  height: 48\n  fx: 50\n  fy: 50\n"
            "  cx: 32\n  cy: 24\n  baseline_m: 0\n");
  EXPECT_TRUE(
      Contains(InputErrorOf([&] { OpenFurrowLog(dir.path()); }), {"calib.yaml", "baseline"}));
}

TEST(FurrowLog, BadImagesFailAtFrame) {
  TempDir dir;
  WriteFurrowLog(dir.path(), 4, TestCamera(kLogSize));
  WriteText(dir.path() / "right" / IndexName(1), "");
  WriteText(dir.path() / "left" / IndexName(2), "not a png at all");
  const auto dataset = OpenFurrowLog(dir.path());
  EXPECT_NO_THROW(dataset->Frame(0));
  EXPECT_TRUE(Contains(InputErrorOf([&] { dataset->Frame(1); }),
                       {"right/000001.png", "unreadable or empty"}));
  EXPECT_TRUE(Contains(InputErrorOf([&] { dataset->Frame(2); }),
                       {"left/000002.png", "unreadable or empty"}));
  std::filesystem::remove(dir.path() / "left" / IndexName(3));
  EXPECT_TRUE(
      Contains(InputErrorOf([&] { dataset->Frame(3); }), {"left/000003.png", "does not exist"}));
}

TEST(FurrowLog, ImageSizeMustMatchCalibration) {
  TempDir dir;
  WriteFurrowLog(dir.path(), 2, TestCamera(kLogSize));
  WriteImage(dir.path() / "left" / IndexName(1), Texture(cv::Size(80, 48), 3));
  const auto dataset = OpenFurrowLog(dir.path());
  EXPECT_TRUE(Contains(InputErrorOf([&] { dataset->Frame(1); }),
                       {"left/000001.png", "80x48", "calibration says 64x48"}));
}

TEST(FurrowLog, RejectsEmptySequence) {
  TempDir dir;
  WriteFurrowLog(dir.path(), 0, TestCamera(kLogSize));
  EXPECT_TRUE(Contains(InputErrorOf([&] { OpenDataset(dir.path()); }), {"empty sequence"}));
}

TEST(FurrowLog, RejectsNanInGroundTruth) {
  TempDir dir;
  WriteFurrowLog(dir.path(), 2, TestCamera(kLogSize));
  WriteText(dir / "groundtruth.txt", "1.0 0 0 0 0 0 0 1\n1.1 0 NaN 0 0 0 0 1\n");
  EXPECT_TRUE(Contains(InputErrorOf([&] { OpenFurrowLog(dir.path()); }),
                       {"groundtruth.txt:line 2", "not finite"}));
}

}  // namespace
}  // namespace furrow::datasets
