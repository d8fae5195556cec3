// Fuzz target: furrow's camera files (a furrow log's calib.yaml, config/cameras/*.yaml: models
// rectified_stereo and raw_stereo), read as the dataset readers read --calib: LoadCameraFile,
// which rectifies a raw rig with OpenCV.
#include "common.hpp"
#include "furrow/core/errors.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const furrow::fuzz::TempFolder folder("calib_furrow");
  const std::string path = folder.Write("calib.yaml", furrow::fuzz::Input(data, size));
  try {
    furrow::datasets::detail::LoadCameraFile(path, 0.0);
  } catch (const furrow::InputError&) {
  }
  return 0;
}
