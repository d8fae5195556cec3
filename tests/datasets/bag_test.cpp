// ROS1 bags: small bags written here with the rosbag API, read back as a Dataset
// (pairing, unpaired images, encodings, compression, calibration, ground truth), and the damaged
// and wrong cases; `bag info` and pose topics on the real evo example bag.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <opencv2/imgproc.hpp>

#include "dataset_fixtures.hpp"
#include "furrow/config/camera_files.hpp"
#include "furrow/core/errors.hpp"
#include "furrow/datasets/dataset.hpp"
#include "furrow/datasets/rosbag.hpp"
#include "support/bag_writer.hpp"

namespace furrow::datasets::testing {
namespace {

constexpr char kEvoBag[] = "../shared/data/rosbag/evo_ROS_example.bag";
constexpr std::int64_t kT0 = 1600000000123456789LL;  // an epoch stamp toSec() would round
constexpr std::int64_t kDt = 100000000;              // 10 Hz

/// n stereo frames of seeded texture with a left image without a partner after frame 2.
TestBag SmallBag(int n, const cv::Size& size = {64, 48}) {
  TestBag bag;
  bag.camera = TestCamera(size);
  for (int i = 0; i < n; ++i) {
    const std::int64_t t = kT0 + i * kDt;
    bag.left.push_back({t, Texture(size, 2 * static_cast<std::uint64_t>(i) + 1)});
    bag.right.push_back({t + 1000, Texture(size, 2 * static_cast<std::uint64_t>(i) + 2)});
    if (i == 2) bag.left.push_back({t + kDt / 2, Texture(size, 999)});  // unpaired
  }
  for (int i = 0; i <= 2 * n; ++i) {  // ground truth at 20 Hz
    const double t = 1600000000.123456789 + 0.05 * i;
    bag.ground_truth.push_back(
        {t, Pose(Eigen::Quaterniond(Eigen::AngleAxisd(0.01 * i, Eigen::Vector3d::UnitY())),
                 Eigen::Vector3d(0.1 * i, 0.0, 0.02 * i))});
  }
  return bag;
}

DatasetOptions Topics(bool ground_truth = true) {
  DatasetOptions o;
  o.bag.left = "/cam0/image_raw";
  o.bag.right = "/cam1/image_raw";
  if (ground_truth) o.bag.ground_truth = "/ground_truth/pose";
  return o;
}

double MaxDiff(const cv::Mat& a, const cv::Mat& b) {
  if (a.size() != b.size() || a.type() != b.type()) return 1e9;
  return cv::norm(a, b, cv::NORM_INF);
}

TEST(Bag, StereoFramesPairByStampAndSkipTheUnpairedImage) {
  ASSERT_TRUE(RosbagSupported());
  TempDir dir;
  const TestBag written = SmallBag(6);
  WriteTestBag(dir / "stereo.bag", written);
  const auto dataset = OpenDataset(dir / "stereo.bag", Topics());
  EXPECT_EQ(dataset->Kind(), "rosbag");
  ASSERT_EQ(dataset->Size(), 6u);
  ASSERT_FALSE(dataset->Warnings().empty());
  EXPECT_TRUE(Contains(dataset->Warnings()[0], {"1 left and 0 right", "no partner", "skipped"}));
  const StereoCamera& c = dataset->Camera();
  EXPECT_EQ(c.width, 64);
  EXPECT_EQ(c.fx, written.camera.fx);
  EXPECT_EQ(c.cx, written.camera.cx);
  EXPECT_DOUBLE_EQ(c.baseline_m, written.camera.baseline_m);
  const std::vector<int> paired_left{0, 1, 2, 4, 5, 6};  // written.left index 3 is the extra one
  for (std::size_t i = 0; i < dataset->Size(); ++i) {
    const StereoFrame f = dataset->Frame(i);
    EXPECT_EQ(f.index, i);
    EXPECT_EQ(MaxDiff(f.left, written.left[static_cast<std::size_t>(paired_left[i])].gray), 0.0);
    EXPECT_EQ(MaxDiff(f.right, written.right[i].gray), 0.0);
    // The exact decimal stamp, read back like a %.9f times.txt line.
    char text[32];
    std::snprintf(
        text, sizeof(text), "%lld.%09lld",
        static_cast<long long>(written.left[static_cast<std::size_t>(paired_left[i])].stamp_ns /
                               1000000000),
        static_cast<long long>(written.left[static_cast<std::size_t>(paired_left[i])].stamp_ns %
                               1000000000));
    EXPECT_EQ(f.t_s, std::strtod(text, nullptr));
    EXPECT_EQ(dataset->Stamp(i), f.t_s);
  }
  // Going back restarts the stream; skipping ahead drops what lies between.
  EXPECT_EQ(MaxDiff(dataset->Frame(1).left, written.left[1].gray), 0.0);
  EXPECT_EQ(MaxDiff(dataset->Frame(4).right, written.right[4].gray), 0.0);
  // Ground truth: every frame lies between two 20 Hz poses and gets one.
  ASSERT_TRUE(dataset->GroundTruth());
  ASSERT_EQ(dataset->GroundTruth()->size(), 6u);
  const StampedPose& g = (*dataset->GroundTruth())[2];
  EXPECT_NEAR(g.pose.translation().x(), 0.1 * 4, 1e-6);  // frame 2 is 0.2 s in: sample 4
}

TEST(Bag, CompressionsAndEncodingsGiveTheSameGrayImages) {
  TempDir dir;
  TestBag base = SmallBag(3);
  WriteTestBag(dir / "lz4.bag", base);
  const auto reference = OpenDataset(dir / "lz4.bag", Topics(false));
  for (const char* compression : {"bz2", "none"}) {
    TestBag b = base;
    b.compression = compression;
    WriteTestBag(dir / (std::string(compression) + ".bag"), b);
    const auto d = OpenDataset(dir / (std::string(compression) + ".bag"), Topics(false));
    ASSERT_EQ(d->Size(), 3u) << compression;
    for (std::size_t i = 0; i < 3; ++i)
      EXPECT_EQ(MaxDiff(d->Frame(i).left, reference->Frame(i).left), 0.0) << compression;
  }
  for (const char* encoding : {"bgr8", "rgb8", "png"}) {
    TestBag b = base;
    b.encoding = encoding;
    WriteTestBag(dir / (std::string(encoding) + ".bag"), b);
    DatasetOptions o = Topics(false);
    if (std::string(encoding) == "png") {
      o.bag.left += "/compressed";
      o.bag.right += "/compressed";
    }
    const auto d = OpenDataset(dir / (std::string(encoding) + ".bag"), o);
    ASSERT_EQ(d->Size(), 3u) << encoding;
    // gray -> color -> gray is exact for equal channels; png is lossless
    for (std::size_t i = 0; i < 3; ++i)
      EXPECT_LE(MaxDiff(d->Frame(i).right, reference->Frame(i).right), 0.0) << encoding;
  }
}

TEST(Bag, BayerImagesAreDemosaicedToGray) {
  TempDir dir;
  TestBag b = SmallBag(2);
  b.encoding = "bayer_rggb8";
  WriteTestBag(dir / "bayer.bag", b);
  const auto d = OpenDataset(dir / "bayer.bag", Topics(false));
  cv::Mat expected;
  cv::cvtColor(b.left[0].gray, expected, cv::COLOR_BayerBG2GRAY);  // ROS rggb = OpenCV BG
  EXPECT_EQ(MaxDiff(d->Frame(0).left, expected), 0.0);
}

TEST(Bag, CalibrationFileReplacesTheCameraInfo) {
  TempDir dir;
  TestBag b = SmallBag(2);
  b.camera_info = false;
  WriteTestBag(dir / "noinfo.bag", b);
  EXPECT_TRUE(
      Contains(InputErrorOf([&] { OpenDataset(dir / "noinfo.bag", Topics(false)); }),
               {"noinfo.bag", "no calibration", "--calib", "CameraInfo topics here: none"}));
  DatasetOptions o = Topics(false);
  StereoCamera other = b.camera;
  other.fx = other.fy = 60.0;
  config::WriteRectifiedCamera(dir / "calib.yaml", other);
  o.calibration = dir / "calib.yaml";
  const auto d = OpenDataset(dir / "noinfo.bag", o);
  EXPECT_EQ(d->Camera().fx, 60.0);
  EXPECT_EQ(d->Size(), 2u);
}

TEST(Bag, CameraInfoWithDistortionIsRectified) {
  TempDir dir;
  TestBag b = SmallBag(2, {160, 120});
  b.camera = TestCamera({160, 120});
  WriteTestBag(dir / "rect.bag", b);
  // The same images declared as raw (a distorted camera): they come out remapped.
  const std::string yaml = R"(image_width: 160
image_height: 120
left_camera_matrix: {rows: 3, cols: 3, data: [50, 0, 80, 0, 50, 60, 0, 0, 1]}
left_distortion_coefficients: {rows: 1, cols: 5, data: [-0.2, 0.05, 0, 0, 0]}
left_rectification_matrix: {rows: 3, cols: 3, data: [1, 0, 0, 0, 1, 0, 0, 0, 1]}
left_projection_matrix: {rows: 3, cols: 4, data: [45, 0, 80, 0, 0, 45, 60, 0, 0, 0, 1, 0]}
right_camera_matrix: {rows: 3, cols: 3, data: [50, 0, 80, 0, 50, 60, 0, 0, 1]}
right_distortion_coefficients: {rows: 1, cols: 5, data: [-0.2, 0.05, 0, 0, 0]}
right_rectification_matrix: {rows: 3, cols: 3, data: [1, 0, 0, 0, 1, 0, 0, 0, 1]}
right_projection_matrix: {rows: 3, cols: 4, data: [45, 0, 80, -4.5, 0, 45, 60, 0, 0, 0, 1, 0]}
)";
  WriteText(dir / "ros.yaml", yaml);
  DatasetOptions o = Topics(false);
  o.bag.left_info.clear();
  o.calibration = dir / "ros.yaml";
  const auto d = OpenDataset(dir / "rect.bag", o);
  EXPECT_EQ(d->Camera().fx, 45.0);
  EXPECT_NEAR(d->Camera().baseline_m, 0.1, 1e-12);
  const StereoFrame f = d->Frame(0);
  EXPECT_EQ(f.left.size(), cv::Size(160, 120));
  EXPECT_GT(MaxDiff(f.left, b.left[0].gray), 10.0);  // remapped, not the raw pixels
}

TEST(Bag, ImageRectTopicsUseOnlyTheProjectionOfTheCameraInfo) {
  TempDir dir;
  TestBag b = SmallBag(2, {160, 120});
  b.camera = TestCamera({160, 120});
  b.distortion = {-0.2, 0.05, 0.0, 0.0, 0.0};  // the raw camera's, as image_proc publishes it
  b.image_name = "image_rect";
  WriteTestBag(dir / "rect.bag", b);
  DatasetOptions o = Topics(false);
  o.bag.left = "/cam0/image_rect";
  o.bag.right = "/cam1/image_rect";
  const auto d = OpenDataset(dir / "rect.bag", o);            // camera_info found beside the topics
  EXPECT_EQ(MaxDiff(d->Frame(0).left, b.left[0].gray), 0.0);  // used as they are
  EXPECT_EQ(d->Camera().fx, b.camera.fx);
  bool said = false;
  for (const std::string& w : d->Warnings())
    said = said || w.find("taken as rectified") != std::string::npos;
  EXPECT_TRUE(said);
  o.bag.images = "raw";  // forced: K, D, R apply and the images are remapped
  EXPECT_GT(MaxDiff(OpenDataset(dir / "rect.bag", o)->Frame(0).left, b.left[0].gray), 10.0);
  o.bag.images = "rectify";
  EXPECT_TRUE(Contains(InputErrorOf([&] { OpenDataset(dir / "rect.bag", o); }),
                       {"--images", "auto, rectified or raw"}));
}

TEST(Bag, MissingTopicsAndWrongTypesAreClearErrors) {
  TempDir dir;
  WriteTestBag(dir / "s.bag", SmallBag(2));
  DatasetOptions o = Topics(false);
  o.bag.right = "/cam2/image_raw";
  EXPECT_TRUE(Contains(
      InputErrorOf([&] { OpenDataset(dir / "s.bag", o); }),
      {"s.bag", "topic /cam2/image_raw", "not in the bag", "/cam0/image_raw, /cam1/image_raw"}));
  o = Topics(false);
  o.bag.right = "/ground_truth/pose";
  EXPECT_TRUE(Contains(InputErrorOf([&] { OpenDataset(dir / "s.bag", o); }),
                       {"holds geometry_msgs/PoseStamped", "sensor_msgs/Image"}));
  o = Topics(false);
  o.bag.ground_truth = "/odom";
  EXPECT_TRUE(Contains(InputErrorOf([&] { OpenDataset(dir / "s.bag", o); }),
                       {"topic /odom", "pose topics here: /ground_truth/pose"}));
  o = Topics(false);
  o.bag.left.clear();
  EXPECT_TRUE(
      Contains(InputErrorOf([&] { OpenDataset(dir / "s.bag", o); }), {"needs --left and --right"}));
  o = Topics(false);
  o.bag.left_info = "/cam0/camera_info";
  EXPECT_TRUE(Contains(InputErrorOf([&] { OpenDataset(dir / "s.bag", o); }),
                       {"both --left-info and --right-info"}));
  WriteText(dir / "fake.bag", "not a bag at all\n");
  EXPECT_TRUE(Contains(InputErrorOf([&] { OpenDataset(dir / "fake.bag", Topics()); }),
                       {"fake.bag", "not a ROS bag"}));
  EXPECT_TRUE(
      Contains(InputErrorOf([&] { OpenDataset(dir / "none.bag", Topics()); }), {"none.bag"}));
}

TEST(Bag, NoStereoPairWithinTheToleranceIsAnError) {
  TempDir dir;
  TestBag b = SmallBag(3);
  for (BagImage& r : b.right)
    r.stamp_ns += 5000000;  // 5 ms, over the 2 ms default
  WriteTestBag(dir / "apart.bag", b);
  EXPECT_TRUE(Contains(InputErrorOf([&] { OpenDataset(dir / "apart.bag", Topics(false)); }),
                       {"no stereo pair", "dataset.max_pair_dt_s"}));
  DatasetOptions o = Topics(false);
  o.config.max_pair_dt_s = 0.01;
  EXPECT_EQ(OpenDataset(dir / "apart.bag", o)->Size(), 3u);
}

TEST(Bag, ATruncatedBagIsReadUpToTheDamageWithAWarning) {
  TempDir dir;
  TestBag b = SmallBag(30);
  b.chunk_bytes = 8 * 1024;  // many chunks
  WriteTestBag(dir / "full.bag", b);
  const auto full_size = fs::file_size(dir / "full.bag");
  fs::copy_file(dir / "full.bag", dir / "cut.bag");
  fs::resize_file(dir / "cut.bag", full_size * 6 / 10 + 7);  // inside a record
  const auto d = OpenDataset(dir / "cut.bag", Topics());
  EXPECT_GT(d->Size(), 5u);
  EXPECT_LT(d->Size(), 30u);
  ASSERT_GE(d->Warnings().size(), 2u);
  EXPECT_TRUE(Contains(d->Warnings()[0], {"index is missing or damaged", "cut short"}));
  EXPECT_TRUE(Contains(d->Warnings()[1], {"truncated", "complete chunk(s) before it"}))
      << d->Warnings()[1];
  const auto reference = OpenDataset(dir / "full.bag", Topics());
  for (std::size_t i = 0; i < d->Size(); ++i)
    EXPECT_EQ(MaxDiff(d->Frame(i).left, reference->Frame(i).left), 0.0) << i;
  // bag info says the same
  const BagInfo info = ReadBagInfo(dir / "cut.bag");
  EXPECT_FALSE(info.indexed);
  EXPECT_FALSE(info.warnings.empty());
  // Cut inside the first chunk (the bag header record takes the first 4117 bytes): nothing left
  // to read.
  fs::resize_file(dir / "cut.bag", 4300);
  EXPECT_TRUE(Contains(InputErrorOf([&] { OpenDataset(dir / "cut.bag", Topics(false)); }),
                       {"cut.bag", "topic /cam0/image_raw", "not in the bag"}));
  // Cut inside the bag header: not a bag at all.
  fs::resize_file(dir / "cut.bag", 200);
  EXPECT_TRUE(Contains(InputErrorOf([&] { OpenDataset(dir / "cut.bag", Topics(false)); }),
                       {"cut.bag:byte 13: the file ends inside the bag header"}));
}

TEST(Bag, ADamagedChunkWithTheIndexIntactIsAnInputErrorNamingItsByte) {
  TempDir dir;
  TestBag b = SmallBag(30);
  b.chunk_bytes = 8 * 1024;
  WriteTestBag(dir / "damaged.bag", b);
  {  // 64 bytes of junk in the middle: inside a chunk, far from the index at the end
    std::fstream f(dir / "damaged.bag", std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(static_cast<std::streamoff>(fs::file_size(dir / "damaged.bag") / 2));
    const std::string junk(64, '\x5a');
    f.write(junk.data(), static_cast<std::streamsize>(junk.size()));
  }
  // rosbag_storage would read the chunk (and may crash on it): the check before refuses the bag.
  for (const auto& read : std::vector<std::function<void()>>{
           [&] { OpenDataset(dir / "damaged.bag", Topics()); },
           [&] { ReadBagInfo(dir / "damaged.bag"); },
           [&] { ReadPoseTopic(dir / "damaged.bag", "/ground_truth/pose", 0); }}) {
    EXPECT_TRUE(
        Contains(InputErrorOf(read), {"damaged.bag:byte ", ": chunk: lz4 data do not decompress"}));
  }
}

TEST(Bag, NavSatFixBecomesEastNorthUp) {
  const Geodetic origin{55.0, 10.0, 40.0};
  // 1e-3 degree north at 55 deg: the WGS84 meridian radius of curvature times the angle.
  const double e2 = 0.0066943799901413165, a = 6378137.0, lat = 55.0 * M_PI / 180.0;
  const double m = a * (1 - e2) / std::pow(1 - e2 * std::sin(lat) * std::sin(lat), 1.5);
  const Eigen::Vector3d north = GeodeticToEnu({55.001, 10.0, 40.0}, origin);
  EXPECT_NEAR(north.y(), m * 1e-3 * M_PI / 180.0, 0.01);
  EXPECT_NEAR(north.x(), 0.0, 1e-6);
  const double n = a / std::sqrt(1 - e2 * std::sin(lat) * std::sin(lat));
  const Eigen::Vector3d east = GeodeticToEnu({55.0, 10.001, 40.0}, origin);
  EXPECT_NEAR(east.x(), n * std::cos(lat) * 1e-3 * M_PI / 180.0, 0.01);
  EXPECT_NEAR(east.z(), 0.0, 0.01);  // the tangent plane drops 1e-5 m over 64 m
  EXPECT_NEAR(GeodeticToEnu({55.0, 10.0, 42.5}, origin).z(), 2.5, 1e-6);
}

TEST(Bag, PoseTopicsFromNavSatFixAndOdometry) {
  TempDir dir;
  std::vector<Fix> fixes;
  for (int i = 0; i < 6; ++i)
    fixes.push_back({100.0 + i, 55.0 + 1e-5 * i, 10.0, 40.0, i == 3 ? -1 : (i == 5 ? 0 : 2)});
  fixes[4].latitude_deg = std::nan("");
  WriteFixBag(dir / "fix.bag", fixes);
  const PoseTopic all = ReadPoseTopic(dir / "fix.bag", "/fix", 0);
  EXPECT_TRUE(all.position_only);
  EXPECT_EQ(all.enu_origin.latitude_deg, 55.0);
  ASSERT_EQ(all.poses.size(), 4u);  // no fix at 3, NaN at 4
  EXPECT_EQ(all.skipped, 2u);
  EXPECT_NEAR(all.poses[2].pose.translation().y(),
              GeodeticToEnu({55.00002, 10.0, 40.0}, all.enu_origin).y(), 1e-9);
  EXPECT_EQ(all.poses[3].t_s, 105.0);
  EXPECT_TRUE(Contains(all.warnings[0], {"1 fix(es) with a status below 0"}));
  // RTK only (status 2): the plain fix at 5 goes too
  EXPECT_EQ(ReadPoseTopic(dir / "fix.bag", "/fix", 2).poses.size(), 3u);
  const PoseTopic odom = ReadPoseTopic(dir / "fix.bag", "/odom", 0);
  EXPECT_EQ(odom.type, "nav_msgs/Odometry");
  ASSERT_EQ(odom.poses.size(), 6u);
  EXPECT_EQ(odom.poses[4].pose.translation().x(), 4.0);
}

TEST(Bag, NavSatFixGroundTruthIsPositionsOnlyInterpolatedToTheFrames) {
  TempDir dir;
  TestBag b = SmallBag(6);
  b.ground_truth.clear();
  for (int i = 0; i < 4; ++i)  // 5 Hz fixes, 1e-6 deg (0.11 m) north each; one without a fix
    b.fixes.push_back(
        {1600000000.123456789 + 0.2 * i, 55.0 + 1e-6 * i, 10.0, 40.0, i == 1 ? -1 : 0});
  WriteTestBag(dir / "gnss.bag", b);
  DatasetOptions o = Topics(false);
  o.bag.ground_truth = "/gps/fix";
  o.config.bag_gt_max_dt_s = 0.45;  // bridges the missing fix
  const auto d = OpenDataset(dir / "gnss.bag", o);
  EXPECT_TRUE(d->GroundTruthPositionsOnly());
  ASSERT_TRUE(d->GroundTruth());
  ASSERT_EQ(d->GroundTruth()->size(), 6u);  // frames 0..5 at 0.0..0.5 s, fixes 0..0.6 s
  const Geodetic origin{55.0, 10.0, 40.0};
  const double north_per_step = GeodeticToEnu({55.000001, 10.0, 40.0}, origin).y();
  // frame 1 (0.1 s) lies between the fixes at 0.0 and 0.4 s (the 0.2 s one has no fix)
  EXPECT_NEAR((*d->GroundTruth())[1].pose.translation().y(), 0.25 * 2 * north_per_step, 1e-6);
  EXPECT_NEAR((*d->GroundTruth())[3].pose.translation().y(), 0.75 * 2 * north_per_step, 1e-6);
  EXPECT_NEAR((*d->GroundTruth())[4].pose.translation().y(), 2 * north_per_step, 1e-6);
  bool warned = false;
  for (const std::string& w : d->Warnings())
    warned = warned || w.find("positions only") != std::string::npos;
  EXPECT_TRUE(warned);
  o.config.bag_gt_max_dt_s = 0.25;  // the 0.4 s gap is not bridged: frames 1 and 3 go
  EXPECT_EQ(OpenDataset(dir / "gnss.bag", o)->GroundTruth()->size(), 4u);
}

TEST(Bag, EvoExampleInfoAndPoseTopic) {
  if (!fs::exists(kEvoBag)) GTEST_SKIP() << kEvoBag << " is absent";
  const BagInfo info = ReadBagInfo(kEvoBag);
  EXPECT_TRUE(info.indexed);
  EXPECT_EQ(info.messages, 26566u);
  ASSERT_EQ(info.topics.size(), 3u);
  EXPECT_EQ(info.topics[0].topic, "ORB-SLAM");
  EXPECT_EQ(info.topics[0].messages, 8362u);
  EXPECT_EQ(info.topics[1].messages, 5439u);
  EXPECT_EQ(info.topics[2].topic, "groundtruth");
  EXPECT_EQ(info.topics[2].messages, 12765u);
  EXPECT_EQ(info.topics[2].type, "geometry_msgs/PoseStamped");
  EXPECT_NEAR(info.end_s - info.start_s, 889.019, 1e-3);
  const PoseTopic gt = ReadPoseTopic(kEvoBag, "groundtruth", 0);
  EXPECT_EQ(gt.poses.size(), 12765u);
  EXPECT_FALSE(gt.position_only);
  EXPECT_EQ(gt.poses.front().t_s, 1502792570.283404827);
  for (std::size_t i = 1; i < gt.poses.size(); ++i)
    ASSERT_GT(gt.poses[i].t_s, gt.poses[i - 1].t_s);
  EXPECT_TRUE(Contains(InputErrorOf([&] { ReadPoseTopic(kEvoBag, "/tf", 0); }),
                       {"topic /tf", "ORB-SLAM, S-PTAM, groundtruth"}));
}

}  // namespace
}  // namespace furrow::datasets::testing
