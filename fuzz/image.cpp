// Fuzz target: image decoding as the log readers do it: a file read as 8-bit gray with its size
// checked (datasets' LoadGray, for furrow logs, KITTI, EuRoC). A bag's CompressedImage is decoded
// by the bag reader itself (cv::imdecode in datasets/src/bag/bag_dataset.cpp), which the rosbag
// target reaches; regressions/image/*.pending are its findings there, to add here once that
// decoding is callable on its own.
#include "common.hpp"
#include "furrow/core/errors.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const furrow::fuzz::TempFolder folder("image");
  const std::string path = folder.Write("000000.png", furrow::fuzz::Input(data, size));
  try {
    furrow::datasets::detail::LoadGray(path, cv::Size(32, 16));
  } catch (const furrow::InputError&) {
  }
  return 0;
}
