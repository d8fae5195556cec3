#include "furrow/config/camera_files.hpp"

#include <algorithm>
#include <set>

#include "furrow/core/atomic_file.hpp"
#include "furrow/core/errors.hpp"
#include "yaml_util.hpp"

namespace furrow::config {
namespace {

constexpr const char* kRectified = "rectified_stereo";
constexpr const char* kRaw = "raw_stereo";
constexpr const char* kRos = "ros_stereo";

/// Reads the keys of one YAML mapping; every error names the file and the full key.
class MapReader {
 public:
  MapReader(YAML::Node map, std::string file, std::string prefix)
      : map_(std::move(map)), file_(std::move(file)), prefix_(std::move(prefix)) {}

  [[noreturn]] void Fail(const std::string& key, const std::string& reason) const {
    throw InputError(file_, "key " + Full(key), reason);
  }

  /// Rejects keys not in `allowed` (with a suggestion) and keys given twice.
  void AllowOnly(const std::vector<std::string>& allowed) const {
    std::set<std::string> seen;
    for (const auto& kv : map_) {
      const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : "?";
      if (!seen.insert(key).second) Fail(key, "given twice");
      bool known = false;
      for (const std::string& a : allowed)
        known = known || a == key;
      if (!known) {
        std::vector<std::string> full;
        for (const std::string& a : allowed)
          full.push_back(Full(a));
        Fail(key, "unknown key" + detail::DidYouMean(Full(key), full));
      }
    }
  }

  bool Has(const std::string& key) const { return map_[key].IsDefined(); }

  YAML::Node Get(const std::string& key) const {
    const YAML::Node node = map_[key];
    if (!node.IsDefined()) Fail(key, "missing");
    return node;
  }

  MapReader Map(const std::string& key) const {
    const YAML::Node node = Get(key);
    if (!node.IsMap()) Fail(key, "expected a mapping, got " + detail::Describe(node));
    return MapReader(node, file_, Full(key));
  }

  double Double(const std::string& key) const {
    double v = 0.0;
    Check(key, detail::ReadDouble(Get(key), &v));
    return v;
  }

  int Int(const std::string& key) const {
    int v = 0;
    Check(key, detail::ReadInt(Get(key), &v));
    return v;
  }

  std::string String(const std::string& key) const {
    std::string v;
    Check(key, detail::ReadString(Get(key), &v));
    return v;
  }

  std::vector<double> Doubles(const std::string& key, const std::vector<std::size_t>& sizes) const {
    std::vector<double> v;
    Check(key, detail::ReadDoubles(Get(key), sizes, &v));
    return v;
  }

  std::vector<int> Ints(const std::string& key, std::size_t size) const {
    const YAML::Node node = Get(key);
    if (!node.IsSequence() || node.size() != size) {
      Fail(key, "expected a list of " + std::to_string(size) + " integers");
    }
    std::vector<int> v(size);
    for (std::size_t i = 0; i < size; ++i)
      Check(key, detail::ReadInt(node[i], &v[i]));
    return v;
  }

  const std::string& file() const { return file_; }

 private:
  std::string Full(const std::string& key) const {
    return prefix_.empty() ? key : prefix_ + "." + key;
  }
  void Check(const std::string& key, const std::string& reason) const {
    if (!reason.empty()) Fail(key, reason);
  }

  YAML::Node map_;
  std::string file_, prefix_;
};

/// A calibration file's YAML. OpenCV's "%YAML:1.0" first line is not YAML: it is blanked, keeping
/// line numbers.
YAML::Node ParseCalibrationYaml(const std::string& path) {
  std::string text = detail::ReadTextFile(path);
  if (text.rfind("%YAML", 0) == 0) text.erase(0, text.find('\n'));
  return detail::ParseYaml(text, path);
}

/// The `camera` mapping of a furrow camera file (the only top-level key).
MapReader CameraMapOf(const YAML::Node& root, const std::string& path) {
  if (!root.IsMap()) {
    throw InputError(path, "",
                     "expected a mapping with a `camera` key, got " + detail::Describe(root));
  }
  const MapReader top(root, path, "");
  top.AllowOnly({"camera"});
  return top.Map("camera");
}

MapReader LoadCameraMap(const std::string& path) {
  return CameraMapOf(ParseCalibrationYaml(path), path);
}

bool IsRosStereo(const YAML::Node& root) {
  return root.IsMap() && !root["camera"].IsDefined() && root["left_camera_matrix"].IsDefined();
}

std::string ReadModel(const MapReader& camera) {
  const std::string model = camera.String("model");
  if (model != kRectified && model != kRaw) {
    camera.Fail("model",
                "unknown camera model " + model + detail::DidYouMean(model, {kRectified, kRaw}));
  }
  return model;
}

void RequireModel(const MapReader& camera, const std::string& expected) {
  const std::string model = ReadModel(camera);
  if (model != expected) {
    camera.Fail("model", "this is a " + model + " camera file, expected " + expected);
  }
}

/// "" when T is a rigid transform (orthonormal rotation, last row 0 0 0 1), else the reason.
std::string RigidReason(const Eigen::Matrix4d& T) {
  if (T.row(3) != Eigen::RowVector4d(0.0, 0.0, 0.0, 1.0)) return "last row must be 0 0 0 1";
  const Eigen::Matrix3d R = T.topLeftCorner<3, 3>();
  const double off = (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  if (!(off < 1e-6) || !(R.determinant() > 0.0)) return "rotation block is not a rotation";
  return "";
}

Pose ReadRigid(const MapReader& map, const std::string& key) {
  const std::vector<double> data = map.Doubles(key, {16});
  const Eigen::Matrix4d T =
      Eigen::Map<const Eigen::Matrix<double, 4, 4, Eigen::RowMajor>>(data.data());
  const std::string reason = RigidReason(T);
  if (!reason.empty()) map.Fail(key, reason);
  return Pose::FromMatrix4(T);
}

PinholeCamera ReadPinhole(const MapReader& map, const std::vector<double>& k,
                          const std::string& intrinsics_key, std::vector<double> distortion) {
  if (!(k[0] > 0.0) || !(k[1] > 0.0)) map.Fail(intrinsics_key, "focal lengths must be positive");
  PinholeCamera cam;
  cam.fu = k[0];
  cam.fv = k[1];
  cam.cu = k[2];
  cam.cv = k[3];
  cam.distortion = std::move(distortion);
  return cam;
}

PinholeCamera ReadRigCamera(const MapReader& camera, const std::string& key) {
  const MapReader m = camera.Map(key);
  m.AllowOnly({"intrinsics", "distortion"});
  return ReadPinhole(m, m.Doubles("intrinsics", {4}), "intrinsics",
                     m.Doubles("distortion", {4, 5}));
}

void ReadSize(const MapReader& map, const std::string& w, const std::string& h, int* width,
              int* height) {
  *width = map.Int(w);
  *height = map.Int(h);
  if (*width <= 0) map.Fail(w, "image size must be positive");
  if (*height <= 0) map.Fail(h, "image size must be positive");
}

/// The keys of one camera in a ROS stereo file, after its left_ / right_ prefix.
const std::vector<std::string> kRosCameraKeys = {"camera_matrix",        "distortion_coefficients",
                                                 "rectification_matrix", "projection_matrix",
                                                 "distortion_model",     "camera_name"};

/// Rejects keys given twice and left_* / right_* keys that are no camera key (misspellings);
/// other keys (camera_name, ...) are ignored.
void RejectUnknownCameraKeys(const YAML::Node& root, const MapReader& top) {
  std::vector<std::string> known;
  for (const std::string prefix : {"left_", "right_"}) {
    for (const std::string& key : kRosCameraKeys)
      known.push_back(prefix + key);
  }
  std::set<std::string> seen;
  for (const auto& kv : root) {
    const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : "?";
    if (!seen.insert(key).second) top.Fail(key, "given twice");
    const bool prefixed = key.rfind("left_", 0) == 0 || key.rfind("right_", 0) == 0;
    if (prefixed && std::find(known.begin(), known.end(), key) == known.end()) {
      top.Fail(key, "unknown key" + detail::DidYouMean(key, known));
    }
  }
}

/// A {rows, cols, data} matrix (OpenCV's !!opencv-matrix adds dt), row-major: rows x cols, or a
/// row or column vector of any length when rows is 0.
std::vector<double> ReadRosMatrix(const MapReader& top, const std::string& key, int rows,
                                  int cols) {
  const MapReader m = top.Map(key);
  m.AllowOnly({"rows", "cols", "dt", "data"});
  if (m.Has("dt")) m.String("dt");  // OpenCV's element type; the numbers are read as doubles
  const int r = m.Int("rows"), c = m.Int("cols");
  const std::string got = ", got " + std::to_string(r) + "x" + std::to_string(c);
  if (rows == 0 && (r < 0 || c < 0 || (r != 1 && c != 1))) {
    top.Fail(key, "expected a row or column vector" + got);
  }
  if (rows != 0 && (r != rows || c != cols)) {
    top.Fail(key,
             "expected a " + std::to_string(rows) + "x" + std::to_string(cols) + " matrix" + got);
  }
  return m.Doubles("data", {static_cast<std::size_t>(r) * static_cast<std::size_t>(c)});
}

RosCameraCalibration ReadRosCamera(const MapReader& top, const std::string& side, int width,
                                   int height) {
  const std::string p = side + "_";
  RosCameraCalibration cam;
  cam.width = width;
  cam.height = height;
  if (top.Has(p + "distortion_model")) cam.distortion_model = top.String(p + "distortion_model");
  cam.K = ReadRosMatrix(top, p + "camera_matrix", 3, 3);
  cam.D = ReadRosMatrix(top, p + "distortion_coefficients", 0, 0);
  cam.R = ReadRosMatrix(top, p + "rectification_matrix", 3, 3);
  cam.P = ReadRosMatrix(top, p + "projection_matrix", 3, 4);
  return cam;
}

}  // namespace

StereoCamera LoadRectifiedCamera(const std::string& path) {
  const MapReader cam = LoadCameraMap(path);
  RequireModel(cam, kRectified);
  cam.AllowOnly({"model", "width", "height", "fx", "fy", "cx", "cy", "baseline_m", "bf"});
  StereoCamera c;
  c.width = cam.Int("width");
  c.height = cam.Int("height");
  c.fx = cam.Double("fx");
  c.fy = cam.Double("fy");
  c.cx = cam.Double("cx");
  c.cy = cam.Double("cy");
  const bool has_baseline = cam.Has("baseline_m");
  if (has_baseline == cam.Has("bf")) {
    cam.Fail("baseline_m", has_baseline ? "give baseline_m or bf, not both"
                                        : "missing (or give bf = fx * baseline)");
  }
  if (has_baseline) {
    c.baseline_m = cam.Double("baseline_m");
  } else {
    const double bf = cam.Double("bf");
    c.baseline_m = c.fx > 0.0 ? bf / c.fx : 0.0;
  }
  const std::string reason = c.Validate();
  if (!reason.empty()) throw InputError(path, "", reason);
  return c;
}

RawStereoRig LoadRawStereoRig(const std::string& path) {
  const MapReader cam = LoadCameraMap(path);
  RequireModel(cam, kRaw);
  cam.AllowOnly({"model", "width", "height", "left", "right", "T_left_right"});
  RawStereoRig rig;
  ReadSize(cam, "width", "height", &rig.width, &rig.height);
  rig.left = ReadRigCamera(cam, "left");
  rig.right = ReadRigCamera(cam, "right");
  rig.T_left_right = ReadRigid(cam, "T_left_right");
  if (!(rig.T_left_right.translation().norm() > 0.0)) {
    cam.Fail("T_left_right", "the baseline (translation) must be non-zero");
  }
  return rig;
}

RosStereoCalibration LoadRosStereoCalibration(const std::string& path) {
  const YAML::Node root = ParseCalibrationYaml(path);
  if (!root.IsMap()) {
    throw InputError(path, "",
                     "expected a mapping (ROS stereo calibration), got " + detail::Describe(root));
  }
  const MapReader top(root, path, "");
  RejectUnknownCameraKeys(root, top);
  int width = 0, height = 0;
  ReadSize(top, "image_width", "image_height", &width, &height);
  RosStereoCalibration calib;
  calib.left = ReadRosCamera(top, "left", width, height);
  calib.right = ReadRosCamera(top, "right", width, height);
  return calib;
}

std::string CameraFileModel(const std::string& path) {
  const YAML::Node root = ParseCalibrationYaml(path);
  if (IsRosStereo(root)) return kRos;
  return ReadModel(CameraMapOf(root, path));
}

void WriteRectifiedCamera(const std::string& path, const StereoCamera& camera) {
  const std::string reason = camera.Validate();
  FURROW_CHECK(reason.empty(), "WriteRectifiedCamera with an invalid camera: " + reason);
  using detail::FormatDouble;
  const std::string text =
      "# furrow rectified stereo camera: pinhole left camera (pixels), baseline (metres).\n"
      "camera:\n"
      "  model: " +
      std::string(kRectified) + "\n" + "  width: " + std::to_string(camera.width) + "\n" +
      "  height: " + std::to_string(camera.height) + "\n" + "  fx: " + FormatDouble(camera.fx) +
      "\n" + "  fy: " + FormatDouble(camera.fy) + "\n" + "  cx: " + FormatDouble(camera.cx) + "\n" +
      "  cy: " + FormatDouble(camera.cy) + "\n" +
      "  baseline_m: " + FormatDouble(camera.baseline_m) + "\n";
  WriteFileAtomic(path, text);
}

PinholeCamera LoadEurocSensor(const std::string& path, int* width, int* height, Pose* T_B_S) {
  const YAML::Node root = ParseCalibrationYaml(path);
  if (!root.IsMap())
    throw InputError(path, "", "expected a mapping, got " + detail::Describe(root));
  const MapReader sensor(root, path, "");
  if (sensor.String("camera_model") != "pinhole") {
    sensor.Fail("camera_model", "only pinhole cameras are supported");
  }
  if (sensor.String("distortion_model") != "radial-tangential") {
    sensor.Fail("distortion_model", "only radial-tangential distortion is supported");
  }
  const std::vector<int> resolution = sensor.Ints("resolution", 2);
  if (resolution[0] <= 0 || resolution[1] <= 0) {
    sensor.Fail("resolution", "image size must be positive");
  }
  const PinholeCamera cam = ReadPinhole(sensor, sensor.Doubles("intrinsics", {4}), "intrinsics",
                                        sensor.Doubles("distortion_coefficients", {4, 5}));
  const MapReader t_bs = sensor.Map("T_BS");
  if (t_bs.Int("rows") != 4) t_bs.Fail("rows", "expected 4");
  if (t_bs.Int("cols") != 4) t_bs.Fail("cols", "expected 4");
  const Pose pose = ReadRigid(t_bs, "data");
  if (width != nullptr) *width = resolution[0];
  if (height != nullptr) *height = resolution[1];
  if (T_B_S != nullptr) *T_B_S = pose;
  return cam;
}

RawStereoRig LoadEurocRig(const std::string& cam0_sensor_yaml,
                          const std::string& cam1_sensor_yaml) {
  RawStereoRig rig;
  Pose T_B_left, T_B_right;
  int width1 = 0, height1 = 0;
  rig.left = LoadEurocSensor(cam0_sensor_yaml, &rig.width, &rig.height, &T_B_left);
  rig.right = LoadEurocSensor(cam1_sensor_yaml, &width1, &height1, &T_B_right);
  if (width1 != rig.width || height1 != rig.height) {
    throw InputError(cam1_sensor_yaml, "key resolution",
                     "differs from the left camera's " + std::to_string(rig.width) + "x" +
                         std::to_string(rig.height));
  }
  rig.T_left_right = T_B_left.Inverse() * T_B_right;
  return rig;
}

}  // namespace furrow::config
