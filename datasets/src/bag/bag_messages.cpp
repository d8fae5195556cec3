// RequireWholeMessage (bag_stream.hpp): the ROS1 serialisation of the message types furrow
// decodes, walked without allocating. Arrays and strings are a u32 count then the elements;
// fixed-size arrays (CameraInfo K, R, P; covariances) have no count. roscpp_serialization sizes a
// vector from its count before it checks the bytes, so a garbled count must be caught here.
#include <cstring>
#include <map>

#include "bag_stream.hpp"

namespace furrow::datasets::bag {
namespace {

/// Bytes of a message, consumed front to back; ok() false once anything ran past the end.
class MessageCursor {
 public:
  MessageCursor(const std::uint8_t* data, std::uint32_t size) : data_(data), left_(size) {}
  bool ok() const { return ok_; }

  void Skip(std::size_t n) {
    if (!ok_ || n > left_) {
      ok_ = false;
      return;
    }
    data_ += n;
    left_ -= n;
  }
  /// A u32 count, then that many elements of `bytes` each.
  void Array(std::size_t bytes) {
    if (!ok_ || left_ < 4) {
      ok_ = false;
      return;
    }
    std::uint32_t n = 0;
    std::memcpy(&n, data_, 4);
    Skip(4);
    if (n > left_ / bytes) {
      ok_ = false;
      return;
    }
    Skip(n * bytes);
  }
  void String() { Array(1); }
  /// std_msgs/Header: seq, stamp, frame_id.
  void Header() {
    Skip(12);
    String();
  }

 private:
  const std::uint8_t* data_;
  std::size_t left_;
  bool ok_ = true;
};

constexpr std::size_t kPose = 7 * 8, kCovariance = 36 * 8, kTwist = 6 * 8;

void ImageBytes(MessageCursor* c) {
  c->Header();
  c->Skip(8);   // height, width
  c->String();  // encoding
  c->Skip(5);   // is_bigendian, step
  c->Array(1);  // data
}

void CompressedImageBytes(MessageCursor* c) {
  c->Header();
  c->String();  // format
  c->Array(1);  // data
}

void CameraInfoBytes(MessageCursor* c) {
  c->Header();
  c->Skip(8);                          // height, width
  c->String();                         // distortion_model
  c->Array(8);                         // D
  c->Skip((9 + 9 + 12) * 8 + 8 + 17);  // K, R, P; binning_x, binning_y; roi
}

void PoseStampedBytes(MessageCursor* c) {
  c->Header();
  c->Skip(kPose);
}

void PoseWithCovarianceStampedBytes(MessageCursor* c) {
  c->Header();
  c->Skip(kPose + kCovariance);
}

void OdometryBytes(MessageCursor* c) {
  c->Header();
  c->String();  // child_frame_id
  c->Skip(kPose + kCovariance + kTwist + kCovariance);
}

void NavSatFixBytes(MessageCursor* c) {
  c->Header();
  c->Skip(3 + 3 * 8 + 9 * 8 + 1);  // status (int8, uint16), lat, lon, alt, covariance, its type
}

}  // namespace

void RequireWholeMessage(const Message& m, const std::string& type, const std::string& path) {
  static const std::map<std::string, void (*)(MessageCursor*)> kLayouts = {
      {"sensor_msgs/Image", ImageBytes},
      {"sensor_msgs/CompressedImage", CompressedImageBytes},
      {"sensor_msgs/CameraInfo", CameraInfoBytes},
      {"geometry_msgs/PoseStamped", PoseStampedBytes},
      {"geometry_msgs/PoseWithCovarianceStamped", PoseWithCovarianceStampedBytes},
      {"nav_msgs/Odometry", OdometryBytes},
      {"sensor_msgs/NavSatFix", NavSatFixBytes},
  };
  const auto it = kLayouts.find(type);
  FURROW_CHECK(it != kLayouts.end(), "no byte layout for the message type " + type);
  MessageCursor c(m.data, m.size);
  it->second(&c);
  if (!c.ok()) {
    throw InputError(path, "topic " + *m.topic,
                     "corrupt " + type + " message: its " + std::to_string(m.size) +
                         " bytes do not hold the lengths it declares");
  }
}

config::RosCameraCalibration CalibrationOf(const sensor_msgs::CameraInfo& info) {
  config::RosCameraCalibration c;
  c.width = static_cast<int>(info.width);
  c.height = static_cast<int>(info.height);
  c.distortion_model = info.distortion_model;
  c.K.assign(info.K.begin(), info.K.end());
  c.D.assign(info.D.begin(), info.D.end());
  c.R.assign(info.R.begin(), info.R.end());
  c.P.assign(info.P.begin(), info.P.end());
  return c;
}

}  // namespace furrow::datasets::bag
