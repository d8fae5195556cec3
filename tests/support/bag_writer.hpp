// Writing ROS1 bags in tests with the rosbag API: stereo frames as Image or CompressedImage,
// CameraInfo for a rectified pair, PoseStamped ground truth, extra images without a partner.
#pragma once

#include <cstdint>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "furrow/core/stereo_camera.hpp"
#include "furrow/core/trajectory.hpp"

namespace furrow::datasets::testing {

struct BagImage {
  std::int64_t stamp_ns = 0;
  cv::Mat gray;  ///< CV_8UC1
};

struct Fix {
  double t_s = 0.0, latitude_deg = 0.0, longitude_deg = 0.0, altitude_m = 0.0;
  int status = 0;  ///< sensor_msgs/NavSatStatus: -1 no fix, 0 fix, 1 SBAS, 2 GBAS
};
struct TestBag {
  std::vector<BagImage> left, right;     ///< written in stamp order, interleaved
  StereoCamera camera;                   ///< CameraInfo of a rectified pair (zero D, identity R)
  bool camera_info = true;               ///< write /cam0/camera_info and /cam1/camera_info
  std::vector<double> distortion;        ///< CameraInfo D (plumb_bob); empty: five zeros
  std::string image_name = "image_raw";  ///< the image topics are /cam0/<this>, /cam1/<this>
  Trajectory ground_truth;               ///< /ground_truth/pose (PoseStamped); empty: none
  std::vector<Fix> fixes;                ///< /gps/fix (NavSatFix); empty: none
  std::string compression = "lz4";       ///< lz4, bz2 or none
  std::string encoding = "mono8";  ///< mono8, bgr8, rgb8, bayer_rggb8; or png (CompressedImage)
  std::uint32_t chunk_bytes = 64 * 1024;
};

/// Topics: /cam0/image_raw, /cam1/image_raw (png: .../compressed), /cam{0,1}/camera_info,
/// /ground_truth/pose.
void WriteTestBag(const std::string& path, const TestBag& bag);

/// /fix (NavSatFix) and /odom (nav_msgs/Odometry, pose x = i) at the same stamps, uncompressed.
void WriteFixBag(const std::string& path, const std::vector<Fix>& fixes);

/// Nanoseconds of a time in seconds (rounded), as a bag stamp.
std::int64_t Ns(double t_s);

}  // namespace furrow::datasets::testing
