// Camera files: every shipped file in config/cameras loads and validates; broken files fail with
// the file and key named; WriteRectifiedCamera round-trips exactly; EuRoC sensor.yaml reading.
// The ROS stereo calibration is in ros_calibration_file_test.cpp.
#include "furrow/config/camera_files.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <set>
#include <string>

#include "furrow/core/errors.hpp"
#include "support/temp_dir.hpp"

namespace furrow::config {
namespace {

namespace fs = std::filesystem;

std::string SourcePath(const std::string& relative) {
  const char* root = std::getenv("FURROW_SOURCE_DIR");
  return (root != nullptr && *root != '\0') ? std::string(root) + "/" + relative : relative;
}

std::string Camera(const std::string& name) {
  return SourcePath("config/cameras/" + name);
}

const char* kEurocData = "../shared/data/stereo/euroc_micro_V101/mav0";

/// The InputError thrown by LoadRectifiedCamera on `text`.
InputError RectifiedError(const testing::TempDir& dir, const std::string& text) {
  const std::string path = dir.Write("calib.yaml", text);
  try {
    LoadRectifiedCamera(path);
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path);
    return e;
  }
  ADD_FAILURE() << "no InputError for:\n" << text;
  return InputError(path, "", "none");
}

InputError RigError(const testing::TempDir& dir, const std::string& text) {
  const std::string path = dir.Write("rig.yaml", text);
  try {
    LoadRawStereoRig(path);
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path);
    return e;
  }
  ADD_FAILURE() << "no InputError for:\n" << text;
  return InputError(path, "", "none");
}

const std::string kGood =
    "camera:\n  model: rectified_stereo\n  width: 640\n  height: 480\n  fx: 500\n  fy: 500\n"
    "  cx: 319.5\n  cy: 239.5\n";

const std::string kRig =
    "camera:\n  model: raw_stereo\n  width: 752\n  height: 480\n"
    "  left: {intrinsics: [450, 450, 370, 250], distortion: [-0.28, 0.07, 0.0002, 0.00002]}\n"
    "  right: {intrinsics: [451, 451, 371, 251], distortion: [-0.28, 0.07, 0.0, 0.0, 0.01]}\n";

const std::string kRigPose =
    "  T_left_right: [1, 0, 0, 0.11, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]\n";

TEST(CameraFiles, EveryShippedFileLoadsAndValidates) {
  const std::set<std::string> expected = {"kitti_00-02.yaml", "kitti_03.yaml", "kitti_04-12.yaml",
                                          "fieldsafe.yaml",   "euroc.yaml",    "furrow_sim.yaml"};
  std::set<std::string> found;
  for (const auto& entry : fs::directory_iterator(Camera(""))) {
    const std::string path = entry.path().string();
    SCOPED_TRACE(path);
    found.insert(entry.path().filename().string());
    const std::string model = CameraFileModel(path);
    if (model == "rectified_stereo") {
      EXPECT_EQ(LoadRectifiedCamera(path).Validate(), "");
    } else {
      EXPECT_EQ(model, "raw_stereo");
      const RawStereoRig rig = LoadRawStereoRig(path);
      EXPECT_GT(rig.T_left_right.translation().norm(), 0.0);
    }
  }
  for (const std::string& name : expected)
    EXPECT_EQ(found.count(name), 1u) << name;
}

TEST(CameraFiles, KittiFiles) {
  for (const std::string name : {"kitti_00-02.yaml", "kitti_03.yaml", "kitti_04-12.yaml"}) {
    SCOPED_TRACE(name);
    EXPECT_NEAR(LoadRectifiedCamera(Camera(name)).baseline_m, 0.5372, 2e-4);
  }
  const StereoCamera c = LoadRectifiedCamera(Camera("kitti_00-02.yaml"));
  EXPECT_EQ(c.width, 1241);
  EXPECT_EQ(c.height, 376);
  EXPECT_EQ(c.fx, 718.856);
  EXPECT_EQ(c.fy, 718.856);
  EXPECT_EQ(c.cx, 607.1928);
  EXPECT_EQ(c.cy, 185.2157);
  EXPECT_EQ(c.Bf(), 386.1448);  // the number in KITTI's calib.txt, recovered exactly
  EXPECT_EQ(LoadRectifiedCamera(Camera("kitti_03.yaml")).baseline_m, 387.5744 / 721.5377);
  EXPECT_EQ(LoadRectifiedCamera(Camera("kitti_04-12.yaml")).baseline_m, 379.8145 / 707.0912);
}

TEST(CameraFiles, FieldsafeAndSimulatorFiles) {
  const StereoCamera f = LoadRectifiedCamera(Camera("fieldsafe.yaml"));
  EXPECT_NEAR(f.baseline_m, 0.20963, 1e-5);
  EXPECT_EQ(f.baseline_m, 121.7224 / 580.6427);
  EXPECT_EQ(f.width, 1024);
  EXPECT_EQ(f.height, 544);
  const StereoCamera s = LoadRectifiedCamera(Camera("furrow_sim.yaml"));
  EXPECT_EQ(s.fx, 580.64);
  EXPECT_EQ(s.cx, 511.5);
  EXPECT_EQ(s.cy, 271.5);
  EXPECT_EQ(s.baseline_m, 0.2096);
}

TEST(CameraFiles, EurocRig) {
  const RawStereoRig rig = LoadRawStereoRig(Camera("euroc.yaml"));
  EXPECT_EQ(rig.width, 752);
  EXPECT_EQ(rig.height, 480);
  EXPECT_EQ(rig.left.fu, 458.654);
  EXPECT_EQ(rig.right.cv, 255.238);
  EXPECT_EQ(rig.left.distortion,
            (std::vector<double>{-0.28340811, 0.07395907, 0.00019359, 1.76187114e-05}));
  EXPECT_EQ(rig.right.distortion,
            (std::vector<double>{-0.28368365, 0.07451284, -0.00010473, -3.55590700e-05}));
  EXPECT_NEAR(rig.T_left_right.translation().norm(), 0.110078, 1e-6);
  EXPECT_NEAR(rig.T_left_right.translation().x(), 0.110074, 1e-6);  // right camera is at +x
}

TEST(CameraFiles, EurocRigMatchesTheDatasetSensorFiles) {
  const std::string dir = kEurocData;
  if (!fs::exists(dir + "/cam1/sensor.yaml")) GTEST_SKIP() << dir << " not present";
  const RawStereoRig data = LoadEurocRig(dir + "/cam0/sensor.yaml", dir + "/cam1/sensor.yaml");
  const RawStereoRig shipped = LoadRawStereoRig(Camera("euroc.yaml"));
  EXPECT_EQ(data.width, shipped.width);
  EXPECT_EQ(data.left.fu, shipped.left.fu);
  EXPECT_EQ(data.right.distortion, shipped.right.distortion);
  EXPECT_LT((data.T_left_right.Matrix4() - shipped.T_left_right.Matrix4()).cwiseAbs().maxCoeff(),
            1e-12);
}

TEST(EurocSensor, ReadsTheDatasetFile) {
  const std::string path = std::string(kEurocData) + "/cam0/sensor.yaml";
  if (!fs::exists(path)) GTEST_SKIP() << path << " not present";
  int width = 0, height = 0;
  Pose T_B_S;
  const PinholeCamera cam = LoadEurocSensor(path, &width, &height, &T_B_S);
  EXPECT_EQ(width, 752);
  EXPECT_EQ(height, 480);
  EXPECT_EQ(cam.fu, 458.654);
  EXPECT_EQ(cam.distortion.size(), 4u);
  EXPECT_NEAR(
      (T_B_S.translation() - Eigen::Vector3d(-0.0216401454975, -0.064676986768, 0.00981073058949))
          .norm(),
      0.0, 1e-12);
}

TEST(EurocSensor, SkipsTheOpenCvDirectiveAndAcceptsNullOutputs) {
  const testing::TempDir dir;
  const std::string path = dir.Write(
      "sensor.yaml",
      "%YAML:1.0\nsensor_type: camera\nT_BS:\n  cols: 4\n  rows: 4\n"
      "  data: [1.0, 0.0, 0.0, 0.5, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0]\n"
      "rate_hz: 20\nresolution: [640, 480]\ncamera_model: pinhole\n"
      "intrinsics: [400, 401, 320, 240]\ndistortion_model: radial-tangential\n"
      "distortion_coefficients: [0.1, 0.01, 0.0, 0.0]\n");
  const PinholeCamera cam = LoadEurocSensor(path, nullptr, nullptr, nullptr);
  EXPECT_EQ(cam.fv, 401.0);
  Pose T_B_S;
  LoadEurocSensor(path, nullptr, nullptr, &T_B_S);
  EXPECT_EQ(T_B_S.translation().x(), 0.5);
}

TEST(EurocSensor, ErrorsNameTheKey) {
  const testing::TempDir dir;
  const std::string path = dir.Write(
      "sensor.yaml",
      "%YAML:1.0\nT_BS: {cols: 4, rows: 4, data: [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0]}\n"
      "resolution: [640, 480]\ncamera_model: pinhole\nintrinsics: [400, 401, 320, 240]\n"
      "distortion_model: radial-tangential\ndistortion_coefficients: [0.1, 0.01, 0.0, 0.0]\n");
  try {
    LoadEurocSensor(path, nullptr, nullptr, nullptr);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.location(), "key T_BS.data");
    EXPECT_EQ(e.reason(), "expected a list of 16 numbers, got 15");
  }
}

TEST(WriteRectifiedCamera, RoundTripsExactlyAndLeavesNoTemporaryFile) {
  const testing::TempDir dir;
  StereoCamera c;
  c.fx = 580.6427 + 1e-9;
  c.fy = 1.0 / 3.0 * 1000.0;
  c.cx = 0.1 + 0.2;
  c.cy = 271.5;
  c.baseline_m = 121.7224 / 580.6427;
  c.width = 1024;
  c.height = 544;
  const std::string path = dir.File("calib.yaml");
  WriteRectifiedCamera(path, c);
  const StereoCamera back = LoadRectifiedCamera(path);
  EXPECT_EQ(back.fx, c.fx);
  EXPECT_EQ(back.fy, c.fy);
  EXPECT_EQ(back.cx, c.cx);
  EXPECT_EQ(back.cy, c.cy);
  EXPECT_EQ(back.baseline_m, c.baseline_m);
  EXPECT_EQ(back.width, c.width);
  EXPECT_EQ(back.height, c.height);
  EXPECT_EQ(CameraFileModel(path), "rectified_stereo");
  std::size_t files = 0;
  for (const auto& entry : fs::directory_iterator(dir.File(""))) {
    (void)entry;
    ++files;
  }
  EXPECT_EQ(files, 1u);
  c.baseline_m = 0.0;
  EXPECT_THROW(WriteRectifiedCamera(path, c), InternalError);
}

TEST(RectifiedCamera, BfMayReplaceTheBaseline) {
  const testing::TempDir dir;
  const StereoCamera c = LoadRectifiedCamera(dir.Write("c.yaml", kGood + "  bf: 100\n"));
  EXPECT_EQ(c.baseline_m, 0.2);
  const InputError both = RectifiedError(dir, kGood + "  bf: 100\n  baseline_m: 0.2\n");
  EXPECT_EQ(both.reason(), "give baseline_m or bf, not both");
}

TEST(RectifiedCamera, ZeroBaselineFailsValidation) {
  const testing::TempDir dir;
  const InputError e = RectifiedError(dir, kGood + "  baseline_m: 0\n");
  EXPECT_EQ(e.location(), "");
  EXPECT_NE(e.reason().find("baseline must be positive"), std::string::npos) << e.reason();
}

TEST(RectifiedCamera, MissingKeyIsNamed) {
  const testing::TempDir dir;
  std::string text = kGood + "  baseline_m: 0.1\n";
  text.erase(text.find("  fx: 500\n"), 10);
  const InputError e = RectifiedError(dir, text);
  EXPECT_EQ(e.location(), "key camera.fx");
  EXPECT_EQ(e.reason(), "missing");
  EXPECT_EQ(RectifiedError(dir, kGood).location(), "key camera.baseline_m");
}

TEST(RectifiedCamera, NanIsNamed) {
  const testing::TempDir dir;
  std::string text = kGood + "  baseline_m: 0.1\n";
  text.replace(text.find("fx: 500"), 7, "fx: .nan");
  const InputError e = RectifiedError(dir, text);
  EXPECT_EQ(e.location(), "key camera.fx");
  EXPECT_EQ(e.reason(), "expected a finite number, got .nan");
}

TEST(RectifiedCamera, NotAMapping) {
  const testing::TempDir dir;
  EXPECT_EQ(RectifiedError(dir, "- 1\n- 2\n").location(), "");
  EXPECT_EQ(RectifiedError(dir, "").location(), "");
  const InputError e = RectifiedError(dir, "camera: 3\n");
  EXPECT_EQ(e.location(), "key camera");
  EXPECT_EQ(e.reason(), "expected a mapping, got 3");
}

TEST(RectifiedCamera, UnknownKeysSuggestTheClosest) {
  const testing::TempDir dir;
  InputError e = RectifiedError(dir, kGood + "  baseline: 0.1\n");
  EXPECT_EQ(e.location(), "key camera.baseline");
  EXPECT_EQ(e.reason(), "unknown key (did you mean camera.baseline_m?)");
  e = RectifiedError(dir, kGood + "  baseline_m: 0.1\nextra: 1\n");
  EXPECT_EQ(e.reason(), "unknown key (did you mean camera?)");
}

TEST(RectifiedCamera, ModelMustMatch) {
  const testing::TempDir dir;
  InputError e = RectifiedError(dir, kRig + kRigPose);
  EXPECT_EQ(e.location(), "key camera.model");
  EXPECT_EQ(e.reason(), "this is a raw_stereo camera file, expected rectified_stereo");
  std::string text = kGood + "  baseline_m: 0.1\n";
  text.replace(text.find("rectified_stereo"), 16, "rectified");
  e = RectifiedError(dir, text);
  EXPECT_EQ(e.reason(), "unknown camera model rectified (did you mean rectified_stereo?)");
}

TEST(RectifiedCamera, MissingFileAndSyntaxError) {
  EXPECT_THROW(LoadRectifiedCamera("/nonexistent/calib.yaml"), InputError);
  const testing::TempDir dir;
  const InputError e = RectifiedError(dir, "camera: {fx: [1, 2}\n");
  EXPECT_EQ(e.location(), "line 1");
}

TEST(RawStereoRig, LoadsAndChecks) {
  const testing::TempDir dir;
  const RawStereoRig rig = LoadRawStereoRig(dir.Write("rig.yaml", kRig + kRigPose));
  EXPECT_EQ(rig.right.distortion.size(), 5u);
  EXPECT_EQ(rig.T_left_right.translation().x(), 0.11);
  EXPECT_EQ(CameraFileModel(dir.File("rig.yaml")), "raw_stereo");

  std::string text = kRig + kRigPose;
  text.replace(text.find("0.0002, 0.00002"), 15, "0.0002");
  InputError e = RigError(dir, text);
  EXPECT_EQ(e.location(), "key camera.left.distortion");
  EXPECT_EQ(e.reason(), "expected a list of 4 or 5 numbers, got 3");

  e = RigError(dir, kRig + "  T_left_right: [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]\n");
  EXPECT_EQ(e.location(), "key camera.T_left_right");
  EXPECT_EQ(e.reason(), "the baseline (translation) must be non-zero");

  e = RigError(dir, kRig + "  T_left_right: [2, 0, 0, 0.1, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]\n");
  EXPECT_EQ(e.reason(), "rotation block is not a rotation");

  e = RigError(dir, kRig + "  T_left_right: [1, 0, 0, 0.1, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 1, 1]\n");
  EXPECT_EQ(e.reason(), "last row must be 0 0 0 1");

  text = kRig + kRigPose;
  text.replace(text.find("[450, 450"), 9, "[0, 450");
  EXPECT_EQ(RigError(dir, text).reason(), "focal lengths must be positive");

  EXPECT_EQ(RigError(dir, kRig).location(), "key camera.T_left_right");
}

}  // namespace
}  // namespace furrow::config
