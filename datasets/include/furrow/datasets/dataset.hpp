// Dataset readers: each gives rectified 8-bit gray stereo frames with t_s, the StereoCamera and
// the ground truth (T_w_c of the rectified left camera) when present. Supported: furrow log
// (sim/ output), KITTI odometry sequence folders, KITTI raw drive folders (rectified with their
// calib_cam_to_cam.txt; OXTS ground truth), EuRoC ASL folders (rectified with OpenCV:
// stereoRectify with zero disparity, then remap; color images are turned gray), ROS1 bags
// (rectified with their CameraInfo or a calibration file).
// Every inconsistency is an InputError naming the file and the problem, raised at Open time
// where it can be checked cheaply (counts, stamps, calibration) and at Frame() for image data.
// Ground truth, by kind: furrow log `groundtruth.txt` or `ground_truth` (left camera); KITTI
// `ground_truth` (left camera, one pose per frame when in KITTI format); EuRoC `ground_truth`
// (frame given by `ground_truth_frame`) or else mav0/state_groundtruth_estimate0/data.csv (body).
// TUM/EuRoC-format ground truth is interpolated (geodesically) to a frame stamp when the samples
// on both sides are within gt_max_dt_s of it (a sample within 1 us is taken as is); frames it
// does not cover get no pose and a warning counts them.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "furrow/core/enum_names.hpp"
#include "furrow/core/frame.hpp"
#include "furrow/core/stereo_camera.hpp"
#include "furrow/datasets/config.hpp"

namespace furrow::datasets {

/// Which frame the poses of a EuRoC ground-truth file describe.
enum class GroundTruthFrame {
  kBody,   ///< the EuRoC body frame B (EuRoC's own csv files); turned into cam0 with cam0's T_BS
  kCamera  ///< the raw (unrectified) left camera cam0, e.g. V101_leftcam_groundtruth.txt
};

/// The frames' names on the command line (--gt-frame).
inline constexpr EnumName<GroundTruthFrame> kGroundTruthFrameNames[] = {
    {GroundTruthFrame::kBody, "body"}, {GroundTruthFrame::kCamera, "cam0"}};

/// Which topics of a ROS1 bag (rosbag.hpp) hold what.
struct BagTopics {
  std::string left, right;  ///< sensor_msgs/Image or CompressedImage, paired by header stamp
  /// sensor_msgs/CameraInfo of each camera. When empty and DatasetOptions::calibration is empty
  /// too, `camera_info` beside each image topic is used when the bag has it (/cam0/image_raw ->
  /// /cam0/camera_info).
  std::string left_info, right_info;
  /// Whether the images need the CameraInfo's rectification: "raw" (K, D, R, P apply),
  /// "rectified" (only P: image_proc's image_rect topics share the raw camera's CameraInfo), or
  /// "auto": rectified when both topic names say image_rect (after an optional /compressed).
  std::string images = "auto";
  /// Ground-truth pose topic (PoseStamped, PoseWithCovarianceStamped, Odometry or NavSatFix);
  /// its poses are taken as the raw left camera's (like a EuRoC cam0 file); empty: none.
  std::string ground_truth;
};

struct DatasetOptions {
  DatasetConfig config;  ///< tolerances (YAML section `dataset`)
  /// Ground-truth file (TUM, KITTI or EuRoC csv, detected); empty: the dataset's own or none.
  std::string ground_truth;
  /// EuRoC only: frame of the poses in `ground_truth`. The dataset's own
  /// mav0/state_groundtruth_estimate0/data.csv is always the body frame; furrow-log and KITTI
  /// ground truth is always the left camera.
  GroundTruthFrame ground_truth_frame = GroundTruthFrame::kBody;
  /// Camera file (config/camera_files.hpp) replacing the dataset's own calibration; empty: none.
  /// A rectified_stereo file means the images are already rectified; a raw_stereo file is
  /// rectified with OpenCV like EuRoC's sensor.yaml pair.
  std::string calibration;
  /// Bags only: the topics (left and right are required).
  BagTopics bag;
};

/// An image whose size is not the calibration's: the calibration does not belong to the images,
/// so every frame would fail. Callers that treat unreadable frames as gaps stop on this one.
class ImageSizeMismatch : public InputError {
 public:
  using InputError::InputError;
};

class Dataset : public FrameSource {
 public:
  /// "furrow-log", "kitti", "kitti-raw", "euroc" or "rosbag".
  virtual std::string Kind() const = 0;
  /// The folder it was opened from.
  virtual const std::string& Path() const = 0;
  std::size_t Size() const override = 0;
  /// Loads frame i (0 <= i < Size()): both images rectified, CV_8UC1. Throws InputError naming
  /// the image file when it is missing, unreadable, empty or of the wrong size.
  StereoFrame Frame(std::size_t i) const override = 0;
  /// Timestamp of frame i without loading images.
  virtual double Stamp(std::size_t i) const = 0;
  /// Rectified camera of the frames Frame() returns.
  const StereoCamera& Camera() const override = 0;
  /// Ground truth T_w_c of the rectified left camera, interpolated at the frames' stamps where
  /// the ground truth covers them (frames outside are left out); nullopt when there is none.
  virtual const std::optional<Trajectory>& GroundTruth() const = 0;
  /// True when the ground truth has positions only (a bag's NavSatFix): its rotations are
  /// identity placeholders (eval::EvalConfig::position_only).
  virtual bool GroundTruthPositionsOnly() const { return false; }
  /// Non-fatal findings made while opening (unpaired EuRoC frames with their count, frames the
  /// ground truth does not cover), one line each.
  virtual const std::vector<std::string>& Warnings() const = 0;
};

/// Opens a dataset folder, detecting its kind from its layout. Throws InputError.
std::unique_ptr<Dataset> OpenDataset(const std::string& path, const DatasetOptions& options = {});
std::unique_ptr<Dataset> OpenFurrowLog(const std::string& path, const DatasetOptions& options = {});
std::unique_ptr<Dataset> OpenKitti(const std::string& path, const DatasetOptions& options = {});
/// A KITTI raw drive folder (image_00/, image_01/, calib_cam_to_cam.txt here or in the parent,
/// optionally oxts/): see datasets/src/kitti_raw.cpp for the layout, the stamps (seconds since the
/// first image_00 stamp) and the OXTS ground truth. A --gt file is taken as poses of the rectified
/// left camera, as KITTI's own are.
std::unique_ptr<Dataset> OpenKittiRaw(const std::string& path, const DatasetOptions& options = {});
std::unique_ptr<Dataset> OpenEuroc(const std::string& path, const DatasetOptions& options = {});
/// A ROS1 bag: one streaming pass at open (stamps, calibration, ground truth), then Frame(i)
/// streams the images in order (call it with increasing i from one thread: going back restarts
/// the stream). Left/right images further apart than dataset.max_pair_dt_s are skipped with a
/// warning. Throws UnavailableError when this build has no bag support.
std::unique_ptr<Dataset> OpenBag(const std::string& path, const DatasetOptions& options = {});

/// Ground truth of each frame of the dataset (matched by stamp within 1 us), nullopt where the
/// ground truth does not cover it or there is none.
std::vector<std::optional<Pose>> GroundTruthPerFrame(const Dataset& dataset);

}  // namespace furrow::datasets
