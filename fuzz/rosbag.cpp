// Fuzz target: the ROS1 bag reader (datasets/src/bag/), through a temporary file as its API takes
// a path: `bag info` (ReadBagInfo), every pose topic (ReadPoseTopic) and the stereo frames of
// /cam0/image_raw and /cam1/image_raw (OpenBag, then the first frames), as `furrow bag` and
// `furrow run BAG` read them.
#include "furrow/datasets/rosbag.hpp"
#include "furrow/core/errors.hpp"
#include "furrow/datasets/dataset.hpp"
#include "fuzz_support.hpp"

namespace {

bool IsPoseType(const std::string& type) {
  return type == "geometry_msgs/PoseStamped" || type == "geometry_msgs/PoseWithCovarianceStamped" ||
         type == "nav_msgs/Odometry" || type == "sensor_msgs/NavSatFix";
}

void ReadFrames(const std::string& path) {
  furrow::datasets::DatasetOptions options;
  options.bag.left = "/cam0/image_raw";
  options.bag.right = "/cam1/image_raw";
  const auto dataset = furrow::datasets::OpenBag(path, options);
  for (std::size_t i = 0; i < dataset->Size() && i < 3; ++i)
    dataset->Frame(i);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const furrow::fuzz::TempFolder folder("rosbag");
  const std::string path = folder.Write("fuzz.bag", furrow::fuzz::Input(data, size));
  furrow::datasets::BagInfo info;
  try {
    info = furrow::datasets::ReadBagInfo(path);
  } catch (const furrow::InputError&) {
    return 0;
  }
  for (const furrow::datasets::BagTopic& topic : info.topics) {
    if (!IsPoseType(topic.type)) continue;
    try {
      furrow::datasets::ReadPoseTopic(path, topic.topic, 0);
    } catch (const furrow::InputError&) {
    }
  }
  try {
    ReadFrames(path);
  } catch (const furrow::InputError&) {
  }
  return 0;
}
