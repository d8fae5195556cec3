// rosbag.hpp with rosbag_storage: bag info from the index, pose topics by header stamp.
#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <nav_msgs/Odometry.h>
#include <sensor_msgs/NavSatFix.h>

#include <rosbag/bag.h>
#include <rosbag/exceptions.h>
#include <rosbag/view.h>
#include <algorithm>
#include <cmath>
#include <optional>

#include "bag_stream.hpp"
#include "furrow/datasets/rosbag.hpp"
#include "pose_topic.hpp"

namespace furrow::datasets {
namespace {

void AddTopicMessage(std::map<std::string, BagTopic>* topics, const std::string& topic,
                     const std::string& type, double t_s) {
  BagTopic& b = (*topics)[topic];
  if (b.messages == 0) {
    b.topic = topic;
    b.type = type;
    b.first_s = t_s;
    b.last_s = t_s;
  }
  b.first_s = std::min(b.first_s, t_s);
  b.last_s = std::max(b.last_s, t_s);
  ++b.messages;
}

std::optional<Pose> PoseOf(const geometry_msgs::Pose& p) {
  const Eigen::Quaterniond q(p.orientation.w, p.orientation.x, p.orientation.y, p.orientation.z);
  const Eigen::Vector3d t(p.position.x, p.position.y, p.position.z);
  if (!t.allFinite() || !q.coeffs().allFinite() || q.norm() < 1e-6) return std::nullopt;
  return Pose(q.normalized(), t);
}

}  // namespace

bool IsPoseType(const std::string& type) {
  return type == "geometry_msgs/PoseStamped" || type == "geometry_msgs/PoseWithCovarianceStamped" ||
         type == "nav_msgs/Odometry" || type == "sensor_msgs/NavSatFix";
}

namespace {

std::string PoseTypes() {
  return "geometry_msgs/PoseStamped, geometry_msgs/PoseWithCovarianceStamped, nav_msgs/Odometry "
         "or sensor_msgs/NavSatFix";
}

}  // namespace

bool RosbagSupported() {
  return true;
}

BagInfo ReadBagInfo(const std::string& path) {
  BagInfo info;
  info.path = path;
  std::map<std::string, BagTopic> topics;
  const auto layout = bag::CheckBag(path);
  bag::MessageStream probe(layout, {});  // tells whether the index is usable
  if (probe.indexed()) {
    rosbag::Bag b(path, rosbag::bagmode::Read);
    info.version = std::to_string(b.getMajorVersion()) + "." + std::to_string(b.getMinorVersion());
    rosbag::View view(b);
    for (const rosbag::MessageInstance& m : view)  // the index only: no message data is read
      AddTopicMessage(&topics, m.getTopic(), m.getDataType(), m.getTime().toSec());
  } else {
    info.version = "2.0";
    bag::Message m;
    while (probe.Next(&m))
      AddTopicMessage(&topics, *m.topic, *m.type, static_cast<double>(m.record_ns) * 1e-9);
  }
  info.indexed = probe.indexed();
  info.warnings = probe.warnings();
  info.size_bytes = layout->file_size;
  info.chunks = bag::ChunkCompressions(*layout);
  bool first = true;
  for (auto& [name, t] : topics) {
    if (t.messages > 1 && t.last_s > t.first_s) {
      t.rate_hz = static_cast<double>(t.messages - 1) / (t.last_s - t.first_s);
    }
    info.messages += t.messages;
    info.start_s = first ? t.first_s : std::min(info.start_s, t.first_s);
    info.end_s = first ? t.last_s : std::max(info.end_s, t.last_s);
    first = false;
    info.topics.push_back(t);
  }
  return info;
}

PoseTopicReader::PoseTopicReader(std::string path, std::string topic, std::string type,
                                 int gnss_min_status)
    : path_(std::move(path)), topic_(std::move(topic)), gnss_min_status_(gnss_min_status) {
  out_.type = std::move(type);
  out_.position_only = out_.type == "sensor_msgs/NavSatFix";
  if (!IsPoseType(out_.type)) {
    throw InputError(path_, "topic " + topic_, "holds " + out_.type + ", expected " + PoseTypes());
  }
}

void PoseTopicReader::Add(const bag::Message& m) {
  std::optional<Pose> pose;
  std::uint32_t sec = 0, nsec = 0;
  const std::string& type = out_.type;
  if (type == "geometry_msgs/PoseStamped") {
    const auto msg = bag::Decode<geometry_msgs::PoseStamped>(m, path_);
    pose = PoseOf(msg.pose);
    sec = msg.header.stamp.sec, nsec = msg.header.stamp.nsec;
  } else if (type == "geometry_msgs/PoseWithCovarianceStamped") {
    const auto msg = bag::Decode<geometry_msgs::PoseWithCovarianceStamped>(m, path_);
    pose = PoseOf(msg.pose.pose);
    sec = msg.header.stamp.sec, nsec = msg.header.stamp.nsec;
  } else if (type == "nav_msgs/Odometry") {
    const auto msg = bag::Decode<nav_msgs::Odometry>(m, path_);
    pose = PoseOf(msg.pose.pose);
    sec = msg.header.stamp.sec, nsec = msg.header.stamp.nsec;
  } else {
    const auto msg = bag::Decode<sensor_msgs::NavSatFix>(m, path_);
    sec = msg.header.stamp.sec, nsec = msg.header.stamp.nsec;
    const Geodetic g{msg.latitude, msg.longitude, msg.altitude};
    if (msg.status.status < gnss_min_status_) {
      ++bad_status_;
      return;
    }
    if (!std::isfinite(g.latitude_deg) || !std::isfinite(g.longitude_deg) ||
        !std::isfinite(g.altitude_m) || std::abs(g.latitude_deg) > 90.0) {
      ++bad_value_;
      return;
    }
    if (!have_origin_) {
      out_.enu_origin = g;
      have_origin_ = true;
    }
    pose = Pose(Eigen::Quaterniond::Identity(), GeodeticToEnu(g, out_.enu_origin));
  }
  if (!pose) {
    ++bad_value_;
    return;
  }
  out_.poses.push_back({bag::StampSeconds(sec, nsec), *pose});
}

PoseTopic PoseTopicReader::Finish(const std::vector<std::string>& stream_warnings) {
  PoseTopic out = std::move(out_);
  std::stable_sort(out.poses.begin(), out.poses.end(),
                   [](const StampedPose& a, const StampedPose& b) { return a.t_s < b.t_s; });
  const std::size_t before = out.poses.size();
  out.poses.erase(
      std::unique(out.poses.begin(), out.poses.end(),
                  [](const StampedPose& a, const StampedPose& b) { return a.t_s == b.t_s; }),
      out.poses.end());
  const std::size_t repeated = before - out.poses.size();
  out.skipped = bad_status_ + bad_value_ + repeated;
  out.warnings = stream_warnings;
  const std::string where = "topic " + topic_ + ": ";
  if (bad_status_ > 0) {
    out.warnings.push_back(where + std::to_string(bad_status_) + " fix(es) with a status below " +
                           std::to_string(gnss_min_status_) + " left out");
  }
  if (bad_value_ > 0) {
    out.warnings.push_back(where + std::to_string(bad_value_) +
                           " message(s) with NaN or invalid values left out");
  }
  if (repeated > 0) {
    out.warnings.push_back(where + std::to_string(repeated) +
                           " message(s) repeating an earlier stamp left out (the first kept)");
  }
  if (out.poses.empty()) {
    throw InputError(path_, "topic " + topic_,
                     "holds no usable pose" +
                         (out.skipped > 0 ? " (" + std::to_string(out.skipped) + " left out)"
                                          : std::string(" (no messages)")));
  }
  return out;
}

std::string PoseTopicsOf(const std::vector<std::pair<std::string, std::string>>& connections) {
  std::string available;
  for (const auto& [name, t] : connections) {
    if (IsPoseType(t)) available += (available.empty() ? "" : ", ") + name;
  }
  return available.empty() ? "none" : available;
}

PoseTopic ReadPoseTopic(const std::string& path, const std::string& topic, int gnss_min_status) {
  const auto layout = bag::CheckBag(path);
  const auto connections = bag::Connections(layout);
  std::string type;
  for (const auto& [name, t] : connections) {
    if (name == topic) type = t;
  }
  if (type.empty()) {
    throw InputError(path, "topic " + topic,
                     "not in the bag (pose topics: " + PoseTopicsOf(connections) + ")");
  }
  PoseTopicReader reader(path, topic, type, gnss_min_status);
  bag::MessageStream stream(layout, {topic});
  bag::Message m;
  while (stream.Next(&m))
    reader.Add(m);
  return reader.Finish(stream.warnings());
}

}  // namespace furrow::datasets
