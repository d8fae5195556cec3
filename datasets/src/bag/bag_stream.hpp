// Streaming access to the messages of a ROS1 bag (internal to furrow_datasets; needs the ROS
// headers). Every bag is checked whole first (bag_check.hpp): rosbag_storage sees only bags that
// passed. A MessageStream reads through rosbag::View (record-time order) and, when the bag has no
// usable index (cut short, never closed), scans its complete chunks in file order. Either way one
// decompressed chunk is in memory at a time, and every message is handed over as its serialised
// bytes, valid until the next call of Next().
#pragma once

#include <ros/message_traits.h>
#include <ros/serialization.h>
#include <sensor_msgs/CameraInfo.h>

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "bag_check.hpp"
#include "furrow/config/camera_files.hpp"
#include "furrow/core/errors.hpp"

namespace furrow::datasets::bag {

struct Message {
  const std::string* topic = nullptr;
  const std::string* type = nullptr;
  const std::string* md5 = nullptr;
  std::int64_t record_ns = 0;
  const std::uint8_t* data = nullptr;
  std::uint32_t size = 0;
};

class MessageStream {
 public:
  /// Opens a checked bag for the messages of `topics` (every topic when empty).
  MessageStream(std::shared_ptr<const Layout> layout, std::vector<std::string> topics);
  /// Checks `path` first: InputError when it is missing, not a bag, or damaged.
  MessageStream(const std::string& path, std::vector<std::string> topics);
  ~MessageStream();
  MessageStream(const MessageStream&) = delete;
  MessageStream& operator=(const MessageStream&) = delete;

  /// The next message; false at the end, or at damage (warnings() then says where).
  bool Next(Message* out);
  /// False when the bag is read by scanning its chunks (no usable index).
  bool indexed() const;
  /// The damage found so far, one line each.
  const std::vector<std::string>& warnings() const;
  const std::string& path() const;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

/// Topic -> type of every connection, from the index (an unindexed bag is scanned for them).
std::vector<std::pair<std::string, std::string>> Connections(
    const std::shared_ptr<const Layout>& layout);

/// The complete chunks by compression ("none", "lz4", "bz2").
std::map<std::string, std::size_t> ChunkCompressions(const Layout& layout);

/// InputError (path, topic) unless the `m.size` bytes hold a whole message of type `type` (one
/// of the types furrow decodes): every length within the bytes, so no garbled length makes the
/// deserialiser allocate more than the message holds.
void RequireWholeMessage(const Message& m, const std::string& type, const std::string& path);

/// The nearest double to sec.nsec (exact decimal), like a %.9f stamp read back.
double StampSeconds(std::uint32_t sec, std::uint32_t nsec);
inline std::int64_t StampNs(std::uint32_t sec, std::uint32_t nsec) {
  return static_cast<std::int64_t>(sec) * 1000000000LL + nsec;
}

/// Deserialises `m` as T; InputError (path, topic) when its type or definition differs or the
/// bytes do not hold a whole message.
template <class T>
T Decode(const Message& m, const std::string& path) {
  if (*m.type != ros::message_traits::DataType<T>::value()) {
    throw InputError(path, "topic " + *m.topic,
                     "holds " + *m.type + ", expected " +
                         std::string(ros::message_traits::DataType<T>::value()));
  }
  if (*m.md5 != "*" && *m.md5 != ros::message_traits::MD5Sum<T>::value()) {
    throw InputError(path, "topic " + *m.topic,
                     *m.type + " with another message definition (md5 " + *m.md5 + ")");
  }
  RequireWholeMessage(m, ros::message_traits::DataType<T>::value(), path);
  T msg;
  try {
    ros::serialization::IStream s(const_cast<std::uint8_t*>(m.data), m.size);
    ros::serialization::deserialize(s, msg);
  } catch (const std::exception& e) {
    throw InputError(path, "topic " + *m.topic, "corrupt " + *m.type + " message: " + e.what());
  }
  return msg;
}

/// The calibration a CameraInfo message carries: size, distortion model, K, D, R and P.
config::RosCameraCalibration CalibrationOf(const sensor_msgs::CameraInfo& info);

}  // namespace furrow::datasets::bag
