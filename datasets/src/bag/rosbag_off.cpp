// rosbag.hpp and OpenBag in a build without ROS1 bag support (cmake/FurrowRosbag.cmake found no
// rosbag_storage): every call says how to get it.
#include "furrow/core/errors.hpp"
#include "furrow/datasets/dataset.hpp"
#include "furrow/datasets/rosbag.hpp"

namespace furrow::datasets {
namespace {

[[noreturn]] void Unavailable(const std::string& path) {
  throw UnavailableError(path + ": this furrow was built without ROS1 bag support; " +
                         RosbagHowToEnable());
}

}  // namespace

bool RosbagSupported() {
  return false;
}
BagInfo ReadBagInfo(const std::string& path) {
  Unavailable(path);
}
PoseTopic ReadPoseTopic(const std::string& path, const std::string&, int) {
  Unavailable(path);
}
std::unique_ptr<Dataset> OpenBag(const std::string& path, const DatasetOptions&) {
  Unavailable(path);
}

}  // namespace furrow::datasets
