#include <gtest/gtest.h>

#include "dataset_fixtures.hpp"
#include "furrow/datasets/dataset.hpp"
#include "furrow/datasets/trajectory_io.hpp"

namespace furrow::datasets {
namespace {

using namespace testing;

const cv::Size kKittiSize(64, 48);

DatasetOptions WithGroundTruth(const std::string& path) {
  DatasetOptions options;
  options.ground_truth = path;
  return options;
}

TEST(Kitti, ReadsSequenceCameraAndGroundTruth) {
  TempDir dir;
  StereoCamera camera = TestCamera(kKittiSize);
  camera.fy = 51.0;
  camera.cy = 23.5;
  WriteKitti(dir.path(), 3, camera);
  std::filesystem::create_directories(dir.path() / "poses");
  WriteTrajectory(dir / "poses/00.txt", TestTrajectory(3, 0.0, 1.0), TrajectoryFormat::kKitti);

  const auto dataset = OpenDataset(dir.path(), WithGroundTruth(dir / "poses/00.txt"));
  EXPECT_EQ(dataset->Kind(), "kitti");
  ASSERT_EQ(dataset->Size(), 3u);
  EXPECT_NEAR(dataset->Stamp(1), 0.1, 1e-12);
  const StereoCamera& c = dataset->Camera();
  EXPECT_EQ(c.fx, 50.0);
  EXPECT_EQ(c.fy, 51.0);
  EXPECT_EQ(c.cx, 32.0);
  EXPECT_EQ(c.cy, 23.5);
  EXPECT_NEAR(c.baseline_m, 0.1, 1e-12);
  EXPECT_EQ(c.width, 64);
  EXPECT_EQ(c.height, 48);
  EXPECT_EQ(dataset->Frame(2).left.size(), kKittiSize);
  ASSERT_EQ(dataset->GroundTruth()->size(), 3u);
  EXPECT_NEAR(dataset->GroundTruth()->at(2).t_s, 0.2, 1e-12);
  EXPECT_FALSE(OpenKitti(dir.path())->GroundTruth().has_value());
}

TEST(Kitti, GroundTruthNeedsOnePosePerFrame) {
  TempDir dir;
  WriteKitti(dir.path(), 3, TestCamera(kKittiSize));
  WriteTrajectory(dir / "00.txt", TestTrajectory(2, 0.0, 1.0), TrajectoryFormat::kKitti);
  EXPECT_TRUE(
      Contains(InputErrorOf([&] { OpenKitti(dir.path(), WithGroundTruth(dir / "00.txt")); }),
               {"00.txt", "2 KITTI poses for 3 frames"}));
  WriteText(dir / "00.txt", "1 0 0 0 0 1 0 0 0 0 1 0\n1 0 0 nan 0 1 0 0 0 0 1 0\n");
  EXPECT_TRUE(
      Contains(InputErrorOf([&] { OpenKitti(dir.path(), WithGroundTruth(dir / "00.txt")); }),
               {"00.txt:line 2", "not finite"}));
}

TEST(Kitti, RejectsBadCalibration) {
  TempDir dir;
  WriteKitti(dir.path(), 2, TestCamera(kKittiSize));
  StereoCamera flat = TestCamera(kKittiSize);
  flat.baseline_m = 0.0;
  WriteText(dir / "calib.txt", KittiCalib(flat));
  EXPECT_TRUE(Contains(InputErrorOf([&] { OpenKitti(dir.path()); }),
                       {"calib.txt:key P1", "zero baseline"}));
  WriteText(dir / "calib.txt", "P0: 50 0 32 0 0 50 24 0 0 0 1\n");
  EXPECT_TRUE(
      Contains(InputErrorOf([&] { OpenKitti(dir.path()); }), {"calib.txt:line 1", "12 numbers"}));
  WriteText(dir / "calib.txt", "P0: 50 0 32 0 0 50 24 0 0 0 1 0\n");
  EXPECT_TRUE(
      Contains(InputErrorOf([&] { OpenKitti(dir.path()); }), {"calib.txt:key P1", "missing"}));
  std::filesystem::remove(dir.path() / "calib.txt");
  EXPECT_TRUE(Contains(InputErrorOf([&] { OpenKitti(dir.path()); }), {"calib.txt", "not exist"}));
}

TEST(Kitti, LeftAndRightCountsMustMatch) {
  TempDir dir;
  WriteKitti(dir.path(), 3, TestCamera(kKittiSize));
  std::filesystem::remove(dir.path() / "image_0" / IndexName(0));
  EXPECT_TRUE(Contains(InputErrorOf([&] { OpenKitti(dir.path()); }),
                       {"image_1", "3 images", "image_0 holds 2"}));
}

TEST(Kitti, ImageSizesMustAgree) {
  TempDir dir;
  WriteKitti(dir.path(), 2, TestCamera(kKittiSize));
  WriteImage(dir.path() / "image_1" / IndexName(1), Texture(cv::Size(64, 40), 9));
  const auto dataset = OpenKitti(dir.path());
  EXPECT_TRUE(Contains(InputErrorOf([&] { dataset->Frame(1); }),
                       {"image_1/000001.png", "64x40", "calibration says 64x48"}));
}

TEST(Kitti, RejectsMissingFolderAndEmptySequence) {
  TempDir dir;
  EXPECT_TRUE(Contains(InputErrorOf([&] { OpenKitti(dir / "seq"); }), {"seq", "does not exist"}));
  WriteKitti(dir.path(), 0, TestCamera(kKittiSize));
  std::filesystem::create_directories(dir.path() / "image_0");
  std::filesystem::create_directories(dir.path() / "image_1");
  EXPECT_TRUE(Contains(InputErrorOf([&] { OpenDataset(dir.path()); }), {"empty sequence"}));
}

}  // namespace
}  // namespace furrow::datasets
