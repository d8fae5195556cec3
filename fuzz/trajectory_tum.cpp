// Fuzz target: the TUM trajectory reader (datasets::ReadTrajectory, as `furrow eval` and the
// ground-truth loader call it), and format detection on the same file.
#include "furrow/core/errors.hpp"
#include "furrow/datasets/trajectory_io.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const furrow::fuzz::TempFolder folder("trajectory_tum");
  const std::string path = folder.Write("trajectory.tum", furrow::fuzz::Input(data, size));
  using furrow::datasets::TrajectoryFormat;
  try {
    furrow::datasets::ReadTrajectory(path, TrajectoryFormat::kTum);
  } catch (const furrow::InputError&) {
  }
  try {
    furrow::datasets::ReadTrajectoryAuto(path);
  } catch (const furrow::InputError&) {
  }
  return 0;
}
