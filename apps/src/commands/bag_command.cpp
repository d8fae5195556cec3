// `furrow bag info BAG`: topics, types, counts, rates, duration, compression (like `rosbag info`).
// `furrow bag trajectory BAG --topic T -o FILE`: a pose topic (PoseStamped,
// PoseWithCovarianceStamped, Odometry, NavSatFix projected to east-north-up) as a trajectory
// file, TUM by default. Damage (a truncated bag) is a warning on stderr; the bag is read up to it.
#include <filesystem>
#include <iostream>
#include <memory>

#include "commands/commands.hpp"
#include "furrow/apps/rosbag.hpp"
#include "furrow/apps/trajectory_io.hpp"
#include "furrow/core/errors.hpp"

namespace furrow::apps::cli {
namespace {

struct InfoArgs {
  std::string bag;
};

struct TrajectoryArgs {
  std::string bag, topic, out, format = "tum";
  int gnss_min_status = 0;
};

int RunInfo(const InfoArgs& args) {
  const BagInfo info = ReadBagInfo(args.bag);
  std::cout << FormatBagInfo(info);
  for (const std::string& w : info.warnings)
    std::cerr << "bag: warning: " << w << "\n";
  return 0;
}

int RunTrajectory(const TrajectoryArgs& args) {
  const TrajectoryFormat format = ParseTrajectoryFormat(args.format);
  if (args.gnss_min_status < -1 || args.gnss_min_status > 2) {
    throw InputError("--gnss-min-status", "", "must be -1, 0, 1 or 2");
  }
  const PoseTopic poses = ReadPoseTopic(args.bag, args.topic, args.gnss_min_status);
  for (const std::string& w : poses.warnings)
    std::cerr << "bag: warning: " << w << "\n";
  WriteTrajectory(args.out, poses.poses, format);
  std::cout << "bag: " << poses.poses.size() << " poses of " << args.topic << " (" << poses.type
            << ") written to " << args.out << " (" << FormatName(format) << ")";
  if (poses.position_only) {
    std::printf(", east-north-up of lat %.9f lon %.9f alt %.3f; rotations identity",
                poses.enu_origin.latitude_deg, poses.enu_origin.longitude_deg,
                poses.enu_origin.altitude_m);
  }
  std::cout << "\n";
  return 0;
}

}  // namespace

void AddBagTopicOptions(CLI::App* sub, BagTopics* topics) {
  sub->add_option("--left", topics->left, "Bag: left image topic (Image or CompressedImage)");
  sub->add_option("--right", topics->right, "Bag: right image topic");
  sub->add_option("--left-info", topics->left_info,
                  "Bag: left CameraInfo topic (default: camera_info beside --left, if any)");
  sub->add_option("--right-info", topics->right_info, "Bag: right CameraInfo topic");
  sub->add_option("--images", topics->images,
                  "Bag: auto, rectified (use only CameraInfo's P) or raw (K, D, R, P); auto: "
                  "rectified for image_rect topics")
      ->capture_default_str();
  sub->add_option(
      "--gt-topic", topics->ground_truth,
      "Bag: ground truth, PoseStamped, PoseWithCovarianceStamped, Odometry or NavSatFix");
}

void RequireBagForTopics(const std::string& path, const BagTopics& topics) {
  const bool any = !topics.left.empty() || !topics.right.empty() || !topics.left_info.empty() ||
                   !topics.right_info.empty() || !topics.ground_truth.empty() ||
                   topics.images != "auto";
  if (any && !LooksLikeRosbag(path) && std::filesystem::path(path).extension() != ".bag") {
    throw InputError(path, "",
                     "--left, --right, --left-info, --right-info and --gt-topic are for ROS "
                     "bags, and this is not one");
  }
}

Runner AddBagCommand(CLI::App& app) {
  CLI::App* sub = app.add_subcommand(
      "bag", std::string("ROS1 bags: info, trajectory") +
                 (RosbagSupported() ? "" : " (not in this build: " + RosbagHowToEnable() + ")"));
  sub->require_subcommand(1);
  auto which = std::make_shared<std::string>();
  auto info = std::make_shared<InfoArgs>();
  auto trajectory = std::make_shared<TrajectoryArgs>();
  CLI::App* i = sub->add_subcommand("info", "Topics, types, message counts, rates, duration");
  i->add_option("bag", info->bag, "The bag")->required();
  i->callback([which] { *which = "info"; });
  CLI::App* t = sub->add_subcommand(
      "trajectory", "Write a pose topic (PoseStamped, Odometry, NavSatFix, ...) as a trajectory");
  t->add_option("bag", trajectory->bag, "The bag")->required();
  t->add_option("--topic", trajectory->topic, "The pose topic")->required();
  t->add_option("-o,--output", trajectory->out, "Trajectory file to write")->required();
  t->add_option("--format", trajectory->format, "tum, kitti or euroc")->capture_default_str();
  t->add_option("--gnss-min-status", trajectory->gnss_min_status,
                "NavSatFix: leave out fixes below this status (-1 none, 0 fix, 1 SBAS, 2 GBAS)")
      ->capture_default_str();
  t->callback([which] { *which = "trajectory"; });
  return [which, info, trajectory]() {
    if (*which == "info") return RunInfo(*info);
    return RunTrajectory(*trajectory);
  };
}

}  // namespace furrow::apps::cli
