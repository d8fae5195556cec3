// Poses from a topic, one message at a time (internal to furrow_apps): lets a caller that streams
// a bag for other topics collect a pose topic in the same pass (rosbag.hpp ReadPoseTopic).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "bag_stream.hpp"
#include "furrow/datasets/rosbag.hpp"

namespace furrow::datasets {

/// PoseStamped, PoseWithCovarianceStamped, Odometry or NavSatFix.
bool IsPoseType(const std::string& type);
/// "a, b" of the pose topics among the connections (topic, type), or "none".
std::string PoseTopicsOf(const std::vector<std::pair<std::string, std::string>>& connections);

class PoseTopicReader {
 public:
  /// Throws InputError when `type` is not a pose type.
  PoseTopicReader(std::string path, std::string topic, std::string type, int gnss_min_status);
  /// One message of the topic; InputError when it does not decode.
  void Add(const bag::Message& m);
  /// Sorted by stamp, repeated stamps dropped, warnings counted; InputError when no pose is left.
  PoseTopic Finish(const std::vector<std::string>& stream_warnings);

 private:
  std::string path_, topic_;
  int gnss_min_status_;
  PoseTopic out_;
  bool have_origin_ = false;
  std::size_t bad_status_ = 0, bad_value_ = 0;
};

}  // namespace furrow::datasets
