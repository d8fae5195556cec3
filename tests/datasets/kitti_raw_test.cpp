// KITTI raw drive reader (datasets/src/kitti_raw.cpp): small synthetic drives for the layout,
// the stamps, the rectification, the OXTS ground truth and every kind of bad input; then the
// real drive in ../shared/data (skipped when absent), whose OXTS conversion is checked against
// the independently made ground truth beside it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "dataset_fixtures.hpp"
#include "furrow/core/angles.hpp"
#include "furrow/datasets/dataset.hpp"
#include "furrow/datasets/trajectory_io.hpp"

namespace furrow::datasets {
namespace {

using namespace testing;

const cv::Size kRawSize(64, 48), kRectSize(60, 40);

/// "2011-09-26 14:05:55.111499264" for `ns` nanoseconds after 2011-09-26 14:05:00.
std::string KittiStamp(std::int64_t ns) {
  const std::int64_t s = ns / 1000000000LL, frac = ns % 1000000000LL;
  const std::int64_t total = 14 * 3600 + 5 * 60 + s;
  char text[64];
  std::snprintf(text, sizeof(text), "2011-09-26 %02lld:%02lld:%02lld.%09lld",
                static_cast<long long>(total / 3600), static_cast<long long>(total / 60 % 60),
                static_cast<long long>(total % 60), static_cast<long long>(frac));
  return text;
}

std::string Numbers(std::initializer_list<double> v) {
  std::string out;
  for (const double x : v) {
    char text[40];
    std::snprintf(text, sizeof(text), " %.10g", x);
    out += text;
  }
  return out;
}

/// calib_cam_to_cam.txt of a distortion-free rig: raw K with f 50 (cam 01 shifted down by
/// `right_cy_offset` px, which its R_rect/P_rect undo), rectified P with f 45 for kRectSize.
std::string CamToCam(double right_cy_offset = 0.0, double p01_cy = 20.0) {
  std::string text = "calib_time: 09-Jan-2012 13:57:47\ncorner_dist: 9.950000e-02\n";
  for (const std::string i : {"00", "01"}) {
    const double cy = 24.0 + (i == "01" ? right_cy_offset : 0.0);
    text += "S_" + i + ":" + Numbers({64, 48}) + "\n";
    text += "K_" + i + ":" + Numbers({50, 0, 32, 0, 50, cy, 0, 0, 1}) + "\n";
    text += "D_" + i + ":" + Numbers({0, 0, 0, 0, 0}) + "\n";
    text += "R_" + i + ":" + Numbers({1, 0, 0, 0, 1, 0, 0, 0, 1}) + "\n";
    text += "T_" + i + ":" + Numbers({i == "01" ? -0.5 : 0.0, 0, 0}) + "\n";
    text += "S_rect_" + i + ":" + Numbers({60, 40}) + "\n";
    text += "R_rect_" + i + ":" + Numbers({1, 0, 0, 0, 1, 0, 0, 0, 1}) + "\n";
    const double cy_rect = i == "01" ? p01_cy : 20.0;
    text += "P_rect_" + i + ":" +
            Numbers({45, 0, 30, i == "01" ? -22.5 : 0.0, 0, 45, cy_rect, 0, 0, 0, 1, 0}) + "\n";
  }
  return text;
}

/// A drive of `frames` pairs 0.1 s apart (the right camera 1 ms later), images of `size`.
void WriteDrive(const fs::path& dir, int frames, const cv::Size& size = kRawSize) {
  std::string stamps0, stamps1;
  for (int i = 0; i < frames; ++i) {
    char name[32];
    std::snprintf(name, sizeof(name), "%010d.png", i);
    WriteImage(dir / "image_00/data" / name, Texture(size, 2 * i));
    WriteImage(dir / "image_01/data" / name, Texture(size, 2 * i + 1));
    stamps0 += KittiStamp(55000000000LL + 100000000LL * i) + "\n";
    stamps1 += KittiStamp(55001000000LL + 100000000LL * i) + "\n";
  }
  WriteText(dir / "image_00/timestamps.txt", stamps0);
  WriteText(dir / "image_01/timestamps.txt", stamps1);
  WriteText(dir / "calib_cam_to_cam.txt", CamToCam());
}

TEST(KittiRaw, ReadsTheDriveRectifiedToSRect) {
  TempDir dir;
  WriteDrive(dir.path(), 3);
  const auto dataset = OpenDataset(dir.path());
  EXPECT_EQ(dataset->Kind(), "kitti-raw");
  ASSERT_EQ(dataset->Size(), 3u);
  EXPECT_EQ(dataset->Stamp(0), 0.0);  // seconds since the first image_00 stamp
  EXPECT_NEAR(dataset->Stamp(2), 0.2, 1e-12);
  const StereoCamera& c = dataset->Camera();
  EXPECT_EQ(c.fx, 45.0);
  EXPECT_EQ(c.cy, 20.0);
  EXPECT_NEAR(c.baseline_m, 0.5, 1e-12);
  EXPECT_EQ(c.width, kRectSize.width);
  EXPECT_EQ(c.height, kRectSize.height);
  const StereoFrame frame = dataset->Frame(1);
  EXPECT_EQ(frame.left.size(), kRectSize);
  EXPECT_EQ(frame.right.size(), kRectSize);
  EXPECT_FALSE(dataset->GroundTruth().has_value());
  EXPECT_TRUE(dataset->Warnings().empty());
}

TEST(KittiRaw, RectificationUndoesTheRightCamerasOffset) {
  // The right camera's principal point is 3 px lower; rectified, a scene point is on the same row
  // in both images. A bright dot at raw (32, 24) left and (32 - 25, 27) right (a disparity of 25
  // raw px, 22.5 rectified) must land on rectified row 20 in both.
  TempDir dir;
  WriteDrive(dir.path(), 1);
  WriteText(dir / "calib_cam_to_cam.txt", CamToCam(3.0));
  cv::Mat left(kRawSize, CV_8UC1, cv::Scalar(0)), right(kRawSize, CV_8UC1, cv::Scalar(0));
  left.at<unsigned char>(24, 32) = 255;
  right.at<unsigned char>(27, 7) = 255;
  WriteImage(dir / "image_00/data/0000000000.png", left);
  WriteImage(dir / "image_01/data/0000000000.png", right);
  const StereoFrame frame = OpenDataset(dir.path())->Frame(0);
  cv::Point l, r;
  cv::minMaxLoc(frame.left, nullptr, nullptr, nullptr, &l);
  cv::minMaxLoc(frame.right, nullptr, nullptr, nullptr, &r);
  EXPECT_EQ(l, cv::Point(30, 20));
  EXPECT_EQ(r.y, 20);
  EXPECT_NEAR(r.x, 30 - 22.5, 0.5);  // 22.5 px of disparity: spread over columns 7 and 8
}

TEST(KittiRaw, RectifiedDownloadIsUsedAsIs) {
  TempDir dir;
  WriteDrive(dir.path(), 2, kRectSize);
  const auto dataset = OpenDataset(dir.path());
  EXPECT_EQ(dataset->Camera().fx, 45.0);
  const StereoFrame frame = dataset->Frame(1);
  EXPECT_EQ(cv::norm(frame.left, Texture(kRectSize, 2), cv::NORM_INF), 0.0);
}

TEST(KittiRaw, SkipsFramesOfOneCameraAndPairsFarApart) {
  TempDir dir;
  WriteDrive(dir.path(), 5);
  fs::remove(dir.path() / "image_01/data/0000000001.png");
  std::string stamps1;
  for (int i = 0; i < 5; ++i)
    stamps1 += KittiStamp(55001000000LL + 100000000LL * i + (i == 3 ? 70000000LL : 0)) + "\n";
  WriteText(dir / "image_01/timestamps.txt", stamps1);
  const auto dataset = OpenDataset(dir.path());
  ASSERT_EQ(dataset->Size(), 3u);
  EXPECT_NEAR(dataset->Stamp(1), 0.2, 1e-12);
  EXPECT_NEAR(dataset->Stamp(2), 0.4, 1e-12);
  ASSERT_EQ(dataset->Warnings().size(), 2u);
  EXPECT_TRUE(Contains(dataset->Warnings()[0], {"1 frame number(s)", "only one camera"}));
  EXPECT_TRUE(Contains(dataset->Warnings()[1], {"1 pair(s)", "more than 0.050 s"}));
}

TEST(KittiRaw, BadInputNamesTheFileAndTheProblem) {
  TempDir dir;
  WriteDrive(dir.path(), 3);
  const auto error = [&] { return InputErrorOf([&] { OpenKittiRaw(dir.path()); }); };
  const std::string good0 = KittiStamp(55000000000LL), stamps = dir / "image_00/timestamps.txt";

  WriteText(stamps, good0 + "\n2011-09-26 14:05:55,2\n" + good0 + "\n");
  EXPECT_TRUE(Contains(error(), {"timestamps.txt:line 2", "YYYY-MM-DD HH:MM:SS"}));
  WriteText(stamps, good0 + "\n2011-13-26 14:05:55.2\n" + good0 + "\n");
  EXPECT_TRUE(Contains(error(), {"line 2", "not a valid date"}));
  WriteText(stamps, KittiStamp(56000000000LL) + "\n" + good0 + "\n" + good0 + "\n");
  EXPECT_TRUE(Contains(error(), {"line 2", "must not decrease"}));
  WriteText(stamps, good0 + "\n" + KittiStamp(55100000000LL) + "\n");
  EXPECT_TRUE(Contains(error(), {"timestamps.txt", "has 2 stamps", "frame number 2"}));
  WriteText(stamps, std::string("\x01\x02garbage\n"));
  EXPECT_TRUE(Contains(error(), {"'\\x01\\x02garbage'"}));
  WriteText(stamps, "");
  EXPECT_TRUE(Contains(error(), {"timestamps.txt", "no stamps"}));

  WriteDrive(dir.path(), 3);
  WriteImage(dir.path() / "image_00/data/frame.png", Texture(kRawSize, 1));
  EXPECT_TRUE(Contains(error(), {"frame.png", "frame numbers"}));
  fs::remove(dir.path() / "image_00/data/frame.png");

  WriteText(dir / "calib_cam_to_cam.txt", CamToCam(0.0, 21.0));
  EXPECT_TRUE(Contains(error(), {"calib_cam_to_cam.txt", "camera 01", "cy"}));
  std::string calib = CamToCam();
  calib.replace(calib.find("K_01:"), 5, "X_01:");
  WriteText(dir / "calib_cam_to_cam.txt", calib);
  EXPECT_TRUE(Contains(error(), {"calib_cam_to_cam.txt", "key K_01", "missing"}));
  calib = CamToCam();
  calib.replace(calib.find("S_00: 64 48"), 11, "S_00: 64 nan");
  WriteText(dir / "calib_cam_to_cam.txt", calib);
  EXPECT_TRUE(Contains(error(), {"calib_cam_to_cam.txt", "S_00"}));
  calib = CamToCam();
  calib.replace(calib.find("S_00: 64 48"), 11, "S_00: 66 48");
  WriteText(dir / "calib_cam_to_cam.txt", calib);
  EXPECT_TRUE(Contains(error(), {"camera 01's image sizes differ"}));
  calib.replace(calib.find("S_01: 64 48"), 11, "S_01: 66 48");
  WriteText(dir / "calib_cam_to_cam.txt", calib);
  EXPECT_TRUE(Contains(error(), {"the images are 64x48, neither S_00 (66x48) nor S_rect_00"}));
  fs::remove(dir.path() / "calib_cam_to_cam.txt");
  EXPECT_TRUE(Contains(error(), {"calib_cam_to_cam.txt", "missing KITTI raw calibration"}));
}

TEST(KittiRaw, CalibrationInTheDateFolderAbove) {
  TempDir dir;
  WriteDrive(dir.path() / "2011_09_26_drive_0001_extract", 2);
  fs::rename(dir.path() / "2011_09_26_drive_0001_extract/calib_cam_to_cam.txt",
             dir.path() / "calib_cam_to_cam.txt");
  EXPECT_EQ(OpenDataset(dir / "2011_09_26_drive_0001_extract")->Camera().fx, 45.0);
}

/// OXTS records of an IMU driving east at 10 m/s heading east, 100 Hz from 54.9 s, and
/// the calibration that puts the camera 1 m ahead of the IMU looking along its x axis.
void WriteOxts(const fs::path& dir, int records) {
  constexpr double kR = 6378137.0, lat0 = 49.0;
  const double scale = std::cos(lat0 * kDegToRad);
  const double y0 = scale * kR * std::log(std::tan((90.0 + lat0) * kPi / 360.0));
  std::string stamps;
  for (int k = 0; k < records; ++k) {
    const double east = 10.0 * 0.01 * k, north = 0.0;
    const double lon = 8.0 + east * 180.0 / (scale * kPi * kR);
    const double lat =
        (2.0 * std::atan(std::exp((y0 + north) / (scale * kR))) - kPi / 2) * kRadToDeg;
    char name[32];
    std::snprintf(name, sizeof(name), "%010d.txt", k);
    char line[256];
    std::snprintf(line, sizeof(line), "%.12f %.12f 110.0 0 0 0 0 0 10 0 0\n", lat, lon);
    WriteText(dir / "oxts/data" / name, line);
    stamps += KittiStamp(54900000000LL + 10000000LL * k) + "\n";
  }
  WriteText(dir / "oxts/timestamps.txt", stamps);
  WriteText(dir / "calib_imu_to_velo.txt",
            "calib_time: x\nR:" + Numbers({1, 0, 0, 0, 1, 0, 0, 0, 1}) +
                "\nT:" + Numbers({0.8, 0, -0.5}) + "\n");
  // Camera x = -IMU y, y = -IMU z, z = IMU x; the camera 1 m ahead of the IMU (0.2 m of it from
  // velodyne to camera).
  WriteText(dir / "calib_velo_to_cam.txt",
            "calib_time: x\nR:" + Numbers({0, -1, 0, 0, 0, -1, 1, 0, 0}) +
                "\nT:" + Numbers({0, 0, -0.2}) + "\ndelta_f: 0 0\ndelta_c: 0 0\n");
}

TEST(KittiRaw, OxtsGroundTruthAsTheDevkitConvertsIt) {
  TempDir dir;
  WriteDrive(dir.path(), 4);
  WriteOxts(dir.path(), 60);
  const auto dataset = OpenDataset(dir.path());
  const auto& gt = dataset->GroundTruth();
  ASSERT_TRUE(gt.has_value());
  ASSERT_EQ(gt->size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) {
    // Relative to the first frame's camera: 1 m forward (camera z) per 0.1 s frame. The IMU's
    // heading is fixed, so any rotation of the camera's poses is an error.
    const Pose& T = gt->at(i).pose;
    EXPECT_NEAR(gt->at(i).t_s, 0.1 * static_cast<double>(i), 1e-12);
    EXPECT_NEAR((T.translation() - Eigen::Vector3d(0, 0, 1.0 * i)).norm(), 0.0, 1e-3) << i;
    EXPECT_NEAR(Eigen::AngleAxisd(T.rotation()).angle(), 0.0, 1e-9) << i;
  }
  // With --gt the file wins, taken as the rectified left camera's poses.
  WriteTrajectory(dir / "gt.tum", TestTrajectory(4, 0.0, 0.1), TrajectoryFormat::kTum);
  DatasetOptions options;
  options.ground_truth = dir / "gt.tum";
  const auto with_file = OpenKittiRaw(dir.path(), options);
  ASSERT_EQ(with_file->GroundTruth()->size(), 4u);
  EXPECT_NEAR((with_file->GroundTruth()->at(3).pose.translation() -
               TestTrajectory(4, 0.0, 0.1)[3].pose.translation())
                  .norm(),
              0.0, 1e-9);
}

TEST(KittiRaw, OxtsWithoutStampsOrCalibration) {
  TempDir dir;
  WriteDrive(dir.path(), 2);
  WriteOxts(dir.path(), 40);
  fs::remove(dir.path() / "oxts/timestamps.txt");
  const auto dataset = OpenDataset(dir.path());
  EXPECT_FALSE(dataset->GroundTruth().has_value());
  ASSERT_EQ(dataset->Warnings().size(), 1u);
  EXPECT_TRUE(Contains(dataset->Warnings()[0], {"oxts/data", "no timestamps.txt", "--gt"}));

  WriteOxts(dir.path(), 40);
  fs::remove(dir.path() / "calib_velo_to_cam.txt");
  EXPECT_TRUE(Contains(InputErrorOf([&] { OpenKittiRaw(dir.path()); }),
                       {"calib_velo_to_cam.txt", "missing KITTI raw calibration"}));
  WriteOxts(dir.path(), 40);
  WriteText(dir / "oxts/data/0000000005.txt", "49.0 8.0\n");
  EXPECT_TRUE(Contains(InputErrorOf([&] { OpenKittiRaw(dir.path()); }),
                       {"0000000005.txt", "lat lon alt roll pitch yaw", "got 2 fields"}));
  WriteText(dir / "oxts/data/0000000005.txt", "95.0 8.0 1 0 0 0\n");
  EXPECT_TRUE(
      Contains(InputErrorOf([&] { OpenKittiRaw(dir.path()); }), {"0000000005.txt", "latitude"}));
}

// ---- the real drive in ../shared/data ----

const char* const kRealDrive = "../shared/data/stereo/kitti_raw_2011_09_26";

TEST(KittiRawReal, OpensTheDriveWithItsCalibration) {
  if (!fs::exists(kRealDrive)) GTEST_SKIP() << kRealDrive << " is absent";
  DatasetOptions options;
  options.ground_truth = std::string(kRealDrive) + "/groundtruth_cam0_rect.tum";
  const auto dataset = OpenDataset(kRealDrive, options);
  ASSERT_EQ(dataset->Size(), 211u);
  EXPECT_NEAR(dataset->Stamp(210), 21.679, 0.001);
  const StereoCamera& c = dataset->Camera();
  EXPECT_EQ(c.width, 1242);
  EXPECT_EQ(c.height, 375);
  EXPECT_NEAR(c.fx, 721.5377, 1e-9);
  EXPECT_NEAR(c.cy, 172.854, 1e-9);
  EXPECT_NEAR(c.baseline_m, 0.53715, 1e-5);
  ASSERT_EQ(dataset->GroundTruth()->size(), 211u);
  EXPECT_EQ(dataset->Frame(0).left.size(), cv::Size(1242, 375));
}

/// "2011-09-26 HH:MM:SS.nnnnnnnnn" for ns nanoseconds after midnight.
std::string DayStamp(std::int64_t ns) {
  const std::int64_t s = ns / 1000000000LL;
  char text[64];
  std::snprintf(text, sizeof(text), "2011-09-26 %02lld:%02lld:%02lld.%09lld",
                static_cast<long long>(s / 3600), static_cast<long long>(s / 60 % 60),
                static_cast<long long>(s % 60), static_cast<long long>(ns % 1000000000LL));
  return text;
}

TEST(KittiRawReal, OxtsGroundTruthMatchesTheIndependentOne) {
  // The drive's README gives the OXTS record times (record k at image_00's source frame 0 +
  // 0.095 s + 0.01 k s) but ships no oxts/timestamps.txt. With one written from that, the
  // reader's devkit conversion must agree with groundtruth_cam0_rect.tum, which was made
  // independently (with Hermite interpolation, and without 3 records that jump by 0.4-0.55 m).
  if (!fs::exists(kRealDrive)) GTEST_SKIP() << kRealDrive << " is absent";
  TempDir dir;
  const fs::path real = fs::absolute(kRealDrive);
  for (const char* name : {"image_00", "image_01", "calib_cam_to_cam.txt", "calib_imu_to_velo.txt",
                           "calib_velo_to_cam.txt"}) {
    fs::create_symlink(real / name, dir.path() / name);
  }
  fs::create_directories(dir.path() / "oxts");
  fs::create_directory_symlink(real / "oxts/data", dir.path() / "oxts/data");
  const std::int64_t t0 = (14 * 3600 + 5 * 60 + 35) * 1000000000LL + 500923136LL + 95000000LL;
  std::string stamps;
  for (std::int64_t k = 0; k < 4130; ++k)
    stamps += DayStamp(t0 + 10000000LL * k) + "\n";
  WriteText(dir / "oxts/timestamps.txt", stamps);

  DatasetOptions options;
  options.config.oxts_max_dt_s = 0.3;  // the shared records are irregular, up to 0.25 s apart
  const auto dataset = OpenDataset(dir.path(), options);
  const auto& ours = dataset->GroundTruth();
  ASSERT_TRUE(ours.has_value());
  const Trajectory theirs =
      ReadTrajectory(real / "groundtruth_cam0_rect.tum", TrajectoryFormat::kTum);
  ASSERT_EQ(ours->size(), theirs.size());
  std::vector<double> position, rotation;
  for (std::size_t i = 0; i < theirs.size(); ++i) {
    ASSERT_NEAR(ours->at(i).t_s, theirs[i].t_s, 1e-6);
    const Pose d = theirs[i].pose.Inverse() * ours->at(i).pose;
    position.push_back(d.translation().norm());
    rotation.push_back(Eigen::AngleAxisd(d.rotation()).angle() * kRadToDeg);
  }
  std::sort(position.begin(), position.end());
  std::sort(rotation.begin(), rotation.end());
  const std::size_t median = position.size() / 2, p90 = position.size() * 9 / 10;
  std::printf(
      "[ kitti raw ] OXTS vs independent ground truth over %zu frames: position median "
      "%.4f m, p90 %.4f m; rotation median %.4f deg, p90 %.4f deg\n",
      position.size(), position[median], position[p90], rotation[median], rotation[p90]);
  EXPECT_LT(position[median], 0.05);
  EXPECT_LT(rotation[median], 0.05);
  EXPECT_LT(rotation[p90], 0.2);
}

}  // namespace
}  // namespace furrow::datasets
