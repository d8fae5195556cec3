// Fuzz target: a furrow log's (and KITTI's) times.txt (datasets::ReadTimes).
#include "furrow/core/errors.hpp"
#include "furrow/datasets/trajectory_io.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const furrow::fuzz::TempFolder folder("times");
  const std::string path = folder.Write("times.txt", furrow::fuzz::Input(data, size));
  try {
    furrow::datasets::ReadTimes(path);
  } catch (const furrow::InputError&) {
  }
  return 0;
}
