#include "furrow/datasets/trajectory_io.hpp"

#include <gtest/gtest.h>

#include <random>

#include "dataset_fixtures.hpp"
#include "furrow/core/errors.hpp"

namespace furrow::datasets {
namespace {

using testing::Contains;
using testing::InputErrorOf;
using testing::TempDir;
using testing::WriteText;

/// Random poses at realistic (EuRoC-like, 1.4e9 s) stamps, seeded.
Trajectory RandomTrajectory(int n, double t0) {
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 3.0);
  Trajectory trajectory;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d t(noise(rng), noise(rng), noise(rng));
    const Eigen::Vector3d phi(noise(rng), noise(rng), noise(rng));
    trajectory.push_back({t0 + 0.05 * i + 1e-7 * noise(rng), Pose(ExpSO3(0.3 * phi), t)});
  }
  return trajectory;
}

void ExpectSame(const Trajectory& a, const Trajectory& b, double stamp_tol) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_NEAR(a[i].t_s, b[i].t_s, stamp_tol) << i;
    EXPECT_LT((a[i].pose.translation() - b[i].pose.translation()).norm(), 1e-12) << i;
    EXPECT_LT((a[i].pose.Inverse() * b[i].pose).AngleRad(), 1e-12) << i;
  }
}

TEST(TrajectoryIo, TumRoundTripKeepsFullPrecision) {
  TempDir dir;
  const Trajectory written = RandomTrajectory(50, 1403715273.262142976);
  WriteTrajectory(dir / "t.txt", written, TrajectoryFormat::kTum);
  EXPECT_EQ(DetectTrajectoryFormat(dir / "t.txt"), TrajectoryFormat::kTum);
  ExpectSame(ReadTrajectoryAuto(dir / "t.txt"), written, 1e-9);
}

TEST(TrajectoryIo, EurocRoundTripKeepsNanosecondStamps) {
  TempDir dir;
  const Trajectory written = RandomTrajectory(50, 1403715273.262142976);
  WriteTrajectory(dir / "t.csv", written, TrajectoryFormat::kEuroc);
  EXPECT_EQ(DetectTrajectoryFormat(dir / "t.csv"), TrajectoryFormat::kEuroc);
  const Trajectory read = ReadTrajectoryAuto(dir / "t.csv");
  ExpectSame(read, written, 1e-9);
  for (std::size_t i = 0; i < read.size(); ++i)
    EXPECT_EQ(read[i].t_s, written[i].t_s);
}

TEST(TrajectoryIo, KittiRoundTripWithTimesAndIndexStamps) {
  TempDir dir;
  const Trajectory written = RandomTrajectory(30, 0.0);
  WriteTrajectory(dir / "poses.txt", written, TrajectoryFormat::kKitti);
  std::vector<double> times;
  for (const StampedPose& sp : written)
    times.push_back(sp.t_s);
  WriteTimes(dir / "times.txt", times);
  EXPECT_EQ(DetectTrajectoryFormat(dir / "poses.txt"), TrajectoryFormat::kKitti);
  ExpectSame(ReadTrajectoryAuto(dir / "poses.txt", dir / "times.txt"), written, 1e-9);
  const Trajectory indexed = ReadTrajectory(dir / "poses.txt", TrajectoryFormat::kKitti);
  ASSERT_EQ(indexed.size(), written.size());
  EXPECT_EQ(indexed[7].t_s, 7.0);
}

TEST(TrajectoryIo, EurocReaderIgnoresExtraColumnsAndHeader) {
  TempDir dir;
  WriteText(dir / "gt.csv",
            "#timestamp, p_RS_R_x [m], p_RS_R_y [m], p_RS_R_z [m], q_RS_w [], q_RS_x [], "
            "q_RS_y [], q_RS_z [], v_x, v_y, v_z\n"
            "1403636579758555392,4.688,-1.786,0.783,0.534,-0.153,-0.827,-0.082,0.1,0.2,0.3\n"
            "1403636579763555584.0000,4.688,-1.786,0.787,0.534,-0.153,-0.827,-0.082,0,0,0\r\n");
  const Trajectory t = ReadTrajectoryAuto(dir / "gt.csv");
  ASSERT_EQ(t.size(), 2u);
  EXPECT_NEAR(t[1].t_s - t[0].t_s, 0.005000192, 1e-6);
  EXPECT_NEAR(t[1].pose.translation().z(), 0.787, 1e-12);
  EXPECT_NEAR(t[0].pose.quaternion().w(),
              0.534 / std::sqrt(0.534 * 0.534 + 0.153 * 0.153 + 0.827 * 0.827 + 0.082 * 0.082),
              1e-12);
}

TEST(TrajectoryIo, TumAllowsComments) {
  TempDir dir;
  WriteText(dir / "t.txt", "# header\n\n1.0 0 0 0 0 0 0 1  # first\n2.0 1 0 0 0 0 0 1\n");
  EXPECT_EQ(ReadTrajectoryAuto(dir / "t.txt").size(), 2u);
}

TEST(TrajectoryIo, RejectsWrongFieldCountNamingTheLine) {
  TempDir dir;
  WriteText(dir / "t.txt", "1.0 0 0 0 0 0 0 1\n2.0 0 0 0 0 0 1\n");
  EXPECT_TRUE(Contains(InputErrorOf([&] { ReadTrajectory(dir / "t.txt", TrajectoryFormat::kTum); }),
                       {"t.txt:line 2", "8 fields, got 7"}));
  WriteText(dir / "k.txt", "1 0 0 0 0 1 0 0 0 0 1 0\n1 0 0 0 0 1 0 0 0 0 1\n");
  EXPECT_TRUE(Contains(InputErrorOf([&] { ReadTrajectoryAuto(dir / "k.txt"); }),
                       {"k.txt:line 2", "12 fields, got 11"}));
  WriteText(dir / "e.csv", "#h\n1,0,0,0,1,0,0,0\n2,0,0,0,1,0,0\n");
  EXPECT_TRUE(Contains(InputErrorOf([&] { ReadTrajectoryAuto(dir / "e.csv"); }),
                       {"e.csv:line 3", "at least 8 fields, got 7"}));
}

TEST(TrajectoryIo, RejectsNanInfAndPartialNumbers) {
  TempDir dir;
  WriteText(dir / "nan.txt", "1.0 0 0 0 0 0 0 1\n2.0 nan 0 0 0 0 0 1\n");
  EXPECT_TRUE(Contains(InputErrorOf([&] { ReadTrajectoryAuto(dir / "nan.txt"); }),
                       {"nan.txt:line 2", "not finite"}));
  WriteText(dir / "inf.txt", "1 0 0 0 0 1 0 0 0 0 1 inf\n");
  EXPECT_TRUE(
      Contains(InputErrorOf([&] { ReadTrajectoryAuto(dir / "inf.txt"); }), {"line 1", "finite"}));
  WriteText(dir / "bad.txt", "1.0 0 0 0.5x 0 0 0 1\n");
  EXPECT_TRUE(Contains(InputErrorOf([&] { ReadTrajectoryAuto(dir / "bad.txt"); }),
                       {"line 1", "'0.5x' is not a number"}));
}

TEST(TrajectoryIo, RejectsNonOrthonormalKittiRotation) {
  TempDir dir;
  WriteText(dir / "k.txt", "1 0 0 0 0 1 0 0 0 0 1 0\n1.01 0 0 0 0 1 0 0 0 0 1 0\n");
  EXPECT_TRUE(Contains(InputErrorOf([&] { ReadTrajectoryAuto(dir / "k.txt"); }),
                       {"k.txt:line 2", "orthonormal"}));
  WriteText(dir / "m.txt", "-1 0 0 0 0 1 0 0 0 0 1 0\n");
  EXPECT_TRUE(Contains(InputErrorOf([&] { ReadTrajectoryAuto(dir / "m.txt"); }), {"line 1"}));
}

TEST(TrajectoryIo, RejectsZeroQuaternion) {
  TempDir dir;
  WriteText(dir / "t.txt", "1.0 0 0 0 0 0 0 0\n");
  EXPECT_TRUE(
      Contains(InputErrorOf([&] { ReadTrajectoryAuto(dir / "t.txt"); }), {"line 1", "quaternion"}));
}

TEST(TrajectoryIo, NormalisesNearUnitQuaternionsRejectsOthers) {
  TempDir dir;
  WriteText(dir / "ok.txt", "1.0 0 0 0 0 0 0.7071 0.7071\n");
  const Trajectory ok = ReadTrajectoryAuto(dir / "ok.txt");
  EXPECT_NEAR(ok[0].pose.quaternion().norm(), 1.0, 1e-15);
  for (const char* q : {"0 0 0 1e300", "0 0 0 1.01", "0 0 0 0.5"}) {
    WriteText(dir / "t.txt", "1.0 0 0 0 0 0 0 1\n2.0 0 0 0 " + std::string(q) + "\n");
    EXPECT_TRUE(Contains(InputErrorOf([&] { ReadTrajectoryAuto(dir / "t.txt"); }),
                         {"t.txt:line 2", "quaternion norm", "is not 1 (tolerance 0.001)"}))
        << q;
  }
  WriteText(dir / "e.csv", "#h\n1,0,0,0,1e300,0,0,0\n");
  EXPECT_TRUE(Contains(InputErrorOf([&] { ReadTrajectoryAuto(dir / "e.csv"); }),
                       {"e.csv:line 2", "quaternion norm 1e+300"}));
}

TEST(TrajectoryIo, RejectsAbsurdPositions) {
  TempDir dir;
  WriteText(dir / "t.txt", "1.0 0 0 0 0 0 0 1\n2.0 1e308 0 0 0 0 0 1\n");
  EXPECT_TRUE(Contains(InputErrorOf([&] { ReadTrajectoryAuto(dir / "t.txt"); }),
                       {"t.txt:line 2", "position 1e+308 m from the origin is beyond 1e+08 m"}));
  WriteText(dir / "k.txt", "1 0 0 0 0 1 0 0 0 0 1 -2e8\n");
  EXPECT_TRUE(Contains(InputErrorOf([&] { ReadTrajectoryAuto(dir / "k.txt"); }),
                       {"k.txt:line 1", "position 2e+08 m"}));
  // Entries so large that R^T R overflows (inf - inf = NaN) are not orthonormal either.
  WriteText(dir / "r.txt", "1e300 0 0 0 0 1e300 0 0 0 0 1e300 0\n");
  EXPECT_TRUE(Contains(InputErrorOf([&] { ReadTrajectoryAuto(dir / "r.txt"); }),
                       {"r.txt:line 1", "not orthonormal"}));
  WriteText(dir / "u.txt", "0 1.3e7 -1.2e7 3e6 0 0 0 1\n");  // UTM/ECEF magnitudes are fine
  EXPECT_EQ(ReadTrajectoryAuto(dir / "u.txt").size(), 1u);
}

TEST(TrajectoryIo, ErrorsQuoteAShortPrintableExcerpt) {
  TempDir dir;
  WriteText(dir / "t.txt", "1.0 0 0 \x1b[2J\xff" + std::string(200, '9') + " 0 0 0 1\n");
  const std::string error =
      InputErrorOf([&] { ReadTrajectory(dir / "t.txt", TrajectoryFormat::kTum); });
  EXPECT_TRUE(Contains(error, {"t.txt:line 1", "'\\x1b[2J\\xff999", "...' is not a number"}))
      << error;
  EXPECT_EQ(error.find('\x1b'), std::string::npos);
  EXPECT_LT(error.size(), 200u);
  WriteText(dir / "times.txt", "1.0\n" + std::string(100, '0') + "1\n");
  const std::string stamps = InputErrorOf([&] { ReadTimes(dir / "times.txt"); });
  EXPECT_TRUE(Contains(stamps, {"times.txt:line 2", "is not after the previous one"})) << stamps;
  EXPECT_LT(stamps.size(), 200u) << stamps;
}

TEST(TrajectoryIo, RejectsStampsThatDoNotIncrease) {
  TempDir dir;
  WriteText(dir / "t.txt", "1.0 0 0 0 0 0 0 1\n2.0 0 0 0 0 0 0 1\n2.0 0 0 0 0 0 0 1\n");
  EXPECT_TRUE(Contains(InputErrorOf([&] { ReadTrajectoryAuto(dir / "t.txt"); }),
                       {"t.txt:line 3", "not after"}));
  WriteText(dir / "e.csv", "#h\n20,0,0,0,1,0,0,0\n10,0,0,0,1,0,0,0\n");
  EXPECT_TRUE(Contains(InputErrorOf([&] { ReadTrajectoryAuto(dir / "e.csv"); }),
                       {"e.csv:line 3", "not after"}));
}

TEST(TrajectoryIo, TimesFileIsValidated) {
  TempDir dir;
  WriteText(dir / "times.txt", "0.0\n0.1\n0.1\n");
  EXPECT_TRUE(Contains(InputErrorOf([&] { ReadTimes(dir / "times.txt"); }),
                       {"times.txt:line 3", "increase"}));
  WriteText(dir / "times.txt", "0.0\n0.1 0.2\n");
  EXPECT_TRUE(Contains(InputErrorOf([&] { ReadTimes(dir / "times.txt"); }), {"line 2"}));
  // Issue 19: epoch nanoseconds are not seconds.
  WriteText(dir / "times.txt", "1766000000000000000\n1766000000100000000\n");
  EXPECT_TRUE(Contains(InputErrorOf([&] { ReadTimes(dir / "times.txt"); }),
                       {"times.txt:line 1", "not a time in seconds", "nanoseconds?"}));
  WriteText(dir / "times.txt", "1766000000.0\n1766000000.1\n");  // epoch seconds are
  EXPECT_EQ(ReadTimes(dir / "times.txt").size(), 2u);
  WriteText(dir / "times.txt", "0.0\n");
  WriteText(dir / "k.txt", "1 0 0 0 0 1 0 0 0 0 1 0\n1 0 0 0 0 1 0 0 0 0 1 0\n");
  EXPECT_TRUE(Contains(InputErrorOf([&] { ReadTrajectoryAuto(dir / "k.txt", dir / "times.txt"); }),
                       {"times.txt", "1 stamps", "2 poses"}));
}

TEST(TrajectoryIo, RejectsEmptyMissingAndUnknownFiles) {
  TempDir dir;
  WriteText(dir / "empty.txt", "# nothing\n");
  EXPECT_TRUE(Contains(InputErrorOf([&] { ReadTrajectoryAuto(dir / "empty.txt"); }), {"no poses"}));
  EXPECT_TRUE(Contains(InputErrorOf([&] { ReadTrajectoryAuto(dir / "missing.txt"); }),
                       {"missing.txt", "cannot open"}));
  WriteText(dir / "five.txt", "1 2 3 4 5\n");
  EXPECT_TRUE(Contains(InputErrorOf([&] { DetectTrajectoryFormat(dir / "five.txt"); }),
                       {"line 1", "5 fields"}));
  EXPECT_FALSE(EnumFromName(kTrajectoryFormatNames, "g2o").has_value());
  EXPECT_EQ(EnumFromName(kTrajectoryFormatNames, FormatName(TrajectoryFormat::kEuroc)),
            TrajectoryFormat::kEuroc);
}

TEST(TrajectoryIo, WritingLeavesNoTemporaryFile) {
  TempDir dir;
  WriteTrajectory(dir / "t.txt", RandomTrajectory(3, 0.0), TrajectoryFormat::kTum);
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir.path())) {
    EXPECT_EQ(entry.path().filename(), "t.txt");
    ++files;
  }
  EXPECT_EQ(files, 1);
}

TEST(TrajectoryIo, ReadsRealKittiAndEurocFiles) {
  const std::string kitti = "../shared/data/trajectories/kitti00/KITTI_00_gt.txt";
  const std::string times = "../shared/data/trajectories/kitti00/KITTI_00_gt_times.txt";
  const std::string euroc = "../shared/data/stereo/euroc_micro_V101/V101_leftcam_groundtruth.txt";
  if (!std::filesystem::exists(kitti) || !std::filesystem::exists(euroc)) {
    GTEST_SKIP() << "../shared/data is absent; real trajectory files not checked";
  }
  const Trajectory k = ReadTrajectoryAuto(kitti, times);
  EXPECT_EQ(k.size(), 4541u);
  const Trajectory e = ReadTrajectoryAuto(euroc);
  EXPECT_EQ(e.size(), 2871u);
  EXPECT_NEAR(e.front().t_s, 1403715274.312143104, 1e-6);
}

}  // namespace
}  // namespace furrow::datasets
