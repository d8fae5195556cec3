// Fuzz target: KITTI raw calib_cam_to_cam.txt, read as OpenKittiRaw reads a drive folder (sizes,
// K, D, R_rect, P_rect of cameras 00 and 01, then rectification maps for the images).
#include "drive_fixture.hpp"
#include "furrow/core/errors.hpp"
#include "furrow/datasets/dataset.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const furrow::fuzz::TempFolder folder("calib_kitti_raw");
  static const bool written = (furrow::fuzz::WriteKittiRawDrive(folder), true);
  (void)written;
  folder.Write("calib_cam_to_cam.txt", furrow::fuzz::Input(data, size));
  try {
    furrow::datasets::OpenKittiRaw(folder.path().string());
  } catch (const furrow::InputError&) {
  }
  return 0;
}
