// Fuzz target: the KITTI trajectory reader (datasets::ReadTrajectory) with and without a times
// file. Input: the poses file, then optionally kPartSeparator and the times file.
#include "furrow/core/errors.hpp"
#include "furrow/datasets/trajectory_io.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const furrow::fuzz::TempFolder folder("trajectory_kitti");
  std::vector<bool> present;
  const auto parts = furrow::fuzz::SplitParts(furrow::fuzz::Input(data, size), 2, &present);
  const std::string poses = folder.Write("poses.txt", parts[0]);
  using furrow::datasets::TrajectoryFormat;
  try {
    furrow::datasets::ReadTrajectory(poses, TrajectoryFormat::kKitti);
  } catch (const furrow::InputError&) {
  }
  if (!present[1]) return 0;
  const std::string times = folder.Write("times.txt", parts[1]);
  try {
    furrow::datasets::ReadTrajectory(poses, TrajectoryFormat::kKitti, times);
  } catch (const furrow::InputError&) {
  }
  return 0;
}
