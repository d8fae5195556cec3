// `furrow bag info BAG`: topics, types, counts, rates, duration, compression (like `rosbag info`).
// `furrow bag trajectory BAG --topic T -o FILE`: a pose topic (PoseStamped,
// PoseWithCovarianceStamped, Odometry, NavSatFix projected to east-north-up) as a trajectory
// file, TUM by default. Damage (a truncated bag) is a warning on stderr; the bag is read up to it.
#include <iostream>
#include <memory>

#include "commands/commands.hpp"
#include "furrow/core/errors.hpp"
#include "furrow/datasets/rosbag.hpp"
#include "furrow/datasets/trajectory_io.hpp"

namespace furrow::apps::cli {
namespace {

struct InfoArgs {
  std::string bag;
};

struct TrajectoryArgs {
  std::string bag, topic, out;
  std::string format = datasets::FormatName(datasets::TrajectoryFormat::kTum);
  int gnss_min_status = 0;
};

int RunInfo(const InfoArgs& args) {
  const datasets::BagInfo info = datasets::ReadBagInfo(args.bag);
  std::cout << datasets::FormatBagInfo(info);
  for (const std::string& w : info.warnings)
    std::cerr << "bag: warning: " << w << "\n";
  return 0;
}

int RunTrajectory(const TrajectoryArgs& args) {
  const datasets::TrajectoryFormat format =
      ParseName("--format", "trajectory format", datasets::kTrajectoryFormatNames, args.format);
  if (args.gnss_min_status < -1 || args.gnss_min_status > 2) {
    throw InputError("--gnss-min-status", "", "must be -1, 0, 1 or 2");
  }
  const datasets::PoseTopic poses =
      datasets::ReadPoseTopic(args.bag, args.topic, args.gnss_min_status);
  for (const std::string& w : poses.warnings)
    std::cerr << "bag: warning: " << w << "\n";
  datasets::WriteTrajectory(args.out, poses.poses, format);
  std::cout << "bag: " << poses.poses.size() << " poses of " << args.topic << " (" << poses.type
            << ") written to " << args.out << " (" << datasets::FormatName(format) << ")";
  if (poses.position_only) {
    std::printf(", east-north-up of lat %.9f lon %.9f alt %.3f; rotations identity",
                poses.enu_origin.latitude_deg, poses.enu_origin.longitude_deg,
                poses.enu_origin.altitude_m);
  }
  std::cout << "\n";
  return 0;
}

}  // namespace

Runner AddBagCommand(CLI::App& app) {
  CLI::App* sub = app.add_subcommand(
      "bag", std::string("ROS1 bags: info, trajectory") +
                 (datasets::RosbagSupported()
                      ? ""
                      : " (not in this build: " + datasets::RosbagHowToEnable() + ")"));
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
  t->add_option("--format", trajectory->format, Alternatives(datasets::kTrajectoryFormatNames))
      ->capture_default_str();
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
