#include <filesystem>

#include "common.hpp"
#include "furrow/core/errors.hpp"
#include "furrow/datasets/rosbag.hpp"

namespace furrow::datasets {

std::unique_ptr<Dataset> OpenDataset(const std::string& path, const DatasetOptions& options) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::is_regular_file(path, ec)) {
    if (LooksLikeRosbag(path) || fs::path(path).extension() == ".bag") {
      return OpenBag(path, options);
    }
    throw InputError(path, "",
                     "not a dataset: a file that is not a ROS bag (it does not start with "
                     "\"#ROSBAG V\"); a dataset is a folder or a ROS1 bag");
  }
  detail::RequireFolder(path, "dataset folder");
  const fs::path root(path);
  if (fs::is_directory(root / "mav0", ec)) return OpenEuroc(path, options);
  if (fs::is_directory(root / "image_0", ec)) return OpenKitti(path, options);
  if (fs::is_directory(root / "image_00", ec)) return OpenKittiRaw(path, options);
  if (fs::is_directory(root / "left", ec) && fs::exists(root / "times.txt", ec)) {
    return OpenFurrowLog(path, options);
  }
  throw InputError(path, "",
                   "not a dataset folder: looked for mav0/ (EuRoC ASL), image_0/ (KITTI "
                   "odometry), image_00/ (KITTI raw) and left/ with times.txt (furrow log)");
}

}  // namespace furrow::datasets
