// The parts of rosbag.hpp that need no ROS: geodesy, the bag magic, `bag info` text.
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>

#include "furrow/core/angles.hpp"
#include "furrow/datasets/rosbag.hpp"

namespace furrow::datasets {
namespace {

constexpr double kWgs84A = 6378137.0;                   // semi-major axis, metres
constexpr double kWgs84F = 1.0 / 298.257223563;         // flattening
constexpr double kWgs84E2 = kWgs84F * (2.0 - kWgs84F);  // first eccentricity squared

Eigen::Vector3d Ecef(const Geodetic& p) {
  const double lat = p.latitude_deg * kPi / 180.0, lon = p.longitude_deg * kPi / 180.0;
  const double n = kWgs84A / std::sqrt(1.0 - kWgs84E2 * std::sin(lat) * std::sin(lat));
  return {(n + p.altitude_m) * std::cos(lat) * std::cos(lon),
          (n + p.altitude_m) * std::cos(lat) * std::sin(lon),
          (n * (1.0 - kWgs84E2) + p.altitude_m) * std::sin(lat)};
}

std::string Utc(double t_s) {
  const std::time_t t = static_cast<std::time_t>(std::floor(t_s));
  std::tm tm{};
  gmtime_r(&t, &tm);
  char text[64];
  std::strftime(text, sizeof(text), "%Y-%m-%d %H:%M:%S", &tm);
  char out[96];
  std::snprintf(out, sizeof(out), "%s.%02d UTC (%.6f)", text,
                static_cast<int>((t_s - std::floor(t_s)) * 100.0), t_s);
  return out;
}

std::string Bytes(std::uintmax_t n) {
  char text[32];
  const double b = static_cast<double>(n);
  if (b >= 1024.0 * 1024.0 * 1024.0) {
    std::snprintf(text, sizeof(text), "%.1f GB", b / (1024.0 * 1024.0 * 1024.0));
  } else if (b >= 1024.0 * 1024.0) {
    std::snprintf(text, sizeof(text), "%.1f MB", b / (1024.0 * 1024.0));
  } else if (b >= 1024.0) {
    std::snprintf(text, sizeof(text), "%.1f KB", b / 1024.0);
  } else {
    std::snprintf(text, sizeof(text), "%.0f B", b);
  }
  return text;
}

}  // namespace

std::string RosbagHowToEnable() {
  return "install librosbag-storage-dev libroslz4-dev libsensor-msgs-dev libgeometry-msgs-dev "
         "libnav-msgs-dev libbz2-dev (./furrow.sh build does) and build furrow again";
}

bool LooksLikeRosbag(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return false;
  std::ifstream in(path, std::ios::binary);
  char head[9] = {};
  in.read(head, sizeof(head));
  return in && std::string(head, sizeof(head)) == "#ROSBAG V";
}

Eigen::Vector3d GeodeticToEnu(const Geodetic& p, const Geodetic& origin) {
  const double lat = origin.latitude_deg * kPi / 180.0, lon = origin.longitude_deg * kPi / 180.0;
  const Eigen::Vector3d d = Ecef(p) - Ecef(origin);
  const Eigen::Vector3d east(-std::sin(lon), std::cos(lon), 0.0);
  const Eigen::Vector3d north(-std::sin(lat) * std::cos(lon), -std::sin(lat) * std::sin(lon),
                              std::cos(lat));
  const Eigen::Vector3d up(std::cos(lat) * std::cos(lon), std::cos(lat) * std::sin(lon),
                           std::sin(lat));
  return {east.dot(d), north.dot(d), up.dot(d)};
}

std::string FormatBagInfo(const BagInfo& info) {
  std::string out;
  char line[512];
  const double duration = info.end_s - info.start_s;
  std::snprintf(line, sizeof(line), "path:        %s\nversion:     %s%s\n", info.path.c_str(),
                info.version.c_str(), info.indexed ? "" : " (index missing or damaged: scanned)");
  out += line;
  std::snprintf(line, sizeof(line), "duration:    %.3f s\nstart:       %s\nend:         %s\n",
                duration, Utc(info.start_s).c_str(), Utc(info.end_s).c_str());
  out += line;
  std::snprintf(line, sizeof(line), "size:        %s (%ju bytes)\nmessages:    %zu\n",
                Bytes(info.size_bytes).c_str(), info.size_bytes, info.messages);
  out += line;
  std::string compression;
  for (const auto& [kind, n] : info.chunks)
    compression += (compression.empty() ? "" : ", ") + kind + " [" + std::to_string(n) + " chunks]";
  out += "compression: " + (compression.empty() ? std::string("no chunks") : compression) + "\n";
  std::size_t width = 0;
  for (const BagTopic& t : info.topics)
    width = std::max(width, t.topic.size());
  out += "topics:\n";
  for (const BagTopic& t : info.topics) {
    std::snprintf(line, sizeof(line), "  %-*s %8zu msgs %10.2f Hz : %s\n", static_cast<int>(width),
                  t.topic.c_str(), t.messages, t.rate_hz, t.type.c_str());
    out += line;
  }
  for (const std::string& w : info.warnings)
    out += "warning:     " + w + "\n";
  return out;
}

}  // namespace furrow::datasets
