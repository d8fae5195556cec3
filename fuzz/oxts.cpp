// Fuzz target: KITTI raw OXTS records and their timestamps.txt, read as OpenKittiRaw turns them
// into ground truth (datasets/src/kitti_raw.cpp). Input: oxts/data/0000000000.txt, then
// optionally kPartSeparator and 0000000001.txt, then kPartSeparator and oxts/timestamps.txt
// (the fixture's valid files where absent).
#include "drive_fixture.hpp"
#include "furrow/core/errors.hpp"
#include "furrow/datasets/dataset.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace furrow::fuzz;
  static const TempFolder folder("oxts");
  static const bool written = (WriteKittiRawDrive(folder), true);
  (void)written;
  std::vector<bool> present;
  const auto parts = SplitParts(Input(data, size), 3, &present);
  folder.Write("oxts/data/0000000000.txt", parts[0]);
  folder.Write("oxts/data/0000000001.txt", present[1] ? parts[1] : kOxtsRecord1);
  folder.Write("oxts/timestamps.txt", present[2] ? parts[2] : kOxtsStamps);
  try {
    furrow::datasets::OpenKittiRaw(folder.path().string());
  } catch (const furrow::InputError&) {
  }
  return 0;
}
