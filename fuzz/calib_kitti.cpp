// Fuzz target: KITTI odometry calib.txt (P0, P1), read as OpenKitti reads a sequence folder.
#include "drive_fixture.hpp"
#include "furrow/core/errors.hpp"
#include "furrow/datasets/dataset.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const furrow::fuzz::TempFolder folder("calib_kitti");
  static const bool written = (furrow::fuzz::WriteKittiSequence(folder), true);
  (void)written;
  folder.Write("calib.txt", furrow::fuzz::Input(data, size));
  try {
    furrow::datasets::OpenKitti(folder.path().string());
  } catch (const furrow::InputError&) {
  }
  return 0;
}
