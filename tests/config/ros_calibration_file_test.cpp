// ROS stereo calibration files (FieldSAFE's layout, also as OpenCV writes it): read, and every
// malformed variant fails naming the file and the key.
#include <gtest/gtest.h>

#include <string>

#include "furrow/config/camera_files.hpp"
#include "furrow/core/errors.hpp"
#include "support/temp_dir.hpp"

namespace furrow::config {
namespace {

/// A furrow rectified camera file without its baseline.
const std::string kFurrowCamera =
    "camera:\n  model: rectified_stereo\n  width: 640\n  height: 480\n  fx: 500\n  fy: 500\n"
    "  cx: 319.5\n  cy: 239.5\n";

/// A {rows, cols, data} matrix entry of a ROS stereo file.
std::string RosMatrix(const std::string& key, int rows, int cols, const std::string& data) {
  return key + ":\n  rows: " + std::to_string(rows) + "\n  cols: " + std::to_string(cols) +
         "\n  data: [" + data + "]\n";
}

/// FieldSAFE-like: 1024x544, already rectified (zero D, identity R, P = K), baseline 0.21 m.
const std::string kRos =
    "image_width: 1024\nimage_height: 544\ncamera_name: multisense_s21\n" +
    RosMatrix("left_camera_matrix", 3, 3, "803.1, 0, 512.3, 0, 803.1, 270.8, 0, 0, 1") +
    "left_distortion_model: plumb_bob\n" +
    RosMatrix("left_distortion_coefficients", 1, 5, "0, 0, 0, 0, 0") +
    RosMatrix("left_rectification_matrix", 3, 3, "1, 0, 0, 0, 1, 0, 0, 0, 1") +
    RosMatrix("left_projection_matrix", 3, 4,
              "803.1, 0, 512.3, 0, 0, 803.1, 270.8, 0, 0, 0, 1, 0") +
    RosMatrix("right_camera_matrix", 3, 3, "803.1, 0, 512.3, 0, 803.1, 270.8, 0, 0, 1") +
    "right_distortion_model: plumb_bob\n" +
    RosMatrix("right_distortion_coefficients", 1, 5, "0, 0, 0, 0, 0") +
    RosMatrix("right_rectification_matrix", 3, 3, "1, 0, 0, 0, 1, 0, 0, 0, 1") +
    RosMatrix("right_projection_matrix", 3, 4,
              "803.1, 0, 512.3, -168.651, 0, 803.1, 270.8, 0, 0, 0, 1, 0");

/// The InputError of LoadRosStereoCalibration on `text`; checks that what() names the file and
/// `location` and that the location is `location`.
InputError RosError(const testing::TempDir& dir, const std::string& text,
                    const std::string& location) {
  const std::string path = dir.Write("fs_stereo_parameters.yaml", text);
  try {
    LoadRosStereoCalibration(path);
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.location(), location) << e.what();
    const std::string named = location.empty() ? path + ": " : path + ":" + location + ": ";
    EXPECT_EQ(std::string(e.what()).rfind(named, 0), 0u) << e.what();
    return e;
  }
  ADD_FAILURE() << "no InputError for:\n" << text;
  return InputError(path, "", "none");
}

/// kRos with the first `from` replaced by `to`.
std::string RosWith(const std::string& from, const std::string& to) {
  std::string text = kRos;
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return at == std::string::npos ? text : text.replace(at, from.size(), to);
}

TEST(RosStereoCalibration, ReadsTheFieldsafeLayout) {
  const testing::TempDir dir;
  const std::string path = dir.Write("fs_stereo_parameters.yaml", kRos);
  EXPECT_EQ(CameraFileModel(path), "ros_stereo");
  const RosStereoCalibration c = LoadRosStereoCalibration(path);
  for (const RosCameraCalibration* cam : {&c.left, &c.right}) {
    EXPECT_EQ(cam->width, 1024);
    EXPECT_EQ(cam->height, 544);
    EXPECT_EQ(cam->distortion_model, "plumb_bob");
    EXPECT_EQ(cam->K, (std::vector<double>{803.1, 0, 512.3, 0, 803.1, 270.8, 0, 0, 1}));
    EXPECT_EQ(cam->D, std::vector<double>(5, 0.0));
    EXPECT_EQ(cam->R, (std::vector<double>{1, 0, 0, 0, 1, 0, 0, 0, 1}));
    ASSERT_EQ(cam->P.size(), 12u);
  }
  EXPECT_EQ(c.left.P[3], 0.0);
  EXPECT_EQ(c.right.P[3], -168.651);
  EXPECT_NEAR(-c.right.P[3] / c.right.P[0], 0.21, 1e-12);
  EXPECT_EQ(c.right.P[6], 270.8);
}

TEST(RosStereoCalibration, ReadsOpenCvYamlWithMatrixTags) {
  const testing::TempDir dir;
  const std::string path =
      dir.Write("stereo.yml",
                "%YAML:1.0\n---\nimage_width: 1024\nimage_height: 544\n"
                "left_camera_matrix: !!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: d\n"
                "   data: [ 8.0050000000000000e+02, 0., 5.1000000000000000e+02, 0.,\n"
                "       8.0200000000000000e+02, 2.7000000000000000e+02, 0., 0., 1. ]\n"
                "left_distortion_coefficients: !!opencv-matrix\n   rows: 5\n   cols: 1\n   dt: d\n"
                "   data: [ -1.0e-01, 2.0e-02, 1.0e-03, -5.0e-04, 0. ]\n"
                "left_rectification_matrix: !!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: d\n"
                "   data: [ 1., 0., 0., 0., 1., 0., 0., 0., 1. ]\n"
                "left_projection_matrix: !!opencv-matrix\n   rows: 3\n   cols: 4\n   dt: d\n"
                "   data: [ 780., 0., 500., 0., 0., 780., 260., 0., 0., 0., 1., 0. ]\n"
                "right_camera_matrix: !!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: d\n"
                "   data: [ 801., 0., 511., 0., 803., 271., 0., 0., 1. ]\n"
                "right_distortion_model: rational_polynomial\n"
                "right_distortion_coefficients: !!opencv-matrix\n   rows: 1\n   cols: 8\n   dt: f\n"
                "   data: [ -0.1, 0.02, 0.001, 0.0, 0.0, 0.0, 0.0, 0.0 ]\n"
                "right_rectification_matrix: !!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: d\n"
                "   data: [ 1., 0., 0., 0., 1., 0., 0., 0., 1. ]\n"
                "right_projection_matrix: !!opencv-matrix\n   rows: 3\n   cols: 4\n   dt: d\n"
                "   data: [ 780., 0., 500., -163.8, 0., 780., 260., 0., 0., 0., 1., 0. ]\n");
  EXPECT_EQ(CameraFileModel(path), "ros_stereo");
  const RosStereoCalibration c = LoadRosStereoCalibration(path);
  EXPECT_EQ(c.left.distortion_model, "");
  EXPECT_EQ(c.left.K[0], 800.5);
  EXPECT_EQ(c.left.K[4], 802.0);
  EXPECT_EQ(c.left.D, (std::vector<double>{-0.1, 0.02, 0.001, -0.0005, 0.0}));
  EXPECT_EQ(c.right.distortion_model, "rational_polynomial");
  EXPECT_EQ(c.right.D.size(), 8u);
  EXPECT_EQ(c.right.P[3], -163.8);
  EXPECT_EQ(c.right.width, 1024);
}

TEST(RosStereoCalibration, AnEmptyDistortionVectorIsAllowed) {
  const testing::TempDir dir;
  const std::string text = RosWith(RosMatrix("left_distortion_coefficients", 1, 5, "0, 0, 0, 0, 0"),
                                   RosMatrix("left_distortion_coefficients", 1, 0, ""));
  EXPECT_TRUE(LoadRosStereoCalibration(dir.Write("c.yaml", text)).left.D.empty());
}

TEST(RosStereoCalibration, MalformedFilesNameTheFileAndKey) {
  const testing::TempDir dir;
  std::string text = kRos;
  text.erase(text.find("right_projection_matrix"));
  EXPECT_EQ(RosError(dir, text, "key right_projection_matrix").reason(), "missing");

  EXPECT_EQ(RosError(dir,
                     RosWith("803.1, 0, 512.3, 0, 803.1, 270.8, 0, 0, 1",
                             "803.1, 0, 512.3, 0, 803.1, 270.8, 0, 0"),
                     "key left_camera_matrix.data")
                .reason(),
            "expected a list of 9 numbers, got 8");

  EXPECT_EQ(RosError(dir,
                     RosWith(RosMatrix("left_projection_matrix", 3, 4,
                                       "803.1, 0, 512.3, 0, 0, 803.1, 270.8, 0, 0, 0, 1, 0"),
                             RosMatrix("left_projection_matrix", 3, 3,
                                       "803.1, 0, 512.3, 0, 803.1, 270.8, 0, 0, 1")),
                     "key left_projection_matrix")
                .reason(),
            "expected a 3x4 matrix, got 3x3");

  EXPECT_EQ(RosError(dir,
                     RosWith(RosMatrix("right_distortion_coefficients", 1, 5, "0, 0, 0, 0, 0"),
                             RosMatrix("right_distortion_coefficients", 2, 3, "0, 0, 0, 0, 0, 0")),
                     "key right_distortion_coefficients")
                .reason(),
            "expected a row or column vector, got 2x3");

  text = kRos;
  text.replace(text.rfind("1, 0, 0, 0, 1, 0, 0, 0, 1"), 1, ".nan");
  EXPECT_EQ(RosError(dir, text, "key right_rectification_matrix.data").reason(),
            "element 0: expected a finite number, got .nan");

  EXPECT_EQ(
      RosError(dir, RosWith("image_width: 1024", "image_width: 0"), "key image_width").reason(),
      "image size must be positive");
  EXPECT_EQ(RosError(dir, RosWith("image_height: 544", "image_height: -544"), "key image_height")
                .reason(),
            "image size must be positive");

  EXPECT_EQ(RosError(dir, RosWith("right_distortion_model", "right_distorsion_model"),
                     "key right_distorsion_model")
                .reason(),
            "unknown key (did you mean right_distortion_model?)");
  EXPECT_EQ(RosError(dir, RosWith("  cols: 3\n", "  colls: 3\n"), "key left_camera_matrix.colls")
                .reason(),
            "unknown key (did you mean left_camera_matrix.cols?)");
  EXPECT_EQ(
      RosError(dir,
               RosWith("left_distortion_model: plumb_bob", "left_distortion_model: [plumb_bob]"),
               "key left_distortion_model")
          .reason(),
      "expected a string, got a list");
  RosError(dir, "- 1\n", "");
}

TEST(RosStereoCalibration, OnlyFilesWithoutACameraKeyAreRos) {
  const testing::TempDir dir;
  // A furrow file with a stray left_camera_matrix key stays a furrow file (and is rejected).
  const std::string path =
      dir.Write("c.yaml", kFurrowCamera + "  baseline_m: 0.1\n" +
                              RosMatrix("left_camera_matrix", 3, 3, "1, 0, 0, 0, 1, 0, 0, 0, 1"));
  EXPECT_THROW(CameraFileModel(path), InputError);
  EXPECT_THROW(LoadRectifiedCamera(path), InputError);
  // Without left_camera_matrix a mapping is read as a furrow camera file.
  EXPECT_THROW(CameraFileModel(dir.Write("d.yaml", "image_width: 1024\n")), InputError);
}

}  // namespace
}  // namespace furrow::config
