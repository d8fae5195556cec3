#include "bag_writer.hpp"

#include <geometry_msgs/PoseStamped.h>
#include <nav_msgs/Odometry.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/CompressedImage.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/NavSatFix.h>

#include <rosbag/bag.h>
#include <cmath>
#include <cstdint>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace furrow::datasets::testing {
namespace {

ros::Time Stamp(std::int64_t ns) {
  ros::Time t;
  t.fromNSec(static_cast<std::uint64_t>(ns));
  return t;
}

sensor_msgs::CameraInfo Info(const StereoCamera& c, bool right, std::int64_t ns,
                             const std::vector<double>& distortion) {
  sensor_msgs::CameraInfo info;
  info.header.stamp = Stamp(ns);
  info.width = static_cast<std::uint32_t>(c.width);
  info.height = static_cast<std::uint32_t>(c.height);
  info.distortion_model = "plumb_bob";
  info.D = distortion.empty() ? std::vector<double>(5, 0.0) : distortion;
  info.K = {c.fx, 0.0, c.cx, 0.0, c.fy, c.cy, 0.0, 0.0, 1.0};
  info.R = {1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0};
  info.P = {c.fx, 0.0, c.cx, right ? -c.fx * c.baseline_m : 0.0, 0.0, c.fy, c.cy, 0.0, 0.0,
            0.0,  1.0, 0.0};
  return info;
}

void WriteImage(rosbag::Bag& bag, const std::string& topic, const BagImage& image,
                const std::string& encoding) {
  if (encoding == "png") {
    sensor_msgs::CompressedImage msg;
    msg.header.stamp = Stamp(image.stamp_ns);
    msg.format = "mono8; png compressed ";
    cv::imencode(".png", image.gray, msg.data);
    bag.write(topic + "/compressed", msg.header.stamp, msg);
    return;
  }
  cv::Mat data = image.gray;
  if (encoding == "bgr8") cv::cvtColor(image.gray, data, cv::COLOR_GRAY2BGR);
  if (encoding == "rgb8") cv::cvtColor(image.gray, data, cv::COLOR_GRAY2RGB);
  sensor_msgs::Image msg;
  msg.header.stamp = Stamp(image.stamp_ns);
  msg.header.frame_id = topic;
  msg.width = static_cast<std::uint32_t>(data.cols);
  msg.height = static_cast<std::uint32_t>(data.rows);
  msg.encoding = encoding;
  msg.step = static_cast<std::uint32_t>(data.cols * data.channels());
  const cv::Mat packed = data.isContinuous() ? data : data.clone();
  msg.data.assign(packed.data, packed.data + packed.total() * packed.elemSize());
  bag.write(topic, msg.header.stamp, msg);
}

}  // namespace

std::int64_t Ns(double t_s) {
  return std::llround(t_s * 1e9);
}

void WriteTestBag(const std::string& path, const TestBag& b) {
  rosbag::Bag bag(path, rosbag::bagmode::Write);
  if (b.compression == "lz4") {
    bag.setCompression(rosbag::compression::LZ4);
  } else if (b.compression == "bz2") {
    bag.setCompression(rosbag::compression::BZ2);
  } else if (b.compression != "none") {
    throw std::invalid_argument("compression " + b.compression);
  }
  bag.setChunkThreshold(b.chunk_bytes);
  for (const Fix& f : b.fixes) {
    sensor_msgs::NavSatFix fix;
    fix.header.stamp = Stamp(Ns(f.t_s));
    fix.latitude = f.latitude_deg;
    fix.longitude = f.longitude_deg;
    fix.altitude = f.altitude_m;
    fix.status.status = static_cast<std::int8_t>(f.status);
    bag.write("/gps/fix", fix.header.stamp, fix);
  }
  std::size_t l = 0, r = 0, g = 0;
  const auto write_poses_until = [&](std::int64_t ns) {
    for (; g < b.ground_truth.size() && Ns(b.ground_truth[g].t_s) <= ns; ++g) {
      geometry_msgs::PoseStamped p;
      p.header.stamp = Stamp(Ns(b.ground_truth[g].t_s));
      p.header.frame_id = "world";
      const Pose& pose = b.ground_truth[g].pose;
      p.pose.position.x = pose.translation().x();
      p.pose.position.y = pose.translation().y();
      p.pose.position.z = pose.translation().z();
      p.pose.orientation.x = pose.quaternion().x();
      p.pose.orientation.y = pose.quaternion().y();
      p.pose.orientation.z = pose.quaternion().z();
      p.pose.orientation.w = pose.quaternion().w();
      bag.write("/ground_truth/pose", p.header.stamp, p);
    }
  };
  while (l < b.left.size() || r < b.right.size()) {
    const bool left =
        r >= b.right.size() || (l < b.left.size() && b.left[l].stamp_ns <= b.right[r].stamp_ns);
    const BagImage& image = left ? b.left[l++] : b.right[r++];
    write_poses_until(image.stamp_ns);
    if (b.camera_info) {
      bag.write(left ? "/cam0/camera_info" : "/cam1/camera_info", Stamp(image.stamp_ns),
                Info(b.camera, !left, image.stamp_ns, b.distortion));
    }
    WriteImage(bag, (left ? "/cam0/" : "/cam1/") + b.image_name, image, b.encoding);
  }
  write_poses_until(INT64_MAX);
  bag.close();
}

void WriteFixBag(const std::string& path, const std::vector<Fix>& fixes) {
  rosbag::Bag bag(path, rosbag::bagmode::Write);
  for (std::size_t i = 0; i < fixes.size(); ++i) {
    const Fix& f = fixes[i];
    sensor_msgs::NavSatFix fix;
    fix.header.stamp = Stamp(Ns(f.t_s));
    fix.latitude = f.latitude_deg;
    fix.longitude = f.longitude_deg;
    fix.altitude = f.altitude_m;
    fix.status.status = static_cast<std::int8_t>(f.status);
    bag.write("/fix", fix.header.stamp, fix);
    nav_msgs::Odometry odom;
    odom.header.stamp = fix.header.stamp;
    odom.pose.pose.position.x = static_cast<double>(i);
    odom.pose.pose.orientation.w = 1.0;
    bag.write("/odom", odom.header.stamp, odom);
  }
  bag.close();
}

}  // namespace furrow::datasets::testing
