// Camera calibration files (config/cameras/*.yaml, a furrow log's calib.yaml, EuRoC sensor.yaml).
// Two furrow layouts, both YAML with a single top-level `camera` mapping; unknown keys are errors.
//  - rectified (furrow log calib.yaml, KITTI, FieldSAFE): pinhole left camera + baseline, pixels
//    and metres:
//      camera: {model: rectified_stereo, width, height, fx, fy, cx, cy, baseline_m}
//    `bf` (fx * baseline, pixel-metres) may replace `baseline_m`; exactly one of them is given.
//  - raw stereo rig (EuRoC-like; apps/ rectifies it with OpenCV at load time):
//      camera: {model: raw_stereo, width, height,
//               left:  {intrinsics: [fu, fv, cu, cv], distortion: [k1, k2, p1, p2(, k3)]},
//               right: {...}, T_left_right: [16 numbers, row-major 4x4, last row 0 0 0 1]}
//    T_left_right maps points in the right camera frame to the left camera frame (metres).
// And the ROS stereo layout (FieldSAFE's fs_stereo_parameters.yaml: sensor_msgs/CameraInfo's K, D,
// R, P per camera as left_* / right_* matrices; see LoadRosStereoCalibration).
// Every reader throws InputError naming the file and, when known, the key ("key camera.fx").
#pragma once

#include <string>
#include <vector>

#include "furrow/core/pose.hpp"
#include "furrow/core/stereo_camera.hpp"

namespace furrow::config {

/// One unrectified pinhole camera with radial-tangential distortion.
struct PinholeCamera {
  double fu = 0, fv = 0, cu = 0, cv = 0;  ///< intrinsics, pixels
  std::vector<double> distortion;         ///< k1 k2 p1 p2 [k3], OpenCV order
};

/// A raw (unrectified) stereo rig.
struct RawStereoRig {
  int width = 0, height = 0;  ///< image size, pixels (both cameras)
  PinholeCamera left, right;
  Pose T_left_right;  ///< right camera in the left camera frame
};

/// Reads a rectified camera file and checks it with StereoCamera::Validate().
StereoCamera LoadRectifiedCamera(const std::string& path);
/// Reads a raw stereo rig file (model: raw_stereo). Checks positive focal lengths and size, 4 or
/// 5 distortion coefficients, a rigid T_left_right with a non-zero baseline.
RawStereoRig LoadRawStereoRig(const std::string& path);
/// One camera as sensor_msgs/CameraInfo describes it (also a camera_calibration_parsers YAML).
struct RosCameraCalibration {
  int width = 0, height = 0;  ///< image size, pixels
  /// "plumb_bob" (also when empty), "rational_polynomial" or "equidistant"
  std::string distortion_model;
  std::vector<double> K;  ///< 9, row-major intrinsics of the raw camera
  /// distortion: 0, 4, 5 or 8 (plumb_bob / rational_polynomial) or 4 (equidistant)
  std::vector<double> D;
  std::vector<double> R;  ///< 9, row-major rectification rotation (raw -> rectified)
  std::vector<double> P;  ///< 12, row-major 3x4 projection of the rectified camera
};
struct RosStereoCalibration {
  RosCameraCalibration left, right;
};
/// Reads a ROS-style stereo YAML: image_width, image_height, and for prefix left_/right_:
/// *_camera_matrix, *_distortion_coefficients, *_rectification_matrix, *_projection_matrix, each
/// {rows, cols, data} (OpenCV's "%YAML:1.0" first line and !!opencv-matrix tags with dt accepted),
/// optional *_distortion_model and *_camera_name. Errors name the file and key (InputError, like
/// the other readers): missing key, rows*cols != data size, wrong shape (K, R 3x3, P 3x4, D a row
/// or column), non-finite number, non-positive size. Other top-level keys are ignored
/// (camera_name...), except unknown left_* / right_* keys (misspellings). The distortion model
/// and coefficient count are checked where the calibration is used (apps' RectifyFromRos).
RosStereoCalibration LoadRosStereoCalibration(const std::string& path);
/// "rectified_stereo" or "raw_stereo" (the camera.model key of a camera file), or "ros_stereo"
/// for a ROS stereo file (a top-level mapping with left_camera_matrix and no camera key).
std::string CameraFileModel(const std::string& path);
/// Writes a rectified camera file (used by sim/ writers through apps/), atomically, in the layout
/// LoadRectifiedCamera reads, every number with enough digits to read back exactly.
/// The camera must be valid (StereoCamera::Validate()); an invalid one is a bug.
void WriteRectifiedCamera(const std::string& path, const StereoCamera& camera);
/// Reads one EuRoC sensor.yaml (pinhole, radial-tangential: intrinsics, distortion, resolution,
/// T_BS). Returns the camera; fills *width, *height and T_B_S (sensor in body frame) when the
/// pointers are not null. A leading `%YAML:1.0` directive line (OpenCV style) is skipped.
PinholeCamera LoadEurocSensor(const std::string& path, int* width, int* height, Pose* T_B_S);
/// The rig of two EuRoC sensor.yaml files (cam0 left, cam1 right):
/// T_left_right = T_B_cam0^-1 * T_B_cam1 (rotations projected to SO(3) by Pose first).
RawStereoRig LoadEurocRig(const std::string& cam0_sensor_yaml, const std::string& cam1_sensor_yaml);

}  // namespace furrow::config
