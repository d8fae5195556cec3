// Fuzz target: EuRoC sensor.yaml (config::LoadEurocSensor), and the rig of two of them rectified
// as OpenEuroc does (LoadEurocRig, RectifyRig). Input: cam0's sensor.yaml, then optionally
// kPartSeparator and cam1's (cam0's own when absent: a zero baseline).
#include "common.hpp"
#include "furrow/config/camera_files.hpp"
#include "furrow/core/errors.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const furrow::fuzz::TempFolder folder("calib_euroc");
  std::vector<bool> present;
  const auto parts = furrow::fuzz::SplitParts(furrow::fuzz::Input(data, size), 2, &present);
  const std::string cam0 = folder.Write("cam0/sensor.yaml", parts[0]);
  const std::string cam1 = present[1] ? folder.Write("cam1/sensor.yaml", parts[1]) : cam0;
  try {
    int width = 0, height = 0;
    furrow::Pose T_B_S;
    furrow::config::LoadEurocSensor(cam0, &width, &height, &T_B_S);
    const furrow::config::RawStereoRig rig = furrow::config::LoadEurocRig(cam0, cam1);
    furrow::datasets::detail::RectifyRig(rig, 0.0, cam1, "T_BS");
  } catch (const furrow::InputError&) {
  }
  return 0;
}
