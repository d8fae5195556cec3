// DBoW3's binary vocabulary (Vocabulary::save to a name that is not .yml), little endian:
//   u64 signature 88877711233 | u8 compressed | u32 nodes (root included)
// then, unless compressed (QuickLZ chunks, not read here):
//   i32 k | i32 L | i32 scoring | i32 weighting
//   nodes - 1 times: u32 id | u32 parent | f64 weight | i32 cols | i32 rows | i32 type | the
//     descriptor's cols * rows bytes (type 0, CV_8U, 32 x 1 for ORB)
//   u32 words, then per word: u32 word id | u32 node id.
// Nodes come in any order (DBoW3 writes them depth first), each with its id. As for DBoW2's
// YAML, ids must give parents before children and words must be the leaves in node-id order.
#include <cmath>
#include <cstring>
#include <vector>

#include "furrow/core/errors.hpp"
#include "furrow/vocab/io.hpp"

namespace furrow::vocab {
namespace {

constexpr std::uint64_t kSignature = 88877711233ULL;
constexpr std::size_t kNodeRecordBytes = 4 + 4 + 8 + 12 + kDescriptorBytes;

/// Bounds-checked little-endian reads; errors name the byte offset.
class Reader {
 public:
  Reader(std::string_view bytes, const std::string& name) : bytes_(bytes), name_(name) {}
  template <typename T>
  T Get(const char* what) {
    if (bytes_.size() - at_ < sizeof(T)) Fail("file ends inside " + std::string(what));
    T value;
    std::memcpy(&value, bytes_.data() + at_, sizeof(T));
    at_ += sizeof(T);
    return value;
  }
  void Bytes(std::uint8_t* out, std::size_t n, const char* what) {
    if (bytes_.size() - at_ < n) Fail("file ends inside " + std::string(what));
    std::memcpy(out, bytes_.data() + at_, n);
    at_ += n;
  }
  std::size_t Left() const { return bytes_.size() - at_; }
  [[noreturn]] void Fail(const std::string& why) const {
    throw InputError(name_, "byte " + std::to_string(at_), why);
  }

 private:
  std::string_view bytes_;
  const std::string& name_;
  std::size_t at_ = 0;
};

template <typename T>
void Put(std::string* out, T value) {
  char raw[sizeof(T)];
  std::memcpy(raw, &value, sizeof(T));
  out->append(raw, sizeof(T));
}

}  // namespace

Vocabulary ParseDbow3(std::string_view bytes, const std::string& name) {
  Reader in(bytes, name);
  if (in.Get<std::uint64_t>("the signature") != kSignature) {
    throw InputError(name, "byte 0", "not a DBoW3 binary vocabulary (signature differs)");
  }
  const auto compressed = in.Get<std::uint8_t>("the compression flag");
  if (compressed > 1) in.Fail("compression flag must be 0 or 1");
  const auto nodes = in.Get<std::uint32_t>("the node count");
  if (compressed == 1) {
    in.Fail(
        "QuickLZ-compressed DBoW3 file: not supported; save it uncompressed "
        "(Vocabulary::save(name, false)) or as YAML (.yml)");
  }
  if (nodes < 2) in.Fail("a vocabulary needs a root and at least one word");
  if ((nodes - 1) > in.Left() / kNodeRecordBytes) {
    in.Fail(std::to_string(nodes) + " nodes do not fit in the file");
  }
  VocabularyNodes t;
  t.params.k = in.Get<std::int32_t>("k");
  t.params.L = in.Get<std::int32_t>("L");
  const auto scoring = in.Get<std::int32_t>("the scoring type");
  const auto weighting = in.Get<std::int32_t>("the weighting type");
  if (scoring < 0 || scoring > 5) in.Fail("scoring type out of range 0..5");
  if (weighting < 0 || weighting > 3) in.Fail("weighting type out of range 0..3");
  t.params.scoring = static_cast<Scoring>(scoring);
  t.params.weighting = static_cast<Weighting>(weighting);
  t.parent.assign(nodes, 0);
  t.descriptor.assign(nodes, Descriptor{});
  t.weight.assign(nodes, 0.0);
  std::vector<bool> seen(nodes, false);
  for (std::uint32_t i = 1; i < nodes; ++i) {
    const auto id = in.Get<std::uint32_t>("a node id");
    const auto parent = in.Get<std::uint32_t>("a parent id");
    const auto weight = in.Get<double>("a node weight");
    if (id < 1 || id >= nodes || seen[id]) {
      in.Fail("node id " + std::to_string(id) + " repeated or out of range 1.." +
              std::to_string(nodes - 1));
    }
    if (parent >= id) {
      in.Fail("node " + std::to_string(id) + ": parent id " + std::to_string(parent) +
              " must be below the node id");
    }
    if (!std::isfinite(weight) || weight < 0.0) {
      in.Fail("node " + std::to_string(id) + ": weight must be a finite number >= 0");
    }
    const auto cols = in.Get<std::int32_t>("a descriptor's columns");
    const auto rows = in.Get<std::int32_t>("a descriptor's rows");
    const auto type = in.Get<std::int32_t>("a descriptor's type");
    if (type != 0 || rows != 1 || cols != kDescriptorBytes) {
      in.Fail("node " + std::to_string(id) + ": descriptor of type " + std::to_string(type) + ", " +
              std::to_string(rows) + "x" + std::to_string(cols) +
              "; only binary ORB descriptors (type 0, 1x32) are supported");
    }
    std::uint8_t raw[kDescriptorBytes];
    in.Bytes(raw, sizeof(raw), "a descriptor");
    seen[id] = true;
    t.parent[id] = static_cast<NodeId>(parent);
    t.weight[id] = weight;
    t.descriptor[id] = DescriptorFromBytes(raw);
  }
  if (const auto issue = CheckTree(t)) {
    throw InputError(name, issue->node == 0 ? "" : "node " + std::to_string(issue->node),
                     issue->reason);
  }
  // Words: the leaves in node-id order, as DBoW2, DBoW3 and Vocabulary number them.
  Vocabulary voc(std::move(t));
  const auto words = in.Get<std::uint32_t>("the word count");
  if (words != voc.WordCount()) {
    in.Fail(std::to_string(words) + " words listed, the tree has " +
            std::to_string(voc.WordCount()) + " leaves");
  }
  for (std::uint32_t w = 0; w < words; ++w) {
    const auto word = in.Get<std::uint32_t>("a word id");
    const auto node = in.Get<std::uint32_t>("a word's node id");
    if (word >= voc.WordCount() || voc.WordNode(word) != node) {
      in.Fail("word " + std::to_string(word) + " -> node " + std::to_string(node) +
              " differs from DBoW2's numbering (leaves in node-id order)");
    }
  }
  if (in.Left() != 0) in.Fail(std::to_string(in.Left()) + " bytes after the last word");
  return voc;
}

std::string FormatDbow3(const Vocabulary& voc) {
  const VocabularyNodes& t = voc.nodes();
  std::string out;
  Put<std::uint64_t>(&out, kSignature);
  Put<std::uint8_t>(&out, 0);  // not compressed
  Put<std::uint32_t>(&out, static_cast<std::uint32_t>(voc.NodeCount()));
  Put<std::int32_t>(&out, t.params.k);
  Put<std::int32_t>(&out, t.params.L);
  Put<std::int32_t>(&out, static_cast<std::int32_t>(t.params.scoring));
  Put<std::int32_t>(&out, static_cast<std::int32_t>(t.params.weighting));
  for (std::size_t i = 1; i < voc.NodeCount(); ++i) {
    Put<std::uint32_t>(&out, static_cast<std::uint32_t>(i));
    Put<std::uint32_t>(&out, static_cast<std::uint32_t>(t.parent[i]));
    Put<double>(&out, t.weight[i]);
    Put<std::int32_t>(&out, kDescriptorBytes);  // cols
    Put<std::int32_t>(&out, 1);                 // rows
    Put<std::int32_t>(&out, 0);                 // CV_8U
    for (int j = 0; j < kDescriptorBytes; ++j)
      Put<std::uint8_t>(&out, DescriptorByte(t.descriptor[i], j));
  }
  Put<std::uint32_t>(&out, static_cast<std::uint32_t>(voc.WordCount()));
  for (WordId w = 0; w < voc.WordCount(); ++w) {
    Put<std::uint32_t>(&out, static_cast<std::uint32_t>(w));
    Put<std::uint32_t>(&out, static_cast<std::uint32_t>(voc.WordNode(w)));
  }
  return out;
}

}  // namespace furrow::vocab
