// A seeded mutation test on the real evo example bag (../shared/data/rosbag): copies with 1-3
// bytes flipped (anywhere, or in a record header, where damage matters most) or cut short, each
// read as `bag info` and `bag trajectory --topic groundtruth` would. Every mutant reads or is an
// InputError naming the file; none crashes (this runs under ASan/UBSan in CI). FURROW_BAG_MUTANTS
// sets how many: 16 in the unit tests (4 s under ASan), 400 in the e2e build of this file.
#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "bag_bytes.hpp"
#include "dataset_fixtures.hpp"
#include "furrow/core/errors.hpp"
#include "furrow/datasets/rosbag.hpp"

#ifndef FURROW_BAG_MUTANTS
#define FURROW_BAG_MUTANTS 16
#endif
// The e2e build names its suite apart, so CTest keeps the two tests (and their labels) apart.
#ifndef FURROW_BAG_MUTATION_SUITE
#define FURROW_BAG_MUTATION_SUITE BagMutation
#endif

namespace furrow::datasets::testing {
namespace {

constexpr char kEvoExampleBag[] = "../shared/data/rosbag/evo_ROS_example.bag";

/// [first byte, first data byte) of every record header, top level and inside the chunks.
std::vector<std::pair<std::size_t, std::size_t>> HeaderRanges(const std::string& bag) {
  std::vector<std::pair<std::size_t, std::size_t>> out;
  for (const BagRecord& r : BagRecords(bag, 13, bag.size())) {
    out.emplace_back(r.pos, r.data_at);
    if (r.op != 0x05) continue;
    for (const BagRecord& inner : BagRecords(bag, r.data_at, r.data_at + r.data_len))
      out.emplace_back(inner.pos, inner.data_at);
  }
  return out;
}

TEST(FURROW_BAG_MUTATION_SUITE, EvoExampleMutantsReadOrAreInputErrors) {
  if (!fs::exists(kEvoExampleBag)) GTEST_SKIP() << kEvoExampleBag << " is absent";
  const std::string valid = Slurp(kEvoExampleBag);
  const auto headers = HeaderRanges(valid);
  ASSERT_GT(headers.size(), 26566u);
  TempDir dir;
  const std::string path = dir / "mutant.bag";
  std::mt19937_64 rng(20261225);
  std::size_t read = 0, cut = 0, rejected = 0;
  for (int k = 0; k < FURROW_BAG_MUTANTS; ++k) {
    std::string bytes = valid;
    const int kind = k % 4;  // 0 anywhere, 1-2 in a record header, 3 cut short (and flipped)
    if (kind == 3) bytes.resize(13 + rng() % (valid.size() - 13));
    const int flips = 1 + static_cast<int>(rng() % 3);
    for (int f = 0; f < flips; ++f) {
      std::size_t at = rng() % bytes.size();
      if (kind == 1 || kind == 2) {
        const auto& [from, to] = headers[rng() % headers.size()];
        at = from + rng() % (to - from);
      }
      if (at < bytes.size()) bytes[at] = static_cast<char>(bytes[at] ^ (1 + rng() % 255));
    }
    Spit(path, bytes);
    try {
      const BagInfo info = ReadBagInfo(path);
      ReadPoseTopic(path, "groundtruth", 0);
      ++(info.indexed ? read : cut);
    } catch (const InputError& e) {
      EXPECT_TRUE(Contains(e.what(), {path + ":"})) << k;
      ++rejected;
    }
  }
  std::printf("%d mutants: %zu read, %zu read as cut short, %zu InputError\n", FURROW_BAG_MUTANTS,
              read, cut, rejected);
  EXPECT_GT(rejected, static_cast<std::size_t>(FURROW_BAG_MUTANTS) / 4);
  EXPECT_GT(read + cut, 0u);
}

}  // namespace
}  // namespace furrow::datasets::testing
