// Options and helpers shared by several subcommands (commands.hpp).
#include <cstdlib>
#include <filesystem>

#include "commands/commands.hpp"
#include "furrow/core/errors.hpp"
#include "furrow/datasets/rosbag.hpp"

namespace furrow::apps::cli {

void AddBagTopicOptions(CLI::App* sub, datasets::BagTopics* topics) {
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

void RequireBagForTopics(const std::string& path, const datasets::BagTopics& topics) {
  const bool any = !topics.left.empty() || !topics.right.empty() || !topics.left_info.empty() ||
                   !topics.right_info.empty() || !topics.ground_truth.empty() ||
                   topics.images != "auto";
  if (any && !datasets::LooksLikeRosbag(path) &&
      std::filesystem::path(path).extension() != ".bag") {
    throw InputError(path, "",
                     "--left, --right, --left-info, --right-info and --gt-topic are for ROS "
                     "bags, and this is not one");
  }
}

std::string ResolveVocabulary(const std::string& option) {
  std::string path = option, source = "--vocab";
  if (path.empty()) {
    const char* env = std::getenv("FURROW_VOCAB");
    if (env != nullptr && *env != '\0') {
      path = env, source = "$FURROW_VOCAB";
    } else {
      path = FURROW_DEFAULT_VOCAB, source = "the default vocabulary";
    }
  }
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw InputError(path, "",
                     "vocabulary not found (" + source +
                         "); give --vocab FILE or set FURROW_VOCAB (furrow vocab train makes one)");
  }
  return path;
}

std::string Alternatives(const std::vector<std::string>& names) {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) {
    out += (i == 0 ? "" : i + 1 == names.size() ? " or " : ", ") + names[i];
  }
  return out;
}

void ThrowUnknownName(const std::string& option, const std::string& what, const std::string& text,
                      const std::vector<std::string>& names) {
  throw InputError(option, "",
                   "unknown " + what + " '" + text + "' (expected " + Alternatives(names) + ")");
}

}  // namespace furrow::apps::cli
