// Fuzz target: ROS stereo calibration YAML (FieldSAFE's fs_stereo_parameters.yaml layout: K, D,
// R, P per camera), read and turned into rectification maps as LoadCameraFile does for a
// ros_stereo file (config::LoadRosStereoCalibration, then RectifyFromRos).
#include "common.hpp"
#include "furrow/config/camera_files.hpp"
#include "furrow/core/errors.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const furrow::fuzz::TempFolder folder("calib_ros");
  const std::string path = folder.Write("stereo.yaml", furrow::fuzz::Input(data, size));
  try {
    furrow::datasets::detail::RectifyFromRos(furrow::config::LoadRosStereoCalibration(path), path,
                                             "left camera", "right camera");
  } catch (const furrow::InputError&) {
  }
  return 0;
}
