// Pieces shared by the dataset readers: the one Dataset implementation (frames as image files on
// disk, optionally rectified at load time), rectification of a raw stereo rig or of a ROS
// calibration with OpenCV, ground-truth loading and interpolation, and folder checks. Internal to
// furrow_apps.
#pragma once

#include <memory>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "furrow/config/camera_files.hpp"
#include "furrow/datasets/dataset.hpp"

namespace furrow::datasets::detail {

/// Undistortion + rectification of a raw stereo pair.
struct Rectification {
  cv::Size raw_size;               ///< size of the images on disk
  cv::Mat left_map1, left_map2;    ///< cv::remap maps of the left camera
  cv::Mat right_map1, right_map2;  ///< cv::remap maps of the right camera
  Pose T_c0_crect;                 ///< rectified left camera in the raw left camera (R1^T)
};

/// The rectified camera the frames are given in and, for raw images, how to get there.
struct StereoSetup {
  StereoCamera camera;
  std::optional<Rectification> rectification;
  /// Rectified left camera in the raw left camera; identity for already rectified images.
  Pose T_c0_crect() const { return rectification ? rectification->T_c0_crect : Pose(); }
};

/// One frame on disk.
struct FrameFiles {
  double t_s = 0.0;
  std::string left, right;  ///< image paths
};

/// Everything a reader found; MakeDataset turns it into a Dataset.
struct DatasetContents {
  std::string kind, path;
  std::vector<FrameFiles> frames;
  StereoSetup setup;
  std::optional<Trajectory> ground_truth;
  std::vector<std::string> warnings;
};

/// The Dataset of what a reader found (frames must not be empty: see RequireFrames).
std::unique_ptr<Dataset> MakeDataset(DatasetContents contents);
/// Throws InputError ("empty sequence") when there are no frames; where names the place looked.
void RequireFrames(const std::vector<FrameFiles>& frames, const std::string& where);
std::vector<double> StampsOf(const std::vector<FrameFiles>& frames);

/// Rectifies a raw rig (stereoRectify, CALIB_ZERO_DISPARITY, free scaling alpha); `file` and
/// `key` (of the extrinsics) name the calibration in errors (zero or vertical baseline, bad
/// distortion).
StereoSetup RectifyRig(const config::RawStereoRig& rig, double alpha, const std::string& file,
                       const std::string& key);
/// The rectified setup ROS calibration defines (K, D, R, P per camera, as in CameraInfo): the
/// rectified left camera is P_left's (fx, fy, cx, cy), baseline_m = -P_right(0,3) / P_right(0,0),
/// size the calibration's; remap maps from cv::initUndistortRectifyMap(K, D, R, P) (fisheye's for
/// equidistant) unless both cameras are already rectified (D all zero, R identity, P's left 3x3
/// equal to K), in which case there is no Rectification (images used as they are). A right P whose
/// cx differs from the left's is rectified with the left's cx (a shift of the right image), so
/// that disparities are fx * baseline / Z. T_c0_crect = R_left^T.
/// Errors (InputError(file, where, ...) with where = left_where or right_where): sizes that differ,
/// K not a pinhole matrix (last row not 0 0 1, fx or fy <= 0), R not a rotation (orthonormal within
/// 1e-6, det +1), P not [fx 0 cx tx; 0 fy cy ty; 0 0 1 0], P_left(0,3) or (1,3) != 0, baseline <= 0
/// or vertical (P_right(1,3) != 0), the two P not sharing fx, fy, cy (within 1e-6 relative),
/// unsupported distortion model or count; the result must pass RequireValidCamera.
/// `rectified_size` is the size of the rectified images (KITTI raw's S_rect); empty: the raw
/// size.
StereoSetup RectifyFromRos(const config::RosStereoCalibration& calib, const std::string& file,
                           const std::string& left_where, const std::string& right_where,
                           cv::Size rectified_size = {});
/// Reads a camera file of any model (DatasetOptions::calibration): rectified_stereo, raw_stereo
/// (RectifyRig) or ros_stereo (RectifyFromRos, where "left camera" / "right camera").
StereoSetup LoadCameraFile(const std::string& path, double alpha);
/// Throws InputError unless the camera is valid.
void RequireValidCamera(const StereoCamera& camera, const std::string& file);

/// Poses of `samples` at `stamps`, interpolated between the two samples around each stamp when
/// both are within max_dt_s of it (or taken as is when a sample is within 1 us). Stamps not
/// covered are left out.
Trajectory InterpolateAt(const Trajectory& samples, const std::vector<double>& stamps,
                         double max_dt_s);
/// Ground truth T_w_crect from a file of any format holding T_w_x, with T_x_crect the rectified
/// left camera in the file's frame x: KITTI poses must be one per stamp, TUM/EuRoC ones are
/// interpolated. Adds a warning when some stamps are not covered.
Trajectory LoadGroundTruth(const std::string& path, const Pose& T_x_crect,
                           const std::vector<double>& stamps, double max_dt_s,
                           std::vector<std::string>* warnings);
/// Adds a warning when `ground_truth` covers fewer than `frames` stamps; throws InputError when
/// it covers none of them (a ground truth that scores nothing is bad input, not a warning).
void WarnUncovered(const std::string& path, std::size_t covered, std::size_t frames,
                   std::vector<std::string>* warnings);

/// Throws InputError unless `path` is an existing folder; what says which ("dataset folder").
void RequireFolder(const std::string& path, const std::string& what);
/// Throws InputError unless `path` is an existing regular file.
void RequireFile(const std::string& path, const std::string& what);
/// Image files (png, jpg, jpeg, pgm) in a folder, full paths sorted by name.
std::vector<std::string> ListImages(const std::string& folder);
/// Pairs left and right image lists by file name; throws when counts or names differ.
std::vector<FrameFiles> PairByName(const std::vector<std::string>& left,
                                   const std::vector<std::string>& right,
                                   const std::string& left_folder, const std::string& right_folder);
/// Puts the stamps of `times_path` on the frames; throws when the counts differ.
void AssignStamps(const std::string& times_path, std::vector<FrameFiles>* frames);
/// Loads one image as 8-bit gray (color is converted) and checks its size. Throws InputError
/// naming the file when it is missing, unreadable, empty or of another size.
cv::Mat LoadGray(const std::string& path, const cv::Size& expected);
/// Size of an image file (read whole). Throws InputError like LoadGray.
cv::Size ImageSize(const std::string& path);
/// "752x480".
std::string SizeText(const cv::Size& size);

}  // namespace furrow::datasets::detail
