// Fuzz target: the EuRoC csv trajectory reader (datasets::ReadTrajectory, as `furrow eval` and
// the EuRoC ground-truth loader call it).
#include "furrow/core/errors.hpp"
#include "furrow/datasets/trajectory_io.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const furrow::fuzz::TempFolder folder("trajectory_euroc");
  const std::string path = folder.Write("data.csv", furrow::fuzz::Input(data, size));
  try {
    furrow::datasets::ReadTrajectory(path, furrow::datasets::TrajectoryFormat::kEuroc);
  } catch (const furrow::InputError&) {
  }
  return 0;
}
