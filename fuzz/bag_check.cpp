// Fuzz target: furrow's own ROS1 bag checker alone (bag::CheckBag, datasets/src/bag/bag_check.cpp),
// which walks every record of a bag before rosbag_storage may open it. The rosbag target runs it
// too, but rosbag_storage loads its plugin on every open (dlopen and dlclose); alone the checker
// takes more than ten times as many inputs a second (2,800 against 215 under ASan). Seeds: the
// rosbag target's (corpus/rosbag and regressions/rosbag).
#include "bag/bag_check.hpp"
#include "furrow/core/errors.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const furrow::fuzz::TempFolder folder("bag_check");
  const std::string path = folder.Write("fuzz.bag", furrow::fuzz::Input(data, size));
  try {
    furrow::datasets::bag::CheckBag(path);
  } catch (const furrow::InputError&) {
  }
  return 0;
}
