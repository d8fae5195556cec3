// furrow binary vocabulary: round trips (text -> binary -> text, files on disk), identical
// transforms whichever file, and clear rejection of truncated or corrupted files.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>

#include "support/temp_dir.hpp"
#include "test_util.hpp"

namespace furrow::vocab {
namespace {

Vocabulary TrainedVocabulary(std::mt19937_64& rng) {
  std::vector<Descriptors> images(20);
  const Descriptors seeds = [&] {
    Descriptors s;
    for (int i = 0; i < 40; ++i)
      s.push_back(test::RandomDescriptor(rng));
    return s;
  }();
  for (auto& image : images) {
    for (int i = 0; i < 100; ++i)
      image.push_back(test::Perturb(seeds[rng() % seeds.size()], 20, rng));
  }
  TrainingOptions o;
  o.k = 5;
  o.L = 3;
  return Train(images, o, rng);
}

std::string ErrorOf(const std::string& bytes) {
  try {
    ParseBinary(bytes, "v.fvoc");
  } catch (const InputError& e) {
    return e.what();
  }
  return "accepted";
}

TEST(BinaryFormat, HeaderLayout) {
  const Vocabulary voc(test::SmallTree());
  const std::string bytes = FormatBinary(voc);
  EXPECT_EQ(bytes.substr(0, 8), "FRWVOCAB");
  // 64 header + parents 5 x 4 = 20 -> 24 + 5 x 32 descriptors + 3 x 8 weights.
  EXPECT_EQ(bytes.size(), 64U + 24U + 160U + 24U);
  std::uint32_t fields[8];
  std::memcpy(fields, bytes.data() + 16, sizeof(fields));
  EXPECT_EQ(fields[0], 1U);  // version
  EXPECT_EQ(fields[1], 2U);  // k
  EXPECT_EQ(fields[2], 2U);  // L
  EXPECT_EQ(fields[5], 5U);  // nodes
  EXPECT_EQ(fields[6], 3U);  // words
  std::uint64_t sum;
  std::memcpy(&sum, bytes.data() + 8, 8);
  EXPECT_EQ(sum, VocabularyChecksum(voc));
  EXPECT_EQ(sum, Checksum64(bytes.data() + 16, bytes.size() - 16));
  EXPECT_EQ(ChecksumHex(0x0123456789ABCDEFULL), "0123456789abcdef");
}

TEST(BinaryFormat, RoundTripTextBinaryText) {
  std::mt19937_64 rng(12);
  const Vocabulary voc = TrainedVocabulary(rng);
  const std::string text = FormatText(voc);
  const Vocabulary from_text = ParseText(text, "a.txt");
  const Vocabulary from_binary = ParseBinary(FormatBinary(from_text), "a.fvoc");
  EXPECT_EQ(FormatText(from_binary), text);
  Descriptors query;
  for (int i = 0; i < 300; ++i)
    query.push_back(test::RandomDescriptor(rng));
  EXPECT_EQ(from_binary.Transform(query, 1).bow, voc.Transform(query, 1).bow);
  EXPECT_EQ(from_binary.Transform(query, 1).features, voc.Transform(query, 1).features);
  EXPECT_EQ(from_text.Transform(query), voc.Transform(query));
}

TEST(BinaryFormat, RejectsTruncatedAndCorrupted) {
  const std::string bytes = FormatBinary(Vocabulary(test::SmallTree()));
  EXPECT_NE(ErrorOf(bytes.substr(0, 20)).find("truncated: 20 bytes"), std::string::npos);
  EXPECT_NE(ErrorOf(bytes.substr(0, bytes.size() - 8))
                .find("truncated: 200 payload bytes, the header says 208"),
            std::string::npos)
      << ErrorOf(bytes.substr(0, bytes.size() - 8));
  EXPECT_NE(ErrorOf(bytes + "x").find("trailing bytes"), std::string::npos);
  std::string bad = bytes;
  bad[0] = 'X';
  EXPECT_NE(ErrorOf(bad).find("bad magic"), std::string::npos);
  bad = bytes;
  bad[16] = 2;
  EXPECT_NE(ErrorOf(bad).find("unsupported format version 2"), std::string::npos);
  for (const std::size_t at :
       {std::size_t{20}, std::size_t{70}, std::size_t{130}, bytes.size() - 1}) {
    bad = bytes;
    bad[at] = static_cast<char>(bad[at] ^ 0x10);
    EXPECT_NE(ErrorOf(bad).find("corrupted"), std::string::npos)
        << "byte " << at << ": " << ErrorOf(bad);
  }
  EXPECT_NE(ErrorOf(bytes).find("accepted"), std::string::npos);
}

TEST(VocabularyFiles, FilesByExtension) {
  const furrow::testing::TempDir dir;
  std::mt19937_64 rng(13);
  const Vocabulary voc = TrainedVocabulary(rng);
  WriteVocabulary(voc, dir.File("v.fvoc"), VocabFormat::kBinary);
  WriteVocabulary(voc, dir.File("v.txt"), VocabFormat::kText);
  const Vocabulary b = ReadVocabulary(dir.File("v.fvoc"));
  const Vocabulary t = ReadVocabulary(dir.File("v.txt"));
  EXPECT_EQ(FormatBinary(b), FormatBinary(voc));
  EXPECT_EQ(FormatBinary(t), FormatBinary(voc));
  EXPECT_EQ(FormatFromPath("a/B.FVOC"), VocabFormat::kBinary);
  EXPECT_EQ(FormatFromPath("ORBvoc.txt"), VocabFormat::kText);
  EXPECT_EQ(FormatFromPath("voc.yml.gz"), VocabFormat::kYaml);
  EXPECT_EQ(FormatFromPath("voc.xml"), VocabFormat::kYaml);
  EXPECT_THROW(FormatFromPath("voc.bin"), InputError);
  EXPECT_THROW(ReadVocabulary(dir.File("missing.fvoc")), InputError);
  // A file cut short on disk.
  const std::string bytes = FormatBinary(voc);
  std::ofstream(dir.File("cut.fvoc"), std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  try {
    ReadVocabulary(dir.File("cut.fvoc"));
    ADD_FAILURE() << "accepted a truncated file";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), dir.File("cut.fvoc"));
    EXPECT_NE(e.reason().find("truncated"), std::string::npos);
  }
}

}  // namespace
}  // namespace furrow::vocab
