// DBoW3 binary vocabularies: the writer's byte layout, a round trip through disk and through
// `furrow vocab`'s formats, and clear rejection of compressed, truncated or malformed files.
#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include "support/temp_dir.hpp"
#include "test_util.hpp"

namespace furrow::vocab {
namespace {

Vocabulary TrainedDbow3() {
  std::mt19937_64 rng(7);
  std::vector<Descriptors> images(10);
  for (auto& image : images) {
    for (int i = 0; i < 60; ++i)
      image.push_back(test::RandomDescriptor(rng));
  }
  TrainingOptions o;
  o.k = 3;
  o.L = 2;
  return Train(images, o, rng);
}

std::string Dbow3ErrorOf(const std::string& bytes) {
  try {
    ParseDbow3(bytes, "v.dbow3");
  } catch (const InputError& e) {
    return e.what();
  }
  return "accepted";
}

template <typename T>
T BytesAt(const std::string& bytes, std::size_t offset) {
  T v;
  std::memcpy(&v, bytes.data() + offset, sizeof(T));
  return v;
}

TEST(Dbow3, WriterLayoutIsDbow3s) {
  const Vocabulary voc = TrainedDbow3();
  const std::string bytes = FormatDbow3(voc);
  EXPECT_EQ(BytesAt<std::uint64_t>(bytes, 0), 88877711233ULL);
  EXPECT_EQ(BytesAt<std::uint8_t>(bytes, 8), 0u);  // uncompressed
  EXPECT_EQ(BytesAt<std::uint32_t>(bytes, 9), voc.NodeCount());
  EXPECT_EQ(BytesAt<std::int32_t>(bytes, 13), 3);  // k
  EXPECT_EQ(BytesAt<std::int32_t>(bytes, 17), 2);  // L
  // The first node: id 1, parent 0, weight, 32 x 1 CV_8U descriptor.
  EXPECT_EQ(BytesAt<std::uint32_t>(bytes, 29), 1u);
  EXPECT_EQ(BytesAt<std::uint32_t>(bytes, 33), 0u);
  EXPECT_EQ(BytesAt<std::int32_t>(bytes, 45), 32);
  EXPECT_EQ(BytesAt<std::int32_t>(bytes, 49), 1);
  EXPECT_EQ(BytesAt<std::int32_t>(bytes, 53), 0);
  const std::size_t words_at = 29 + (voc.NodeCount() - 1) * 60;
  EXPECT_EQ(BytesAt<std::uint32_t>(bytes, words_at), voc.WordCount());
  EXPECT_EQ(bytes.size(), words_at + 4 + 8 * voc.WordCount());
}

TEST(Dbow3, RoundTripsThroughDiskAndTheOtherFormats) {
  const Vocabulary voc = TrainedDbow3();
  furrow::testing::TempDir dir;
  WriteVocabulary(voc, dir.File("v.dbow3"), FormatFromPath("v.dbow3"));
  const Vocabulary back = ReadVocabulary(dir.File("v.dbow3"));
  EXPECT_EQ(FormatText(back), FormatText(voc));
  EXPECT_EQ(VocabularyChecksum(back), VocabularyChecksum(voc));
  // Nodes in another order (DBoW3 writes them depth first) read the same.
  std::string bytes = FormatDbow3(voc);
  const std::size_t first = 29, last = 29 + (voc.NodeCount() - 2) * 60;
  std::string a = bytes.substr(first, 60), b = bytes.substr(last, 60);
  bytes.replace(first, 60, b);
  bytes.replace(last, 60, a);
  EXPECT_EQ(FormatText(ParseDbow3(bytes, "shuffled.dbow3")), FormatText(voc));
}

TEST(Dbow3, RejectsCompressedTruncatedAndMalformedFiles) {
  const std::string good = FormatDbow3(TrainedDbow3());
  const auto with = [&](std::size_t offset, const std::string& patch) {
    std::string b = good;
    b.replace(offset, patch.size(), patch);
    return Dbow3ErrorOf(b);
  };
  const auto Contains = [](const std::string& s, const std::string& part) {
    return s.find(part) != std::string::npos;
  };
  EXPECT_TRUE(Contains(with(0, std::string("XXXXXXXX")), "not a DBoW3 binary vocabulary"));
  EXPECT_TRUE(Contains(with(8, std::string(1, '\x01')), "QuickLZ-compressed DBoW3 file"));
  EXPECT_TRUE(Contains(with(8, std::string(1, '\x07')), "compression flag"));
  EXPECT_TRUE(Contains(Dbow3ErrorOf(good.substr(0, good.size() - 3)), "file ends inside"));
  EXPECT_TRUE(Contains(Dbow3ErrorOf(good.substr(0, 20)), "do not fit in the file"));
  EXPECT_TRUE(Contains(Dbow3ErrorOf(good + "x"), "1 bytes after the last word"));
  const std::string type5("\x05\x00\x00\x00", 4);
  EXPECT_TRUE(Contains(with(53, type5), "only binary ORB descriptors"));
  const std::string id0("\x00\x00\x00\x00", 4);
  EXPECT_TRUE(Contains(with(29, id0), "node id 0 repeated or out of range"));
  const std::string nan_weight("\x00\x00\x00\x00\x00\x00\xf8\x7f", 8);
  EXPECT_TRUE(Contains(with(37, nan_weight), "weight must be a finite number"));
  const std::string scoring9("\x09\x00\x00\x00", 4);
  EXPECT_TRUE(Contains(with(21, scoring9), "scoring type out of range"));
  std::string wrong_word = good;
  const std::size_t words_at = wrong_word.size() - 8 * TrainedDbow3().WordCount();
  wrong_word[words_at] = '\x05';  // word 0 names word 5
  EXPECT_TRUE(Contains(Dbow3ErrorOf(wrong_word), "differs from DBoW2's numbering"));
  EXPECT_TRUE(Contains(Dbow3ErrorOf(good.substr(0, 8)), "byte 8"));
}

}  // namespace
}  // namespace furrow::vocab
