#include <gtest/gtest.h>

#include "dataset_fixtures.hpp"
#include "furrow/datasets/dataset.hpp"

namespace furrow::datasets {
namespace {

using namespace testing;

const cv::Size kEurocSize(160, 120);
constexpr std::int64_t kT0 = 1403715273262142976;
constexpr std::int64_t kMs = 1000000;

/// A rig like EuRoC's: cam0 rotated in the body, cam1 11 cm to its right, slightly turned.
struct Rig {
  Pose T_B_c0 = Pose(ExpSO3(Eigen::Vector3d(0.0, 0.0, 1.57)), Eigen::Vector3d(-0.02, -0.06, 0.01));
  Pose T_c0_c1 =
      Pose(ExpSO3(Eigen::Vector3d(0.01, 0.03, -0.005)), Eigen::Vector3d(0.11, 0.002, 0.001));
  Pose T_B_c1() const { return T_B_c0 * T_c0_c1; }
};

void WriteEuroc(const fs::path& dir, const Rig& rig, const std::vector<std::int64_t>& ns0,
                const std::vector<std::int64_t>& ns1) {
  WriteEurocCamera(dir / "mav0" / "cam0", ns0, kEurocSize,
                   EurocSensorYaml(rig.T_B_c0, kEurocSize, 100, 80, 60));
  WriteEurocCamera(dir / "mav0" / "cam1", ns1, kEurocSize,
                   EurocSensorYaml(rig.T_B_c1(), kEurocSize, 101, 78, 61, {-0.01, 0.002, 0, 0}));
}

std::vector<std::int64_t> Stamps(std::initializer_list<std::int64_t> ms) {
  std::vector<std::int64_t> ns;
  for (std::int64_t m : ms)
    ns.push_back(kT0 + m * kMs);
  return ns;
}

double Seconds(std::int64_t ns) {
  return static_cast<double>(ns / 1000000000) + static_cast<double>(ns % 1000000000) * 1e-9;
}

/// In the rectified left camera, the right camera's centre lies on the x axis at the baseline.
void ExpectRectifiedFrame(const Trajectory& T_w_crect, const Trajectory& T_w_B, const Rig& rig,
                          double baseline) {
  ASSERT_EQ(T_w_crect.size(), T_w_B.size());
  for (std::size_t i = 0; i < T_w_B.size(); ++i) {
    const Eigen::Vector3d c1_w = (T_w_B[i].pose * rig.T_B_c1()).translation();
    const Eigen::Vector3d c1_rect = T_w_crect[i].pose.Inverse() * c1_w;
    EXPECT_LT((c1_rect - Eigen::Vector3d(baseline, 0, 0)).norm(), 1e-9) << c1_rect.transpose();
    const Eigen::Vector3d c0_w = (T_w_B[i].pose * rig.T_B_c0).translation();
    EXPECT_LT((T_w_crect[i].pose.translation() - c0_w).norm(), 1e-12);
    EXPECT_LT((T_w_B[i].pose * rig.T_B_c0).Inverse().operator*(T_w_crect[i].pose).AngleRad(), 0.05);
  }
}

TEST(Euroc, PairsByStampAndReportsUnpairedFrames) {
  TempDir dir;
  WriteEuroc(dir.path(), Rig(), Stamps({0, 50, 100, 150}),
             {kT0 + 300000, kT0 + 50 * kMs, kT0 + 149 * kMs, kT0 + 200 * kMs});
  const auto dataset = OpenDataset(dir.path());
  EXPECT_EQ(dataset->Kind(), "euroc");
  ASSERT_EQ(dataset->Size(), 3u);
  EXPECT_EQ(dataset->Stamp(0), Seconds(kT0));
  EXPECT_EQ(dataset->Stamp(2), Seconds(kT0 + 150 * kMs));
  ASSERT_EQ(dataset->Warnings().size(), 2u);
  EXPECT_TRUE(Contains(dataset->Warnings()[0], {"1 cam0 frame(s)", "no cam1 frame"}));
  EXPECT_TRUE(Contains(dataset->Warnings()[1], {"1 cam1 frame(s)", "no cam0 frame"}));
  EXPECT_FALSE(dataset->GroundTruth().has_value());
}

TEST(Euroc, RectifiesWithOpenCv) {
  TempDir dir;
  const Rig rig;
  WriteEuroc(dir.path(), rig, Stamps({0, 50}), Stamps({0, 50}));
  const auto dataset = OpenEuroc(dir / "mav0");
  const StereoCamera& c = dataset->Camera();
  EXPECT_NEAR(c.baseline_m, rig.T_c0_c1.translation().norm(), 1e-9);
  EXPECT_EQ(c.fx, c.fy);
  EXPECT_GT(c.fx, 80.0);
  EXPECT_LT(c.fx, 130.0);
  EXPECT_EQ(c.width, kEurocSize.width);
  const StereoFrame frame = dataset->Frame(1);
  EXPECT_EQ(frame.left.type(), CV_8UC1);
  EXPECT_EQ(frame.right.size(), kEurocSize);
  EXPECT_GT(cv::norm(frame.left, Texture(kEurocSize, 1), cv::NORM_INF), 0.0);  // remapped
}

TEST(Euroc, BodyGroundTruthIsExpressedForTheRectifiedLeftCamera) {
  TempDir dir;
  const Rig rig;
  WriteEuroc(dir.path(), rig, Stamps({0, 50, 100}), Stamps({0, 50, 100}));
  Trajectory T_w_B = TestTrajectory(3, Seconds(kT0), 0.05);
  WriteText(dir.path() / "mav0/state_groundtruth_estimate0/data.csv", EurocCsv(T_w_B));
  const auto dataset = OpenEuroc(dir.path());
  ASSERT_TRUE(dataset->GroundTruth().has_value());
  ExpectRectifiedFrame(*dataset->GroundTruth(), T_w_B, rig, dataset->Camera().baseline_m);
}

TEST(Euroc, GroundTruthByPathTakesTheFrameFromTheOptions) {
  TempDir dir;
  const Rig rig;
  WriteEuroc(dir.path(), rig, Stamps({0, 50, 100}), Stamps({0, 50, 100}));
  const Trajectory T_w_B = TestTrajectory(3, Seconds(kT0), 0.05);
  Trajectory T_w_c0 = T_w_B;
  for (StampedPose& sp : T_w_c0)
    sp.pose = sp.pose * rig.T_B_c0;
  WriteText(dir / "leftcam.csv", EurocCsv(T_w_c0));
  DatasetOptions options;
  options.ground_truth = dir / "leftcam.csv";
  options.ground_truth_frame = GroundTruthFrame::kCamera;
  const auto dataset = OpenEuroc(dir.path(), options);
  ExpectRectifiedFrame(*dataset->GroundTruth(), T_w_B, rig, dataset->Camera().baseline_m);
  WriteText(dir / "body.csv", EurocCsv(T_w_B));
  options.ground_truth = dir / "body.csv";
  options.ground_truth_frame = GroundTruthFrame::kBody;
  ExpectRectifiedFrame(*OpenEuroc(dir.path(), options)->GroundTruth(), T_w_B, rig,
                       dataset->Camera().baseline_m);
}

TEST(Euroc, ParsesGroundTruthFrameNames) {
  EXPECT_EQ(EnumFromName(kGroundTruthFrameNames, "body"), GroundTruthFrame::kBody);
  EXPECT_EQ(EnumFromName(kGroundTruthFrameNames, "cam0"), GroundTruthFrame::kCamera);
  EXPECT_FALSE(EnumFromName(kGroundTruthFrameNames, "imu").has_value());
}

TEST(Euroc, RejectsZeroAndVerticalBaselines) {
  TempDir dir;
  Rig rig;
  rig.T_c0_c1 = Pose();
  WriteEuroc(dir.path(), rig, Stamps({0}), Stamps({0}));
  EXPECT_TRUE(Contains(InputErrorOf([&] { OpenEuroc(dir.path()); }),
                       {"cam1/sensor.yaml:key T_BS", "zero baseline"}));
  rig.T_c0_c1 = Pose(Eigen::Quaterniond::Identity(), Eigen::Vector3d(0.0, 0.1, 0.0));
  WriteEuroc(dir.path(), rig, Stamps({0}), Stamps({0}));
  EXPECT_TRUE(Contains(InputErrorOf([&] { OpenEuroc(dir.path()); }), {"vertically"}));
}

TEST(Euroc, RejectsBadCameraLists) {
  TempDir dir;
  WriteEuroc(dir.path(), Rig(), Stamps({0, 50, 40}), Stamps({0, 50, 100}));
  EXPECT_TRUE(
      Contains(InputErrorOf([&] { OpenEuroc(dir.path()); }), {"cam0/data.csv:line 4", "increase"}));
  WriteEuroc(dir.path(), Rig(), Stamps({0, 50}), Stamps({20, 70}));
  EXPECT_TRUE(Contains(InputErrorOf([&] { OpenDataset(dir.path()); }), {"empty sequence"}));
  WriteText(dir.path() / "mav0/cam1/data.csv", "#h\n" + std::to_string(kT0) + ",a.png,extra\n");
  EXPECT_TRUE(
      Contains(InputErrorOf([&] { OpenEuroc(dir.path()); }), {"cam1/data.csv:line 2", "3 fields"}));
  std::filesystem::remove_all(dir.path() / "mav0/cam1");
  EXPECT_TRUE(Contains(InputErrorOf([&] { OpenEuroc(dir.path()); }), {"cam1", "does not exist"}));
}

TEST(Euroc, ImagesMustHaveTheSensorResolution) {
  TempDir dir;
  WriteEuroc(dir.path(), Rig(), Stamps({0, 50}), Stamps({0, 50}));
  WriteImage(dir.path() / "mav0/cam1/data" / (std::to_string(kT0 + 50 * kMs) + ".png"),
             Texture(cv::Size(80, 60), 2));
  const auto dataset = OpenEuroc(dir.path());
  EXPECT_NO_THROW(dataset->Frame(0));
  EXPECT_TRUE(Contains(InputErrorOf([&] { dataset->Frame(1); }), {"80x60", "says 160x120"}));
}

}  // namespace
}  // namespace furrow::datasets
