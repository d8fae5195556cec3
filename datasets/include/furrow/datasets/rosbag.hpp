// ROS1 bags (format 2.0), read with Debian's rosbag_storage when furrow is built with it
// (cmake/FurrowRosbag.cmake). This interface needs no ROS header. Stereo logs in a bag open as a
// Dataset (dataset.hpp, DatasetOptions::bag). Bags are read streaming, one chunk at a time; only
// rosbag's index (about 60 bytes a message) stays in memory. A bag whose index is missing or
// damaged (cut by a power loss, never closed) is scanned chunk by chunk up to the damage, with a
// warning; lz4, bz2 and uncompressed chunks are read.
// Stamps are header stamps (record times only for `bag info` rates), converted to seconds as the
// nearest double to the exact decimal `sec.nnnnnnnnn`.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "furrow/core/pose.hpp"
#include "furrow/core/trajectory.hpp"

namespace furrow::datasets {

/// Whether this build reads bags.
bool RosbagSupported();
/// How to build furrow with bag support (one sentence, for error messages).
std::string RosbagHowToEnable();
/// True when `path` is a regular file starting with the bag magic "#ROSBAG V".
bool LooksLikeRosbag(const std::string& path);

struct BagTopic {
  std::string topic, type;
  std::size_t messages = 0;
  double first_s = 0.0, last_s = 0.0;  ///< record times of the first and last message
  double rate_hz = 0.0;                ///< (messages - 1) / (last - first); 0 with fewer than 2
};

struct BagInfo {
  std::string path;
  std::uintmax_t size_bytes = 0;
  std::string version;  ///< "2.0"
  double start_s = 0.0, end_s = 0.0;
  std::size_t messages = 0;
  std::vector<BagTopic> topics;               ///< sorted by topic name
  std::map<std::string, std::size_t> chunks;  ///< compression ("none", "lz4", "bz2") -> chunks
  bool indexed = true;  ///< false: the index was missing or damaged and the chunks were scanned
  std::vector<std::string> warnings;  ///< the damage, when some was found
};

/// Topics, types, counts and rates from the index (a damaged bag is scanned). Throws InputError
/// when the file is missing or not a bag.
BagInfo ReadBagInfo(const std::string& path);
/// `rosbag info`-like text: path, version, duration, start, end, size, messages, compression,
/// then one line per topic with its count, rate and type.
std::string FormatBagInfo(const BagInfo& info);

/// A WGS84 position.
struct Geodetic {
  double latitude_deg = 0.0, longitude_deg = 0.0, altitude_m = 0.0;
};
/// East-north-up coordinates (metres) of `p` in the plane tangent at `origin` (exact, through
/// ECEF).
Eigen::Vector3d GeodeticToEnu(const Geodetic& p, const Geodetic& origin);

/// The poses of one topic, by header stamp, sorted by stamp.
struct PoseTopic {
  std::string type;  ///< the topic's message type
  Trajectory poses;
  /// NavSatFix: positions only (east-north-up of the first accepted fix); rotations are identity.
  bool position_only = false;
  Geodetic enu_origin;      ///< NavSatFix: the origin of the ENU plane
  std::size_t skipped = 0;  ///< messages left out (fix status, NaN, repeated stamp)
  std::vector<std::string> warnings;
};

/// Reads geometry_msgs/PoseStamped, PoseWithCovarianceStamped, nav_msgs/Odometry (pose of
/// child_frame_id in header.frame_id) or sensor_msgs/NavSatFix (projected to ENU; fixes with a
/// status below gnss_min_status, -1 no fix .. 2 ground-based augmentation, are left out). Throws
/// InputError when the topic is missing, of another type or yields no pose.
PoseTopic ReadPoseTopic(const std::string& path, const std::string& topic, int gnss_min_status);

}  // namespace furrow::datasets
