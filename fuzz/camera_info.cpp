// Fuzz target: a bag's sensor_msgs/CameraInfo pair, deserialised as the bag reader does
// (bag::Decode) and turned into a rectified setup (RectifyFromRos, as OpenBag does with the first
// CameraInfo of each camera). Input: u32 little-endian byte count of the left message, the left
// message, the right message (serialised as in a bag).
#include <sensor_msgs/CameraInfo.h>

#include <cstring>

#include "bag/bag_stream.hpp"
#include "common.hpp"
#include "furrow/core/errors.hpp"
#include "fuzz_support.hpp"

namespace {

furrow::config::RosCameraCalibration Camera(const std::uint8_t* data, std::size_t size,
                                            const std::string& topic) {
  static const std::string type = "sensor_msgs/CameraInfo", md5 = "*";
  furrow::datasets::bag::Message m;
  m.topic = &topic;
  m.type = &type;
  m.md5 = &md5;
  m.data = data;
  m.size = static_cast<std::uint32_t>(size);
  return furrow::datasets::bag::CalibrationOf(
      furrow::datasets::bag::Decode<sensor_msgs::CameraInfo>(m, "fuzz.bag"));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::uint32_t left_bytes = 0;
  if (size < sizeof(left_bytes)) return 0;
  std::memcpy(&left_bytes, data, sizeof(left_bytes));
  data += sizeof(left_bytes);
  size -= sizeof(left_bytes);
  if (left_bytes > size) return 0;
  try {
    furrow::config::RosStereoCalibration calib;
    calib.left = Camera(data, left_bytes, "/cam0/camera_info");
    calib.right = Camera(data + left_bytes, size - left_bytes, "/cam1/camera_info");
    furrow::datasets::detail::RectifyFromRos(calib, "fuzz.bag", "topic /cam0/camera_info",
                                             "topic /cam1/camera_info");
  } catch (const furrow::InputError&) {
  }
  return 0;
}
