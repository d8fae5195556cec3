// RectifyFromRos: ROS (sensor_msgs/CameraInfo) stereo calibration to the rectified setup. An
// already rectified pair is used as is; a raw pair gets remap maps, checked on synthetic images
// of a 3D point grid rendered through OpenCV's own projection (pinhole + plumb_bob, fisheye):
// after remapping, each point lies where the rectified camera P projects it, on the same row in
// both images. Every malformed calibration throws InputError naming the camera.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "common.hpp"
#include "dataset_fixtures.hpp"
#include "furrow/core/errors.hpp"

namespace furrow::datasets::detail {
namespace {

const cv::Size kSize(1024, 544);
constexpr double kBaselineM = 0.21;
const std::string kFile = "fs_stereo_parameters.yaml";

std::vector<double> RowMajor(const Eigen::MatrixXd& m) {
  std::vector<double> v;
  for (int r = 0; r < m.rows(); ++r) {
    for (int c = 0; c < m.cols(); ++c)
      v.push_back(m(r, c));
  }
  return v;
}

Eigen::Matrix3d Intrinsics(double fx, double fy, double cx, double cy) {
  Eigen::Matrix3d K;
  K << fx, 0.0, cx, 0.0, fy, cy, 0.0, 0.0, 1.0;
  return K;
}

Eigen::Matrix<double, 3, 4> Projection(const Eigen::Matrix3d& K, double tx) {
  Eigen::Matrix<double, 3, 4> P;
  P << K, Eigen::Vector3d(tx, 0.0, 0.0);
  return P;
}

Eigen::Matrix3d Rotation(double rx, double ry, double rz) {
  return (Eigen::AngleAxisd(rz, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(ry, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rx, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

config::RosCameraCalibration Camera(const Eigen::Matrix3d& K, std::vector<double> D,
                                    const Eigen::Matrix3d& R, const Eigen::Matrix<double, 3, 4>& P,
                                    const std::string& model = "plumb_bob") {
  config::RosCameraCalibration cam;
  cam.width = kSize.width;
  cam.height = kSize.height;
  cam.distortion_model = model;
  cam.K = RowMajor(K);
  cam.D = std::move(D);
  cam.R = RowMajor(R);
  cam.P = RowMajor(P);
  return cam;
}

/// FieldSAFE-like: already rectified, fx ~ 800, baseline 0.21 m.
config::RosStereoCalibration RectifiedCalibration() {
  const Eigen::Matrix3d K = Intrinsics(803.1, 803.1, 512.3, 270.8);
  const std::vector<double> zero(5, 0.0);
  return {Camera(K, zero, Eigen::Matrix3d::Identity(), Projection(K, 0.0)),
          Camera(K, zero, Eigen::Matrix3d::Identity(), Projection(K, -803.1 * kBaselineM))};
}

/// Raw cameras with distortion, small rectification rotations and a rectified camera of its own.
config::RosStereoCalibration RawCalibration() {
  const Eigen::Matrix3d P = Intrinsics(780.0, 780.0, 512.0, 272.0);
  return {Camera(Intrinsics(810.0, 812.0, 515.0, 268.0), {-0.12, 0.03, 0.0008, -0.0004, 0.0},
                 Rotation(0.01, -0.015, 0.005), Projection(P, 0.0)),
          Camera(Intrinsics(805.0, 806.0, 508.0, 275.0), {-0.1, 0.02, -0.0005, 0.0006, 0.001},
                 Rotation(-0.008, 0.012, -0.006), Projection(P, -780.0 * kBaselineM))};
}

Eigen::Matrix3d Mat3(const std::vector<double>& v) {
  return Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(v.data());
}

/// Raw pixel of a point in a raw camera frame (OpenCV's own projection of the model).
using RawProjection =
    std::function<cv::Point2d(const config::RosCameraCalibration&, const Eigen::Vector3d&)>;

cv::Point2d ProjectPlumbBob(const config::RosCameraCalibration& cam, const Eigen::Vector3d& p) {
  std::vector<cv::Point2d> uv;
  cv::projectPoints(std::vector<cv::Point3d>{{p.x(), p.y(), p.z()}}, cv::Vec3d(0, 0, 0),
                    cv::Vec3d(0, 0, 0), cv::Mat(cam.K, true).reshape(1, 3), cam.D, uv);
  return uv[0];
}

cv::Point2d ProjectFisheye(const config::RosCameraCalibration& cam, const Eigen::Vector3d& p) {
  std::vector<cv::Point2d> uv;
  cv::fisheye::projectPoints(std::vector<cv::Point3d>{{p.x(), p.y(), p.z()}}, uv,
                             cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0),
                             cv::Mat(cam.K, true).reshape(1, 3), cam.D);
  return uv[0];
}

/// Adds a Gaussian blob (sigma 1.2 px) centred at `uv` to a CV_32F image.
void DrawBlob(const cv::Point2d& uv, cv::Mat* image) {
  const int x0 = static_cast<int>(std::lround(uv.x)), y0 = static_cast<int>(std::lround(uv.y));
  for (int y = y0 - 5; y <= y0 + 5; ++y) {
    for (int x = x0 - 5; x <= x0 + 5; ++x) {
      if (x < 0 || y < 0 || x >= image->cols || y >= image->rows) continue;
      const double d2 = (x - uv.x) * (x - uv.x) + (y - uv.y) * (y - uv.y);
      image->at<float>(y, x) += static_cast<float>(255.0 * std::exp(-d2 / (2.0 * 1.2 * 1.2)));
    }
  }
}

/// Intensity centroid in a 13x13 window around `near`; (inf, inf) when the window is dark.
cv::Point2d Centroid(const cv::Mat& image, const cv::Point2d& near) {
  const int x0 = static_cast<int>(std::lround(near.x)), y0 = static_cast<int>(std::lround(near.y));
  double sum = 0.0, sx = 0.0, sy = 0.0;
  for (int y = std::max(0, y0 - 6); y <= std::min(image.rows - 1, y0 + 6); ++y) {
    for (int x = std::max(0, x0 - 6); x <= std::min(image.cols - 1, x0 + 6); ++x) {
      const double w = image.at<float>(y, x);
      sum += w;
      sx += w * x;
      sy += w * y;
    }
  }
  const double inf = std::numeric_limits<double>::infinity();
  return sum > 1.0 ? cv::Point2d(sx / sum, sy / sum) : cv::Point2d(inf, inf);
}

struct GridErrors {
  double left_px = 0.0, right_px = 0.0;  ///< largest distance to the rectified projection
  double rows_px = 0.0;                  ///< largest |y_left - y_right| of the measured points
  int points = 0;
};

/// Renders a grid of points (rectified left frame, depths 4-6 m) into raw images with `project`,
/// remaps them with the setup's maps and measures each point against where `setup.camera`
/// (left: fx, fy, cx, cy; right: shifted by the baseline) projects it.
GridErrors MeasureGrid(const config::RosStereoCalibration& calib, const StereoSetup& setup,
                       const RawProjection& project) {
  const Eigen::Matrix3d R_left = Mat3(calib.left.R), R_right = Mat3(calib.right.R);
  const StereoCamera& cam = setup.camera;
  const Eigen::Vector3d baseline(cam.baseline_m, 0.0, 0.0);
  cv::Mat raw_left = cv::Mat::zeros(kSize, CV_32F), raw_right = cv::Mat::zeros(kSize, CV_32F);
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < 7; ++i) {
    for (int j = 0; j < 5; ++j) {
      const double u = 130.0 + 125.0 * i, v = 80.0 + 95.0 * j, z = 4.0 + (i + j) % 3;
      const Eigen::Vector3d p((u - cam.cx) / cam.fx * z, (v - cam.cy) / cam.fy * z, z);
      points.push_back(p);
      DrawBlob(project(calib.left, R_left.transpose() * p), &raw_left);
      DrawBlob(project(calib.right, R_right.transpose() * (p - baseline)), &raw_right);
    }
  }
  const Rectification& rect = *setup.rectification;
  cv::Mat left, right;
  cv::remap(raw_left, left, rect.left_map1, rect.left_map2, cv::INTER_LINEAR);
  cv::remap(raw_right, right, rect.right_map1, rect.right_map2, cv::INTER_LINEAR);
  GridErrors errors;
  for (const Eigen::Vector3d& p : points) {
    const cv::Point2d want_left(cam.fx * p.x() / p.z() + cam.cx, cam.fy * p.y() / p.z() + cam.cy);
    const cv::Point2d want_right(want_left.x - cam.fx * cam.baseline_m / p.z(), want_left.y);
    const cv::Point2d got_left = Centroid(left, want_left);
    const cv::Point2d got_right = Centroid(right, want_right);
    errors.left_px = std::max(errors.left_px, cv::norm(got_left - want_left));
    errors.right_px = std::max(errors.right_px, cv::norm(got_right - want_right));
    errors.rows_px = std::max(errors.rows_px, std::abs(got_left.y - got_right.y));
    ++errors.points;
  }
  return errors;
}

TEST(RectifyFromRos, AlreadyRectifiedGivesNoMapsAndTheExactCamera) {
  const StereoSetup setup = RectifyFromRos(RectifiedCalibration(), kFile, "left", "right");
  EXPECT_FALSE(setup.rectification.has_value());
  EXPECT_EQ(setup.camera.fx, 803.1);
  EXPECT_EQ(setup.camera.fy, 803.1);
  EXPECT_EQ(setup.camera.cx, 512.3);
  EXPECT_EQ(setup.camera.cy, 270.8);
  EXPECT_EQ(setup.camera.baseline_m, 803.1 * kBaselineM / 803.1);
  EXPECT_NEAR(setup.camera.baseline_m, kBaselineM, 1e-15);
  EXPECT_EQ(setup.camera.width, 1024);
  EXPECT_EQ(setup.camera.height, 544);
  EXPECT_EQ(setup.T_c0_crect().Matrix4(), Eigen::Matrix4d::Identity());
}

TEST(RectifyFromRos, RawPlumbBobMapsPutPointsWhereTheRectifiedCameraSeesThem) {
  const config::RosStereoCalibration calib = RawCalibration();
  const StereoSetup setup = RectifyFromRos(calib, kFile, "left", "right");
  ASSERT_TRUE(setup.rectification.has_value());
  EXPECT_EQ(setup.rectification->raw_size, kSize);
  EXPECT_EQ(setup.camera.fx, 780.0);
  EXPECT_EQ(setup.camera.fy, 780.0);
  EXPECT_EQ(setup.camera.cx, 512.0);
  EXPECT_EQ(setup.camera.cy, 272.0);
  EXPECT_NEAR(setup.camera.baseline_m, kBaselineM, 1e-15);
  EXPECT_EQ(setup.camera.width, kSize.width);
  EXPECT_LT((setup.T_c0_crect().rotation() - Mat3(calib.left.R).transpose()).norm(), 1e-12);
  const GridErrors e = MeasureGrid(calib, setup, ProjectPlumbBob);
  EXPECT_EQ(e.points, 35);
  EXPECT_LT(e.left_px, 0.5);
  EXPECT_LT(e.right_px, 0.5);
  EXPECT_LT(e.rows_px, 0.5);
}

TEST(RectifyFromRos, EquidistantUsesFisheyeMapsAndTheLeftPrincipalPoint) {
  config::RosStereoCalibration calib = RawCalibration();
  calib.left.distortion_model = calib.right.distortion_model = "equidistant";
  calib.left.D = {0.05, -0.01, 0.002, -0.0005};
  calib.right.D = {0.04, -0.008, 0.001, 0.0};
  calib.right.P[2] = 520.0;  // the right rectified cx differs: rectified with the left's
  const StereoSetup setup = RectifyFromRos(calib, kFile, "left", "right");
  ASSERT_TRUE(setup.rectification.has_value());
  EXPECT_EQ(setup.camera.cx, 512.0);
  const GridErrors e = MeasureGrid(calib, setup, ProjectFisheye);
  EXPECT_LT(e.left_px, 0.5);
  EXPECT_LT(e.right_px, 0.5);
  EXPECT_LT(e.rows_px, 0.5);
}

TEST(RectifyFromRos, RectifiedWithDifferentPrincipalPointsShiftsTheRightImage) {
  config::RosStereoCalibration calib = RectifiedCalibration();
  calib.right.K[2] = calib.right.P[2] = 515.3;
  const StereoSetup setup = RectifyFromRos(calib, kFile, "left", "right");
  ASSERT_TRUE(setup.rectification.has_value());
  const GridErrors e = MeasureGrid(calib, setup, ProjectPlumbBob);
  EXPECT_LT(e.left_px, 0.1);
  EXPECT_LT(e.right_px, 0.5);
}

/// The InputError of RectifyFromRos on `calib` with where strings "left camera", "right camera".
void ExpectError(const config::RosStereoCalibration& calib, const std::string& where,
                 const std::string& what) {
  SCOPED_TRACE(what);
  try {
    RectifyFromRos(calib, kFile, "left camera", "right camera");
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), kFile);
    EXPECT_EQ(e.location(), where) << e.what();
    const std::string named = where.empty() ? kFile + ": " : kFile + ":" + where + ": ";
    EXPECT_EQ(std::string(e.what()).rfind(named, 0), 0u) << e.what();
  }
}

TEST(RectifyFromRos, InvalidCalibrationsNameTheCamera) {
  using Change = std::function<void(config::RosStereoCalibration*)>;
  const std::vector<std::tuple<std::string, std::string, Change>> cases = {
      {"sizes differ", "right camera", [](auto* c) { c->right.width = 1000; }},
      {"K(2,2) != 1", "left camera", [](auto* c) { c->left.K[8] = 2.0; }},
      {"fx <= 0", "right camera", [](auto* c) { c->right.K[0] = 0.0; }},
      {"fy <= 0", "left camera", [](auto* c) { c->left.K[4] = -800.0; }},
      {"R not orthonormal", "left camera", [](auto* c) { c->left.R[0] += 1e-4; }},
      {"R a reflection", "right camera",
       [](auto* c) {
         c->right.R = RowMajor(Eigen::Vector3d(1, 1, -1).asDiagonal().toDenseMatrix());
       }},
      {"P_left(0,3) != 0", "left camera", [](auto* c) { c->left.P[3] = 5.0; }},
      {"P with skew", "left camera", [](auto* c) { c->left.P[1] = 0.5; }},
      {"negative baseline", "right camera", [](auto* c) { c->right.P[3] = 163.8; }},
      {"zero baseline", "right camera", [](auto* c) { c->right.P[3] = 0.0; }},
      {"vertical baseline", "right camera", [](auto* c) { c->right.P[7] = -10.0; }},
      {"fx differ", "right camera", [](auto* c) { c->right.P[0] = 781.0; }},
      {"fy differ", "right camera", [](auto* c) { c->right.P[5] = 779.0; }},
      {"cy differ", "right camera", [](auto* c) { c->right.P[6] = 273.0; }},
      {"unknown model", "left camera", [](auto* c) { c->left.distortion_model = "kannala"; }},
      {"3 coefficients", "right camera", [](auto* c) { c->right.D.resize(3); }},
      {"equidistant with 5", "left camera",
       [](auto* c) { c->left.distortion_model = "equidistant"; }},
      {"non-finite", "right camera", [](auto* c) { c->right.D[0] = std::nan(""); }},
      {"9 numbers in P", "left camera", [](auto* c) { c->left.P.resize(9); }},
      {"invalid camera", "", [](auto* c) { c->left.width = c->right.width = 0; }},
  };
  for (const auto& [what, where, change] : cases) {
    config::RosStereoCalibration calib = RawCalibration();
    change(&calib);
    ExpectError(calib, where, what);
  }
}

TEST(RectifyFromRos, SharedIntrinsicsWithinTheToleranceAreAccepted) {
  config::RosStereoCalibration calib = RawCalibration();
  calib.right.P[0] *= 1.0 + 1e-7;
  calib.right.P[5] *= 1.0 - 1e-7;
  calib.right.D.clear();  // plumb_bob without coefficients
  calib.left.distortion_model = "";
  EXPECT_NO_THROW(RectifyFromRos(calib, kFile, "left camera", "right camera"));
}

std::string Matrix(const std::string& key, int rows, int cols, const std::vector<double>& data) {
  std::string text =
      key + ": {rows: " + std::to_string(rows) + ", cols: " + std::to_string(cols) + ", data: [";
  std::ostringstream numbers;
  numbers.precision(17);
  for (std::size_t i = 0; i < data.size(); ++i)
    numbers << (i == 0 ? "" : ", ") << data[i];
  return text + numbers.str() + "]}\n";
}

std::string RosFile(const config::RosStereoCalibration& calib) {
  std::string text = "image_width: 1024\nimage_height: 544\ncamera_name: stereo\n";
  for (const auto& [side, cam] : {std::pair{"left", calib.left}, std::pair{"right", calib.right}}) {
    const std::string p = std::string(side) + "_";
    text += p + "distortion_model: " + cam.distortion_model + "\n" +
            Matrix(p + "camera_matrix", 3, 3, cam.K) +
            Matrix(p + "distortion_coefficients", 1, static_cast<int>(cam.D.size()), cam.D) +
            Matrix(p + "rectification_matrix", 3, 3, cam.R) +
            Matrix(p + "projection_matrix", 3, 4, cam.P);
  }
  return text;
}

TEST(LoadCameraFile, ReadsRosStereoFiles) {
  const testing::TempDir dir;
  const std::string rectified = dir / "rectified.yaml";
  testing::WriteText(rectified, RosFile(RectifiedCalibration()));
  const StereoSetup a = LoadCameraFile(rectified, 0.0);
  EXPECT_FALSE(a.rectification.has_value());
  EXPECT_EQ(a.camera.fx, 803.1);
  EXPECT_NEAR(a.camera.baseline_m, kBaselineM, 1e-12);

  const std::string raw = dir / "raw.yaml";
  testing::WriteText(raw, RosFile(RawCalibration()));
  const StereoSetup b = LoadCameraFile(raw, 0.0);
  ASSERT_TRUE(b.rectification.has_value());
  EXPECT_EQ(b.rectification->raw_size, kSize);

  config::RosStereoCalibration bad = RawCalibration();
  bad.right.P[7] = 3.0;
  const std::string vertical = dir / "vertical.yaml";
  testing::WriteText(vertical, RosFile(bad));
  try {
    LoadCameraFile(vertical, 0.0);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), vertical);
    EXPECT_EQ(e.location(), "right camera");
  }
}

}  // namespace
}  // namespace furrow::datasets::detail
