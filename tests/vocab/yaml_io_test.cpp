// DBoW2 YAML vocabularies: the shipped small ORB vocabulary from ../shared/data (skipped when
// absent), our own writer's round trip (YAML, XML, gzip), the block style, gzip streams, and
// malformed files with the line and key in the message.
#include <gtest/gtest.h>
#include <zlib.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "support/temp_dir.hpp"
#include "test_util.hpp"

namespace furrow::vocab {
namespace {

namespace fs = std::filesystem;

fs::path SourceDir() {
  const char* src = std::getenv("FURROW_SOURCE_DIR");
  return src != nullptr ? fs::path(src) : fs::current_path();
}

std::string SharedData(const std::string& rel) {
  return (SourceDir() / ".." / "shared" / "data" / rel).string();
}

std::string FirstBytes(const std::string& path, std::size_t n) {
  std::ifstream in(path, std::ios::binary);
  std::string bytes(n, '\0');
  in.read(bytes.data(), static_cast<std::streamsize>(n));
  bytes.resize(static_cast<std::size_t>(in.gcount()));
  return bytes;
}

/// `text` as one gzip member.
std::string Gzip(const std::string& text) {
  z_stream z{};
  EXPECT_EQ(deflateInit2(&z, 6, Z_DEFLATED, 16 + MAX_WBITS, 8, Z_DEFAULT_STRATEGY), Z_OK);
  std::string out(deflateBound(&z, text.size()), '\0');
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(text.data()));
  z.avail_in = static_cast<uInt>(text.size());
  z.next_out = reinterpret_cast<Bytef*>(out.data());
  z.avail_out = static_cast<uInt>(out.size());
  EXPECT_EQ(deflate(&z, Z_FINISH), Z_STREAM_END);
  out.resize(z.total_out);
  deflateEnd(&z);
  return out;
}

class YamlTest : public ::testing::Test {
 protected:
  std::string Write(const std::string& name, const std::string& text) const {
    return dir_.Write(name, text);
  }
  std::string ErrorOf(const std::string& text) const {
    try {
      ReadVocabulary(Write("bad.yml", text));
    } catch (const InputError& e) {
      return e.what();
    }
    return "accepted";
  }
  furrow::testing::TempDir dir_;
};

std::string Desc(int first = 0) {
  std::string s;
  for (int j = 0; j < 32; ++j)
    s += std::to_string(j == 0 ? first : 0) + " ";
  return s;
}

/// A two-word DBoW2 file; `node2` replaces the second node's fields.
std::string Yaml(const std::string& node2 = "", const std::string& words = "") {
  const std::string n2 =
      node2.empty() ? "nodeId:2, parentId:0, weight:1.5, descriptor:\"" + Desc(255) + "\"" : node2;
  const std::string w =
      words.empty() ? "      - { wordId:0, nodeId:1 }\n      - { wordId:1, nodeId:2 }\n" : words;
  return "%YAML:1.0\n---\nvocabulary:\n   k: 2\n   L: 1\n   scoringType: 0\n   weightingType: 0\n"
         "   nodes:\n      - { nodeId:1, parentId:0, weight:0.5, descriptor:\"" +
         Desc() +
         "\" }\n"
         "      - { " +
         n2 + " }\n   words:\n" + w;
}

TEST_F(YamlTest, ReadsDbow2SmallVocabulary) {
  const std::string path = SharedData("vocab/dbow2_small_voc.yml.gz");
  if (!fs::exists(path)) GTEST_SKIP() << "test data not found: " << path;
  const Vocabulary voc = ReadVocabulary(path);
  EXPECT_EQ(voc.params().k, 9);
  EXPECT_EQ(voc.params().L, 3);
  EXPECT_EQ(voc.params().scoring, Scoring::kL1);
  EXPECT_EQ(voc.params().weighting, Weighting::kTfIdf);
  EXPECT_EQ(voc.WordCount(), 692U);  // wordId 0..691 in the file
  // Same vocabulary through text and binary: same checksum, same transforms.
  const Vocabulary via_text = ParseText(FormatText(voc), "t.txt");
  const Vocabulary via_binary = ParseBinary(FormatBinary(voc), "t.fvoc");
  EXPECT_EQ(VocabularyChecksum(via_text), VocabularyChecksum(voc));
  std::mt19937_64 rng(4);
  Descriptors ds;
  for (int i = 0; i < 500; ++i) {
    const NodeId n = static_cast<NodeId>(1 + rng() % (voc.NodeCount() - 1));
    ds.push_back(test::Perturb(voc.nodes().descriptor[n], 10, rng));
  }
  const BowFeatures bf = voc.Transform(ds, 2);
  EXPECT_FALSE(bf.bow.empty());
  EXPECT_EQ(via_text.Transform(ds, 2).bow, bf.bow);
  EXPECT_EQ(via_binary.Transform(ds, 2).features, bf.features);
  // And our YAML writer gives it back.
  WriteVocabulary(voc, dir_.File("copy.yml.gz"), VocabFormat::kYaml);
  EXPECT_EQ(FormatBinary(ReadVocabulary(dir_.File("copy.yml.gz"))), FormatBinary(voc));
}

TEST_F(YamlTest, WriterRoundTrip) {
  const Vocabulary voc(test::SmallTree());
  const std::string p = dir_.File("small.yml");
  WriteVocabulary(voc, p, VocabFormat::kYaml);
  EXPECT_EQ(FormatBinary(ReadVocabulary(p)), FormatBinary(voc));
  EXPECT_EQ(ReadVocabulary(Write("ok.yml", Yaml())).WordCount(), 2U);
}

TEST_F(YamlTest, ReadsOpenCvXmlAndTheBlockStyle) {
  const Vocabulary voc(test::SmallTree());
  const std::string xml = dir_.File("small.xml");
  WriteVocabulary(voc, xml, VocabFormat::kYaml);  // cv::FileStorage's XML
  ASSERT_EQ(FirstBytes(xml, 5), "<?xml");
  EXPECT_EQ(FormatBinary(ReadVocabulary(xml)), FormatBinary(voc));
  // The same two-word file with every node a block mapping, as a YAML library writes it.
  std::string block = Yaml();
  for (const char* field : {"parentId", "weight", "descriptor", "nodeId"}) {
    for (std::size_t at = block.find(std::string(", ") + field + ":"); at != std::string::npos;
         at = block.find(std::string(", ") + field + ":", at)) {
      block.replace(at, 2, "\n        ");
    }
  }
  for (std::size_t at = block.find("{ "); at != std::string::npos; at = block.find("{ ", at))
    block.erase(at, 2);
  for (std::size_t at = block.find(" }"); at != std::string::npos; at = block.find(" }", at))
    block.erase(at, 2);
  for (const char* field : {"nodeId:", "parentId:", "weight:", "descriptor:", "wordId:"}) {
    const std::string f(field);
    for (std::size_t at = block.find(f); at != std::string::npos; at = block.find(f, at + 1))
      block.insert(at + f.size(), " ");
  }
  ASSERT_NE(block.find("      - nodeId: 1\n        parentId: 0\n"), std::string::npos) << block;
  EXPECT_EQ(FormatText(ReadVocabulary(Write("block.yml", block))),
            FormatText(ReadVocabulary(Write("flow.yml", Yaml()))));
}

TEST_F(YamlTest, ReadsGzipMembersAndNamesDamagedStreams) {
  const std::string text = Yaml();
  const std::string one = Write("one.yml.gz", Gzip(text));
  const std::string expected = FormatText(ReadVocabulary(Write("plain.yml", text)));
  EXPECT_EQ(FormatText(ReadVocabulary(one)), expected);
  // Two members, as `cat a.gz b.gz` makes: one text.
  const std::size_t half = text.size() / 2;
  EXPECT_EQ(FormatText(ReadVocabulary(
                Write("two.yml.gz", Gzip(text.substr(0, half)) + Gzip(text.substr(half))))),
            expected);
  const std::string gz = Gzip(text);
  EXPECT_NE(ErrorOf(gz.substr(0, gz.size() / 2)).find("bad.yml: the gzip stream ends early"),
            std::string::npos)
      << ErrorOf(gz.substr(0, gz.size() / 2));
  EXPECT_NE(ErrorOf(gz + "junk").find("bad.yml: 4 bytes after the end of the gzip stream"),
            std::string::npos);
  std::string damaged = gz;
  damaged[12] = static_cast<char>(damaged[12] ^ 0x5a);
  EXPECT_NE(ErrorOf(damaged).find("bad.yml"), std::string::npos) << ErrorOf(damaged);
  EXPECT_EQ(ErrorOf(damaged).find('\n'), std::string::npos);
}

TEST_F(YamlTest, TheFileThatHungOpenCvIsAnErrorWithItsLine) {
  // Issue 19: cv::FileStorage never returned on this damaged DBoW2 file (a fuzz finding).
  const std::string path =
      (SourceDir() / "fuzz" / "regressions" / "vocab_yaml" / "opencv_parser_hang.yml").string();
  ASSERT_TRUE(fs::exists(path)) << path;
  try {
    ReadVocabulary(path);
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("opencv_parser_hang.yml:line "), std::string::npos)
        << e.what();
  }
}

TEST_F(YamlTest, ReadsDbow3DescriptorStrings) {
  // DBoW3 writes the DBoW2 layout with "dbw3 TYPE COLS" before each descriptor's values.
  std::string dbow3 = Yaml();
  for (std::size_t at = dbow3.find("descriptor:\""); at != std::string::npos;
       at = dbow3.find("descriptor:\"", at + 1)) {
    dbow3.insert(at + 12, "dbw3 0 32 ");
  }
  ASSERT_NE(dbow3.find("dbw3 0 32 255 "), std::string::npos);
  const Vocabulary a = ReadVocabulary(Write("dbow2.yml", Yaml()));
  const Vocabulary b = ReadVocabulary(Write("dbow3.yml", dbow3));
  EXPECT_EQ(FormatText(a), FormatText(b));

  const auto with = [&](const std::string& head) {
    std::string text = Yaml();
    text.insert(text.find("descriptor:\"") + 12, head);
    return ErrorOf(text);
  };
  EXPECT_NE(with("dbw3 5 32 ").find("OpenCV type 5: only binary"), std::string::npos)
      << with("dbw3 5 32 ");
  EXPECT_NE(with("dbw3 0 61 ").find("61 bytes: ORB descriptors have 32"), std::string::npos);
  EXPECT_NE(with("dbw3 x ").find("needs its type and column count"), std::string::npos);
  EXPECT_NE(with("dbw3 0 32 ").find("accepted"), std::string::npos);
}

TEST_F(YamlTest, RejectsMalformed) {
  EXPECT_NE(ErrorOf("%YAML:1.0\n---\nother: 1\n").find("key vocabulary: missing"),
            std::string::npos);
  EXPECT_NE(ErrorOf("%YAML:1.0\n---\nvocabulary: [\n").find("bad.yml"), std::string::npos);
  const std::string byte =
      ErrorOf(Yaml("nodeId:2, parentId:0, weight:1.5, descriptor:\"" + Desc(256) + "\""));
  EXPECT_NE(byte.find("key vocabulary.nodes[1].descriptor: descriptor byte 0 = 256 out of range"),
            std::string::npos)
      << byte;
  const std::string parent =
      ErrorOf(Yaml("nodeId:2, parentId:7, weight:1.5, descriptor:\"" + Desc() + "\""));
  EXPECT_NE(parent.find("key vocabulary.nodes[1].parentId: parent id 7 out of range"),
            std::string::npos)
      << parent;
  const std::string id =
      ErrorOf(Yaml("nodeId:1, parentId:0, weight:1.5, descriptor:\"" + Desc() + "\""));
  EXPECT_NE(id.find("node id 1 repeated"), std::string::npos) << id;
  const std::string count = ErrorOf(Yaml("nodeId:2, parentId:0, weight:1.5, descriptor:\"1 2 3\""));
  EXPECT_NE(count.find("expected 32 descriptor bytes, found 3"), std::string::npos) << count;
  const std::string words =
      ErrorOf(Yaml("", "      - { wordId:0, nodeId:2 }\n      - { wordId:1, nodeId:1 }\n"));
  EXPECT_NE(words.find("differs from DBoW2's numbering"), std::string::npos) << words;
  const std::string missing = ErrorOf(Yaml("nodeId:2, parentId:0, descriptor:\"" + Desc() + "\""));
  EXPECT_NE(missing.find("vocabulary.nodes[1].weight"), std::string::npos) << missing;
}

TEST_F(YamlTest, NodesOfTheWrongKindNameTheFileNotAnOpenCvAssertion) {
  // Issue 19: a node that is a number, and a key damaged to ":603", gave OpenCV's "isMap()"
  // assertion and "basic_string::_M_create" without the file's name.
  std::string text = Yaml();
  text.replace(text.find("      - { wordId:1, nodeId:2 }"), 30, "      - 7");
  const std::string scalar = ErrorOf(text);
  EXPECT_NE(scalar.find("bad.yml:line 13, key vocabulary.words[1]: not a mapping"),
            std::string::npos)
      << scalar;
  std::string nodes = Yaml();
  nodes.replace(nodes.find("{ nodeId:1"), 10, "12");
  const std::string node = ErrorOf(nodes);
  EXPECT_NE(node.find("bad.yml"), std::string::npos) << node;
  std::string colon = Yaml();
  colon.replace(colon.find("{ nodeId:2"), 10, "{ :603");
  const std::string key = ErrorOf(colon);
  EXPECT_NE(key.find("bad.yml"), std::string::npos) << key;
  EXPECT_EQ(key.find('\n'), std::string::npos) << key;
}

}  // namespace
}  // namespace furrow::vocab
